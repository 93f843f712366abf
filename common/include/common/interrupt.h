#pragma once
// Interruption: SIGINT (Ctrl-C), SIGTERM (kill, a batch system), SIGHUP (terminal closed) and
// SIGPIPE (the reader of the output went away: `brake-judder ... | head`) stop a brake-judder
// command cleanly. SIGXFSZ (a file beyond `ulimit -f`) is ignored, so that the write fails with
// EFBIG and the writer reports the file as for a full disk.
//
// install_interrupt_handlers() (called once by main) installs a handler that, on the first of
// these signals,
//   1. sends SIGTERM to the process group of every running child (common::ChildProcess puts each
//      child into its own group and registers it here), waits up to 5 s for them to end and
//      kills what is left with SIGKILL;
//   2. removes every registered temporary file or folder (AtomicPath, write_file_atomically and
//      OutputFolder register theirs), so that nothing half-written is left behind, while the
//      previous results, which are only ever replaced by a complete new set, stay intact;
//   3. prints one line to stderr and ends the process with status 128 + signal (130 for SIGINT,
//      143 for SIGTERM, 129 for SIGHUP, 141 for SIGPIPE).
// The handler runs on the thread that installed it (a signal caught by another thread is passed
// on with pthread_kill), so no file is created while it cleans up, and makes only
// async-signal-safe calls (kill, waitpid, nanosleep, unlink, rmdir via getdents64, write, _exit). A
// signal that was ignored when the program started (nohup, a background job of a non-interactive
// shell) stays ignored.
//
// SIGKILL cannot be caught: a killed process leaves its temporaries ("<name>.tmp-<pid>..."),
// which remove_stale_temporaries_of() deletes on the next run (the pid no longer exists), and its
// children get SIGTERM from the kernel (PR_SET_PDEATHSIG, set by ChildProcess).
#include <filesystem>
#include <string>

#include <sys/types.h>

namespace common {

void install_interrupt_handlers();

namespace interrupt {
/// Registers a path (file, or folder removed with its contents) to be removed on interruption.
/// Returns a slot for release(); -1 if the registry is full (the path is then not protected).
int register_temporary(const std::filesystem::path& path);
void release_temporary(int slot);
/// Registers a child process group (its leader's pid) to be terminated on interruption.
int register_child(pid_t pgid);
void release_child(int slot);
/// Blocks SIGINT/SIGTERM/SIGHUP while alive (a few renames that must happen together).
class Deferred {
public:
  Deferred();
  ~Deferred();
  Deferred(const Deferred&) = delete;
  Deferred& operator=(const Deferred&) = delete;

private:
  unsigned long saved_[16];
};
} // namespace interrupt

/// Removes the stale temporaries of `final_path`: the entries beside it named as AtomicPath names
/// a file's temporary, "<stem>.tmp-<pid><extension>" (whole_name: as OutputFolder names a
/// folder's staging folder, "<name>.tmp-<pid>"), whose process no longer exists. Returns how
/// many. Never touches a temporary of a running process or any other name.
std::size_t remove_stale_temporaries_of(const std::filesystem::path& final_path,
                                        bool whole_name = false);

} // namespace common
