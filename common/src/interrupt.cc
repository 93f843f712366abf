#include "common/interrupt.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

namespace common {

namespace {

// ---- the registry: fixed slots, readable from a signal handler (no locks, no allocation)
constexpr int n_temporary_slots = 256;
constexpr int n_child_slots = 64;
constexpr std::size_t max_path = 4096;

enum SlotState : int { free_slot = 0, writing = 1, active = 2 };

struct TemporarySlot {
  std::atomic<int> state{free_slot};
  char path[max_path];
};
struct ChildSlot {
  std::atomic<int> state{free_slot};
  std::atomic<pid_t> pgid{0};
};

TemporarySlot temporaries[n_temporary_slots];
ChildSlot children[n_child_slots];
std::atomic<int> handling{0};

void write_stderr(const char* s) {
  const std::size_t n = std::strlen(s);
  ssize_t rc = ::write(2, s, n);
  (void)rc;
}

struct Dirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

// rm -r of `name` relative to the open folder `dirfd`, with system calls only.
void remove_tree_at(int dirfd, const char* name, int depth) {
  if (::unlinkat(dirfd, name, 0) == 0 || errno == ENOENT)
    return;
  if (depth > 24)
    return;
  const int fd = ::openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0)
    return;
  alignas(8) char buf[2048];
  // Rescan from the start until nothing is left to remove (removing entries while reading a
  // folder may skip some).
  for (int pass = 0; pass < 64; ++pass) {
    ::lseek(fd, 0, SEEK_SET);
    bool removed = false;
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0)
        break;
      for (long off = 0; off < n;) {
        auto* d = reinterpret_cast<Dirent64*>(buf + off);
        off += d->d_reclen;
        if (std::strcmp(d->d_name, ".") == 0 || std::strcmp(d->d_name, "..") == 0)
          continue;
        remove_tree_at(fd, d->d_name, depth + 1);
        removed = true;
      }
    }
    if (!removed)
      break;
  }
  ::close(fd);
  ::unlinkat(dirfd, name, AT_REMOVEDIR);
}

void sleep_ms(long ms) {
  timespec ts{ms / 1000, (ms % 1000) * 1000000L};
  while (::nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}

pthread_t main_thread;

void on_signal(int sig) {
  // A process-directed signal may land on any thread (TBB's workers): pass it to the main thread,
  // so that the cleanup never runs while the main thread goes on creating files. (If the main
  // thread holds the signal back, interrupt::Deferred, it runs when released.)
  if (!pthread_equal(pthread_self(), main_thread)) {
    pthread_kill(main_thread, sig);
    return;
  }
  if (handling.exchange(1) != 0)
    return;
  const int saved_errno = errno;
  (void)saved_errno;
  // 1. the children: SIGTERM to each group, up to 5 s to end, then SIGKILL.
  bool any = false;
  for (auto& c : children)
    if (c.state.load() == active) {
      ::kill(-c.pgid.load(), SIGTERM);
      any = true;
    }
  for (int waited = 0; any && waited < 5000; waited += 20) {
    any = false;
    for (auto& c : children)
      if (c.state.load() == active) {
        const pid_t p = c.pgid.load();
        int st = 0;
        const pid_t r = ::waitpid(p, &st, WNOHANG);
        if (r == p || (r < 0 && errno == ECHILD))
          c.state.store(free_slot);
        else
          any = true;
      }
    if (any)
      sleep_ms(20);
  }
  for (auto& c : children)
    if (c.state.load() == active) {
      ::kill(-c.pgid.load(), SIGKILL);
      int st = 0;
      ::waitpid(c.pgid.load(), &st, 0);
    }
  // 2. the temporaries
  for (auto& t : temporaries)
    if (t.state.load() == active)
      remove_tree_at(AT_FDCWD, t.path, 0);
  // 3. message and status
  const char* name = sig == SIGINT    ? "SIGINT"
                     : sig == SIGTERM ? "SIGTERM"
                     : sig == SIGHUP  ? "SIGHUP"
                     : sig == SIGQUIT ? "SIGQUIT"
                     : sig == SIGUSR1 ? "SIGUSR1"
                     : sig == SIGUSR2 ? "SIGUSR2"
                     : sig == SIGALRM ? "SIGALRM"
                                      : "SIGPIPE (the reader of the output went away)";
  write_stderr("brake-judder: interrupted by ");
  write_stderr(name);
  write_stderr("; temporary files removed, earlier results left as they were\n");
  ::_exit(128 + sig);
}

// Every signal whose default action ends the process: caught, the process would otherwise die
// where it stands and leave its staging folder and lock file (SIGQUIT from Ctrl-backslash, SIGUSR1
// did).
const int handled_signals[] = {SIGINT,  SIGTERM, SIGHUP,  SIGPIPE,
                               SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM};

} // namespace

