#include "judder/analysis/revolution_stats.h"

#include "common/errors.h"
#include "signal_tools.h"

#include <algorithm>
#include <cmath>

namespace judder::analysis {

using detail::time_at_revolution;

namespace {
// Mean over r in [k, k+1] of the piecewise-linear interpolant of the finite samples: the pieces
// that straddle the revolution's ends (from the neighbouring revolutions' samples) are clipped,
// so the average sees the whole revolution and not only its inner samples. `i` is the first
// sample with r >= k.
double
angle_average(const std::vector<double>& r, const std::vector<double>& y, std::size_t i, double k) {
  std::size_t a = i;
  while (a > 0 && (a == i || !std::isfinite(y[a])) && r[a] > k)
    --a; // the last finite sample at or before k (or the first one if none)
  while (a < r.size() && !std::isfinite(y[a]))
    ++a;
  double integral = 0.0, covered = 0.0, y_last = a < r.size() ? y[a] : 0.0;
  for (std::size_t b = a + 1; a < r.size() && b < r.size() && r[a] < k + 1; ++b) {
    if (!std::isfinite(y[b]))
      continue;
    const double lo = std::max(r[a], k), hi = std::min(r[b], k + 1);
    if (hi > lo && r[b] > r[a]) {
      const auto at = [&](double x) { return y[a] + (y[b] - y[a]) * (x - r[a]) / (r[b] - r[a]); };
      integral += 0.5 * (at(lo) + at(hi)) * (hi - lo);
      covered += hi - lo;
    }
    y_last = y[b];
    a = b;
  }
  return covered > 0 ? integral / covered : y_last;
}
} // namespace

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
    double r_prev = static_cast<double>(k);
    s.min = std::numeric_limits<double>::infinity();
    s.max = -std::numeric_limits<double>::infinity();
    for (std::size_t j = i; j < time_s.size() && revolutions[j] < static_cast<double>(k + 1); ++j) {
      if (!std::isfinite(signal[j]))
        continue;
      const double r = revolutions[j], y = signal[j];
      s.max_gap_rev = std::max(s.max_gap_rev, r - r_prev);
      if (y < s.min) {
        s.min = y;
        s.t_at_min_s = time_s[j];
      }
      if (y > s.max) {
        s.max = y;
        s.t_at_max_s = time_s[j];
      }
      r_prev = r;
      ++s.n_samples;
    }
    s.max_gap_rev = std::max(s.max_gap_rev, static_cast<double>(k + 1) - r_prev);
    if (s.n_samples == 0) {
      s.min = s.max = s.mean = s.peak_to_peak = 0.0;
      s.t_at_min_s = s.t_at_max_s = s.t_mid_s;
    } else {
      s.mean = angle_average(revolutions, signal, i, static_cast<double>(k));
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
