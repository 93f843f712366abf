#include "common/progress.h"

#include <cstdio>

namespace common {

Progress::Progress(std::string label, double t_end, double interval_s, bool quiet)
    : label_(std::move(label))
    , t_end_(t_end)
    , interval_s_(interval_s)
    , quiet_(quiet)
    , start_(std::chrono::steady_clock::now())
    , last_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

// The step that reaches t_end is always shown, once; a run that goes on past an estimated end
// (the judder's stop time is an estimate) is throttled as before, not printed every step.
bool Progress::reaches_end(double t) const {
  return t >= t_end_ * (1 - 1e-12) && !end_printed_;
}

bool Progress::due(double t) const {
  if (quiet_)
    return false;
  return !printed_ || reaches_end(t) ||
         std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >=
             interval_s_;
}

void Progress::update(std::size_t step, double t, const std::string& extra) {
  if (!due(t))
    return;
  end_printed_ = end_printed_ || reaches_end(t);
  last_ = std::chrono::steady_clock::now();
  printed_ = true;
  const double wall = elapsed_s();
  if (t > t_end_ * (1 + 1e-12)) {
    std::fprintf(stderr,
                 "[%s] step %zu  t = %.3f s (past the estimated %.3f s)  %s  (elapsed %.1f s)\n",
                 label_.c_str(), step, t, t_end_, extra.c_str(), wall);
    return;
  }
  const double frac = t_end_ > 0 ? t / t_end_ : 1.0;
  // The time left is extrapolated from the elapsed time; before 1 % of the run that is noise (a
  // 0.3 s stop used to announce "left ~200 s" on its first line): not estimated yet.
  if (frac < 0.01) {
    std::fprintf(stderr, "[%s] step %zu  t = %.3f / %.3f s  %s  (elapsed %.1f s)\n",
                 label_.c_str(), step, t, t_end_, extra.c_str(), wall);
    return;
  }
  const double left = wall * (1.0 - frac) / frac;
  std::fprintf(stderr, "[%s] step %zu  t = %.3f / %.3f s  %s  (elapsed %.1f s, left ~%.1f s)\n",
               label_.c_str(), step, t, t_end_, extra.c_str(), wall, left);
}

void Progress::finish(const std::string& extra) {
  if (quiet_)
    return;
  std::fprintf(stderr, "[%s] done in %.2f s  %s\n", label_.c_str(), elapsed_s(), extra.c_str());
}

} // namespace common