void install_interrupt_handlers() {
  main_thread = pthread_self();
  for (int sig : handled_signals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN)
      continue; // nohup / background job: keep ignoring
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int s : handled_signals)
      sigaddset(&sa.sa_mask, s);
    sa.sa_flags = 0;
    ::sigaction(sig, &sa, nullptr);
  }
  // A file beyond the size limit (ulimit -f): the write fails with EFBIG, which the writers turn
  // into an error naming the file, instead of the signal's default (the process dies where it
  // stands and leaves its staging folder behind).
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGXFSZ, &ignore, nullptr);
}

namespace interrupt {

int register_temporary(const std::filesystem::path& path) {
  std::error_code ec;
  const std::string p = std::filesystem::absolute(path, ec).string();
  if (ec || p.size() + 1 > max_path)
    return -1;
  for (int i = 0; i < n_temporary_slots; ++i) {
    int expected = free_slot;
    if (temporaries[i].state.compare_exchange_strong(expected, writing)) {
      std::memcpy(temporaries[i].path, p.c_str(), p.size() + 1);
      temporaries[i].state.store(active);
      return i;
    }
  }
  return -1;
}

void release_temporary(int slot) {
  if (slot >= 0 && slot < n_temporary_slots)
    temporaries[slot].state.store(free_slot);
}

int register_child(pid_t pgid) {
  for (int i = 0; i < n_child_slots; ++i) {
    int expected = free_slot;
    if (children[i].state.compare_exchange_strong(expected, writing)) {
      children[i].pgid.store(pgid);
      children[i].state.store(active);
      return i;
    }
  }
  return -1;
}

void release_child(int slot) {
  if (slot >= 0 && slot < n_child_slots)
    children[slot].state.store(free_slot);
}

Deferred::Deferred() {
  static_assert(sizeof(sigset_t) <= sizeof(saved_), "sigset_t larger than the saved buffer");
  sigset_t block;
  sigemptyset(&block);
  for (int s : handled_signals)
    sigaddset(&block, s);
  ::pthread_sigmask(SIG_BLOCK, &block, reinterpret_cast<sigset_t*>(saved_));
}

Deferred::~Deferred() {
  ::pthread_sigmask(SIG_SETMASK, reinterpret_cast<sigset_t*>(saved_), nullptr);
}

} // namespace interrupt

std::size_t remove_stale_temporaries_of(const std::filesystem::path& final_path, bool whole_name) {
  const std::filesystem::path folder =
      final_path.parent_path().empty() ? std::filesystem::path(".") : final_path.parent_path();
  const std::string prefix =
      (whole_name ? final_path.filename() : final_path.stem()).string() + ".tmp-";
  const std::string ext = whole_name ? std::string() : final_path.extension().string();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    return 0;
  std::vector<std::filesystem::path> stale;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= prefix.size() + ext.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::stol(digits);
    if (pid <= 0 || pid == static_cast<long>(::getpid()))
      continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      stale.push_back(e.path());
  }
  for (const auto& p : stale)
    std::filesystem::remove_all(p, ec);
  return stale.size();
}

} // namespace common
