#pragma once
// Progress lines for long runs: step, simulated time, a few key numbers and the time left,
// printed to stderr at most every `interval_s` seconds of wall-clock (and once for the step that
// reaches t_end; past an estimated t_end the lines stay throttled).
#include <chrono>
#include <string>

namespace common {

class Progress {
public:
  /// label: stage name shown in brackets; t_end: simulated time at which the run ends [s].
  Progress(std::string label, double t_end, double interval_s = 1.0, bool quiet = false);
  /// Reports step n at simulated time t [s]; extra: e.g. "Tmax = 151.2 C  DTV_T2 = 3.1 um".
  void update(std::size_t step, double t, const std::string& extra = "");
  /// True if update(step, t, ...) would print a line now: a caller whose `extra` text is costly
  /// to build (formatted every step of a 40 000-step stop) asks first.
  bool due(double t) const;
  /// Final line with the total wall-clock time.
  void finish(const std::string& extra = "");
  double elapsed_s() const;

private:
  bool reaches_end(double t) const;

  std::string label_;
  double t_end_;
  double interval_s_;
  bool quiet_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
  bool end_printed_ = false;
};

} // namespace common
