#pragma once
// Child processes (the figure scripts, the cases of a sweep), started so that an interruption
// or the death of brake-judder never leaves them running:
//  - each child leads its own process group (the interrupt handler terminates the whole group,
//    common/interrupt.h), and is registered with the handler while it runs;
//  - the kernel sends it SIGTERM if brake-judder dies, even by SIGKILL (PR_SET_PDEATHSIG);
//  - no shell is involved (std::system would make brake-judder ignore SIGINT while the child
//    runs, and a quoting mistake would run something else); stdin is /dev/null, stdout and
//    stderr go to a log file or are inherited.
#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

namespace common {

struct ChildOptions {
  std::filesystem::path log; ///< stdout and stderr to this file (truncated); empty: inherited
  bool append_log = false;   ///< append to the log instead of truncating it
  /// Drop the parent's MPI/PMIx variables: the child is a fresh singleton, not a rank of our job.
  bool clean_mpi_environment = true;
};

class ChildProcess {
public:
  /// Starts argv[0] (an absolute path, or a name looked up in PATH) with the arguments.
  /// InputError if it cannot be started.
  explicit ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});
  /// A child still running is terminated (SIGTERM to its group, SIGKILL after 5 s) and reaped.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const { return running_; }
  /// Blocks until the child has ended; its exit status, or 128 + signal if a signal ended it.
  int wait();
  /// Non-blocking: true (and *status as for wait()) once the child has ended.
  bool poll(int* status);
  /// Sends SIGTERM to the child's process group.
  void terminate();

private:
  void reaped(int raw_status);
  pid_t pid_ = -1;
  bool running_ = false;
  int status_ = -1;
  int slot_ = -1;
};

/// Exit status of the project's figure scripts when python3-matplotlib is missing.
inline constexpr int plot_status_no_matplotlib = 3;

/// Runs a figure script: python3 (BRAKE_JUDDER_PYTHON, else /usr/bin/python3, else python3 in
/// PATH) with script and args, output to log (empty: inherited). Returns true if the script
/// succeeded, false if it reports that matplotlib is missing (status 3: the caller warns, the
/// CSVs are the results). Any other failure (another status, killed by a signal) is a
/// NumericalError naming the script, the status and the log: figures that were asked for and
/// not drawn are not a success.
bool run_plot_script(const std::filesystem::path& script,
                     const std::vector<std::string>& args,
                     const std::filesystem::path& log = {});

} // namespace common
