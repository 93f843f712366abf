#include "common/child_process.h"

#include "common/errors.h"
#include "common/interrupt.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace common {

namespace {

std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos)
    return name;
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t b = 0;
  while (b <= p.size()) {
    const std::size_t e = std::min(p.find(':', b), p.size());
    const std::string dir = p.substr(b, e - b);
    const std::string cand = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(cand.c_str(), X_OK) == 0)
      return cand;
    b = e + 1;
  }
  return name;
}

bool is_mpi_variable(const std::string& v) {
  return v.rfind("PMIX_", 0) == 0 || (v.rfind("OMPI_", 0) == 0 && v.rfind("OMPI_ALLOW", 0) != 0 &&
                                      v.rfind("OMPI_MCA_rmaps_base_oversubscribe", 0) != 0);
}

int decode(int raw) {
  if (WIFEXITED(raw))
    return WEXITSTATUS(raw);
  if (WIFSIGNALED(raw))
    return 128 + WTERMSIG(raw);
  return -1;
}

} // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options) {
  common::require(!argv.empty(), "child process: empty command");
  // Everything the child needs is prepared before fork(): after it only async-signal-safe calls.
  const std::string program = find_program(argv[0]);
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e)
    if (!options.clean_mpi_environment || !is_mpi_variable(*e))
      env_store.emplace_back(*e);
  std::vector<char*> env;
  for (auto& s : env_store)
    env.push_back(s.data());
  env.push_back(nullptr);
  const std::string log = options.log.string();
  const int log_flags = O_WRONLY | O_CREAT | O_CLOEXEC | (options.append_log ? O_APPEND : O_TRUNC);
  const pid_t parent = ::getpid();

  // The child must not run our interrupt handler between fork() and exec(): hold the signals
  // until it has reset them.
  interrupt::Deferred hold;
  const pid_t pid = ::fork();
  if (pid < 0)
    throw InputError(cat("cannot start '", program, "': ", std::strerror(errno)));
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent)
      ::_exit(127); // the parent died already
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ}) {
      struct sigaction sa {};
      sa.sa_handler = SIG_DFL;
      ::sigaction(sig, &sa, nullptr);
    }
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0)
      ::dup2(in, 0);
    if (!log.empty()) {
      const int fd = ::open(log.c_str(), log_flags, 0644);
      if (fd < 0)
        ::_exit(126);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execve(program.c_str(), args.data(), env.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid); // also here: whichever runs first
  pid_ = pid;
  running_ = true;
  slot_ = interrupt::register_child(pid);
}

ChildProcess::~ChildProcess() {
  if (!running_)
    return;
  terminate();
  for (int waited = 0; waited < 5000 && running_; waited += 20) {
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      reaped(st);
      break;
    }
    timespec ts{0, 20000000L};
    ::nanosleep(&ts, nullptr);
  }
  if (running_) {
    ::kill(-pid_, SIGKILL);
    int st = 0;
    ::waitpid(pid_, &st, 0);
    reaped(st);
  }
}

void ChildProcess::reaped(int raw) {
  status_ = decode(raw);
  running_ = false;
  interrupt::release_child(slot_);
  slot_ = -1;
}

int ChildProcess::wait() {
  while (running_) {
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, 0);
    if (r == pid_)
      reaped(st);
    else if (r < 0 && errno != EINTR) {
      running_ = false; // reaped elsewhere
      status_ = -1;
    }
  }
  return status_;
}

bool ChildProcess::poll(int* status) {
  if (running_) {
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_)
      reaped(st);
    else if (r < 0 && errno == ECHILD)
      running_ = false;
  }
  if (!running_ && status)
    *status = status_;
  return !running_;
}

void ChildProcess::terminate() {
  if (running_)
    ::kill(-pid_, SIGTERM);
}

bool run_plot_script(const std::filesystem::path& script,
                     const std::vector<std::string>& args,
                     const std::filesystem::path& log) {
  std::string python = "python3";
  if (const char* env = std::getenv("BRAKE_JUDDER_PYTHON"); env && *env)
    python = env;
  else if (::access("/usr/bin/python3", X_OK) == 0)
    python = "/usr/bin/python3";
  std::vector<std::string> argv = {python, script.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildOptions o;
  o.log = log;
  ChildProcess child(argv, o);
  const int status = child.wait();
  if (status == 0)
    return true;
  if (status == plot_status_no_matplotlib)
    return false;
  // The log may lie in a staging folder that the failed command removes: quote its end.
  std::string where;
  if (!log.empty()) {
    std::ifstream in(log);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
    const std::size_t from = lines.size() > 12 ? lines.size() - 12 : 0;
    std::string tail;
    for (std::size_t i = from; i < lines.size(); ++i)
      tail += "\n  | " + lines[i];
    where = " (its output, " + log.string() + (tail.empty() ? ": none)" : ", ends:" + tail + "\n)");
  }
  if (status > 128)
    throw NumericalError(cat("figure script ", script.string(), " was killed by signal ",
                             status - 128, where, "; the figures are not complete"));
  throw NumericalError(cat("figure script ", script.string(), " failed with status ", status, where,
                           "; the figures are not complete (the CSV results are)"));
}

} // namespace common
