// The up-front face-heating estimate (surface_heating_estimate.h) against the exact
// semi-infinite solution for a stop of constant deceleration: the flux falls linearly,
// q(t) = q0 (1 - t / t_s), and Duhamel's integral gives in closed form
//   dT(t) = 2 q0 / (e sqrt(pi)) (sqrt(t) - 2 t^(3/2) / (3 t_s)),
// peaking at t_s / 2 with 4 q0 sqrt(t_s / 2) / (3 e sqrt(pi)). The sums converge to it with the
// number of flux intervals.
#include "fe_thermal/stop_history.h"
#include "fe_thermal/surface_heating_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
const double rpm = 2 * M_PI / 60;
} // namespace

TEST(SurfaceHeatingEstimate, MatchesTheSemiInfiniteSolutionOfAConstantDecelerationStop) {
  const double n0 = 1200, t_s = 6.0, P = 45, mu = 0.4, e = 1.2e4, factor = 3.0;
  const auto history = fe_thermal::StopHistory::constant_deceleration(n0, t_s, P, mu, 0.0);
  const double q0 = factor * mu * P * n0 * rpm;
  const double exact = 4 * q0 * std::sqrt(t_s / 2) / (3 * e * std::sqrt(M_PI));
  double previous_error = 0;
  for (const unsigned n : {50u, 100u, 200u, 400u}) {
    const auto est = fe_thermal::estimate_surface_heating(history, t_s, factor, e, n);
    const double error = std::abs(est.peak_rise_K - exact) / exact;
    EXPECT_NEAR(est.time_s, t_s / 2, t_s / n) << n;
    if (n == 400) {
      EXPECT_LT(error, 2e-3) << est.peak_rise_K << " vs " << exact;
    }
    if (previous_error > 0) {
      EXPECT_LT(error, 0.6 * previous_error) << n << ": the sum does not converge";
    }
    previous_error = error;
  }
}

TEST(SurfaceHeatingEstimate, ScalesWithTheFluxAndTheInverseEffusivity) {
  const auto history = fe_thermal::StopHistory::constant_deceleration(600, 3.0, 30, 0.4, 0.0);
  const auto a = fe_thermal::estimate_surface_heating(history, 3.0, 1.0, 1e4, 100);
  const auto b = fe_thermal::estimate_surface_heating(history, 3.0, 2.0, 2e4, 100);
  const auto c = fe_thermal::estimate_surface_heating(history, 3.0, 2.0, 1e4, 100);
  EXPECT_NEAR(b.peak_rise_K, a.peak_rise_K, 1e-12 * a.peak_rise_K);
  EXPECT_NEAR(c.peak_rise_K, 2 * a.peak_rise_K, 1e-12 * a.peak_rise_K);
}
