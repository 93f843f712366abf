#include "judder/analysis/envelope.h"

#include "common/errors.h"
#include "judder/analysis/revolution_stats.h"

#include <cmath>

namespace judder::analysis {

namespace {
double interpolate_inside(const std::vector<double>& x, const std::vector<double>& y, double t) {
  if (x.empty() || t < x.front() || t > x.back())
    return std::numeric_limits<double>::quiet_NaN();
  std::size_t i = 1;
  while (i < x.size() && x[i] < t)
    ++i;
  if (i >= x.size())
    return y.back();
  const double h = x[i] - x[i - 1];
  const double w = h > 0 ? (t - x[i - 1]) / h : 1.0;
  return (1.0 - w) * y[i - 1] + w * y[i];
}
} // namespace

double Envelope::upper_at(double t) const {
  return interpolate_inside(upper_time_s, upper, t);
}
double Envelope::lower_at(double t) const {
  return interpolate_inside(lower_time_s, lower, t);
}
double Envelope::trend_at(double t) const {
  return interpolate_inside(trend_time_s, trend, t);
}

Envelope compute_envelope(const std::vector<double>& time_s,
                          const std::vector<double>& revolutions,
                          const std::vector<double>& signal,
                          double order,
                          const EnvelopeOptions& options) {
  common::require(std::isfinite(order) && order > 0,
                  common::cat("envelope: judder order ", order, ", expected > 0"));
  // A judder cycle is one "revolution" of order * r(t): reuse the per-revolution statistics.
  std::vector<double> cycles(revolutions.size());
  for (std::size_t i = 0; i < revolutions.size(); ++i)
    cycles[i] = order * revolutions[i];
  RevolutionStatsOptions ro;
  ro.t_begin_s = options.t_begin_s;
  ro.t_end_s = options.t_end_s;
  ro.max_gap_rev = options.max_gap_rev * order;
  Envelope e;
  e.order = order;
  for (const RevolutionStat& c : revolution_stats(time_s, cycles, signal, ro)) {
    if (!c.complete)
      continue;
    e.upper_time_s.push_back(c.t_at_max_s);
    e.upper.push_back(c.max);
    e.lower_time_s.push_back(c.t_at_min_s);
    e.lower.push_back(c.min);
    e.trend_time_s.push_back(c.t_mid_s);
    e.trend.push_back(c.mean);
  }
  return e;
}

} // namespace judder::analysis
