#include "fe_thermal/pad_position_weights.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>

namespace fe_thermal {

PadPositionWeights PadPositionWeights::from_history(const StopHistory& history,
                                                    double t0,
                                                    double t1,
                                                    const std::vector<double>& centres,
                                                    const std::vector<double>& gap_minus,
                                                    const std::vector<double>& w) {
  const std::size_t n = centres.size();
  common::require(n >= 1 && gap_minus.size() == n && w.size() == n,
                  "PadPositionWeights: one gap and one share per position");
  PadPositionWeights pw;
  pw.window_start_s = t0;
  pw.window_end_s = t1;
  pw.heat = w;
  pw.pressure = w;
  pw.force.assign(n, 1.0);
  if (!(t1 > t0))
    return pw;
  std::vector<double> starts(n);
  for (std::size_t k = 0; k < n; ++k)
    starts[k] = centres[k] - gap_minus[k];
  const StopHistory::AngleBins b = history.bin_by_angle(t0, t1, starts);
  double T = 0, I = 0, E = 0;
  for (std::size_t k = 0; k < n; ++k) {
    T += b.time_s[k];
    I += b.pressure_bar_s[k];
    E += b.friction_energy[k];
  }
  // No clamp force or no friction power in the window: nothing to distribute (the step's flux is
  // zero anyway); keep the uniform shares.
  if (!(T > 0 && I > 0 && E > 0))
    return pw;
  for (std::size_t k = 0; k < n; ++k) {
    pw.heat[k] = b.friction_energy[k] / E;
    pw.pressure[k] = b.time_s[k] / T;
    pw.force[k] = b.time_s[k] > 0 ? (b.pressure_bar_s[k] / b.time_s[k]) / (I / T) : 0.0;
  }
  pw.uniform = false;
  return pw;
}

std::pair<double, double>
PadPositionWeights::window(const StopHistory& history, double t, double interval) {
  const double a = history.angle_deg(t);
  const double a_end = history.angle_deg(history.end_time());
  const double turns = (history.angle_deg(t + interval) - a) / 360.0;
  const double n = std::max(1.0, std::round(turns));
  if (a_end - a >= 360.0 * n)
    return {t, history.time_at_angle(a + 360.0 * n)};
  if (a_end - history.angle_deg(history.start_time()) >= 360.0)
    return {history.time_at_angle(a_end - 360.0), history.end_time()};
  return {t, t};
}

double PadPositionWeights::max_heat_deviation(const std::vector<double>& w) const {
  double d = 0;
  for (std::size_t k = 0; k < heat.size() && k < w.size(); ++k)
    if (w[k] > 0)
      d = std::max(d, std::abs(heat[k] / w[k] - 1.0));
  return d;
}

} // namespace fe_thermal
