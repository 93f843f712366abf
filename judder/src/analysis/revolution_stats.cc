#include "judder/analysis/revolution_stats.h"

#include "common/errors.h"
#include "signal_tools.h"

#include <algorithm>
#include <cmath>

namespace judder::analysis {

using detail::time_at_revolution;

std::vector<RevolutionStat> revolution_stats(const std::vector<double>& time_s,
                                             const std::vector<double>& revolutions,
                                             const std::vector<double>& signal,
                                             const RevolutionStatsOptions& options) {
  detail::require_strictly_increasing(time_s, "time_s");
  detail::require_size(revolutions, time_s.size(), "revolutions");
  detail::require_size(signal, time_s.size(), "signal");
  detail::require_non_decreasing(revolutions, "revolutions");
  common::require(options.max_gap_rev > 0,
                  common::cat("max gap per revolution ", options.max_gap_rev, " must be > 0"));

  std::vector<RevolutionStat> out;
  const long k_first = static_cast<long>(std::ceil(revolutions.front()));
  const long k_last = static_cast<long>(std::floor(revolutions.back())) - 1; // needs r >= k + 1
  std::size_t i = 0;
  for (long k = k_first; k <= k_last; ++k) {
    RevolutionStat s;
    s.index = k;
    s.t_begin_s = time_at_revolution(time_s, revolutions, static_cast<double>(k));
    s.t_end_s = time_at_revolution(time_s, revolutions, static_cast<double>(k + 1));
    s.t_mid_s = time_at_revolution(time_s, revolutions, static_cast<double>(k) + 0.5);
    if (s.t_begin_s < options.t_begin_s || s.t_end_s > options.t_end_s)
      continue;
    s.mean_speed_rpm = 60.0 / (s.t_end_s - s.t_begin_s);

    while (i < time_s.size() && revolutions[i] < static_cast<double>(k))
      ++i;
    double r_prev = static_cast<double>(k), y_prev = 0.0;
    bool have_prev = false;
    double integral = 0.0, covered = 0.0;
    s.min = std::numeric_limits<double>::infinity();
    s.max = -std::numeric_limits<double>::infinity();
    for (std::size_t j = i; j < time_s.size() && revolutions[j] < static_cast<double>(k + 1); ++j) {
      if (!std::isfinite(signal[j]))
        continue;
      const double r = revolutions[j], y = signal[j];
      s.max_gap_rev = std::max(s.max_gap_rev, r - r_prev);
      if (have_prev) {
        integral += 0.5 * (y + y_prev) * (r - r_prev);
        covered += r - r_prev;
      }
      s.min = std::min(s.min, y);
      s.max = std::max(s.max, y);
      r_prev = r;
      y_prev = y;
      have_prev = true;
      ++s.n_samples;
    }
    s.max_gap_rev = std::max(s.max_gap_rev, static_cast<double>(k + 1) - r_prev);
    if (s.n_samples == 0) {
      s.min = s.max = s.mean = s.peak_to_peak = 0.0;
    } else {
      s.mean = covered > 0 ? integral / covered : y_prev;
      s.peak_to_peak = s.max - s.min;
    }
    s.complete = s.n_samples >= 2 && s.max_gap_rev <= options.max_gap_rev;
    out.push_back(s);
  }
  return out;
}

double max_peak_to_peak(const std::vector<RevolutionStat>& stats, std::size_t* at) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < stats.size(); ++k)
    if (stats[k].complete && !(stats[k].peak_to_peak <= best)) {
      best = stats[k].peak_to_peak;
      if (at)
        *at = k;
    }
  return best;
}

std::vector<double> revolutions_from_speed(const std::vector<double>& time_s,
                                           const std::vector<double>& speed_rpm,
                                           double revolutions_at_t0) {
  detail::require_strictly_increasing(time_s, "time_s");
  detail::require_size(speed_rpm, time_s.size(), "speed_rpm");
  const detail::Samples s = detail::finite_samples(time_s, speed_rpm);
  common::require(s.size() > 0, "speed_rpm: no finite sample, cannot integrate revolutions");
  std::vector<double> n(time_s.size());
  n[0] = revolutions_at_t0;
  double v_prev = detail::interpolate_at(s.x, s.y, time_s[0]);
  for (std::size_t i = 1; i < time_s.size(); ++i) {
    const double v =
        std::isfinite(speed_rpm[i]) ? speed_rpm[i] : detail::interpolate_at(s.x, s.y, time_s[i]);
    n[i] = n[i - 1] + 0.5 * (v + v_prev) / 60.0 * (time_s[i] - time_s[i - 1]);
    v_prev = v;
  }
  return n;
}

} // namespace judder::analysis
