#include "fe_thermal/surface_heating_estimate.h"

#include "common/errors.h"

#include <cmath>
#include <vector>

namespace fe_thermal {

SurfaceHeatingEstimate estimate_surface_heating(const StopHistory& history,
                                                double t_end_s,
                                                double flux_per_power_factor,
                                                double effusivity,
                                                unsigned n_intervals) {
  common::require(t_end_s > 0 && std::isfinite(t_end_s) && effusivity > 0 &&
                      std::isfinite(flux_per_power_factor) && flux_per_power_factor >= 0 &&
                      n_intervals >= 1,
                  common::cat("estimate_surface_heating: t_end ", t_end_s, " s, effusivity ",
                              effusivity, ", flux factor ", flux_per_power_factor, ", ",
                              n_intervals, " intervals"));
  const double h = t_end_s / n_intervals;
  std::vector<double> q(n_intervals);
  for (unsigned k = 0; k < n_intervals; ++k)
    q[k] = flux_per_power_factor * history.mean_friction_power_factor(k * h, (k + 1) * h);
  const double c = 2.0 / (effusivity * std::sqrt(M_PI));
  SurfaceHeatingEstimate e;
  for (unsigned n = 1; n <= n_intervals; ++n) {
    const double t = n * h;
    double rise = 0;
    for (unsigned k = 0; k < n; ++k)
      rise += q[k] * (std::sqrt(t - k * h) - std::sqrt(std::max(0.0, t - (k + 1) * h)));
    rise *= c;
    if (rise > e.peak_rise_K) {
      e.peak_rise_K = rise;
      e.time_s = t;
    }
  }
  return e;
}

} // namespace fe_thermal
