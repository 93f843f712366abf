// FrictionalHeatFlux: the flux boundary condition the solver and the ParaView output share.
#include "fe_thermal/frictional_heat_flux.h"

#include "fe_thermal/material_properties.h"
#include "fe_thermal/pad_contact_model.h"
#include "fe_thermal/stop_history.h"
#include "fe_thermal/swept_pad_load.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fe_thermal;

namespace {
PadContactModel default_pad() {
  return PadContactModel(PadContactModel::Options{}, MaterialProperties::paper_table2().lining);
}
} // namespace

TEST(FrictionalHeatFlux, HeatRateOfTheUniformBandIsEtaMuMeanOmegaTimesClampForceAndCentroidRadii) {
  // 1200 rpm -> 0 in 6 s at 45 bar, mu 0.4: over [t0, t1] the mean of mu P omega / P is
  // mu omega0 (1 - (t0 + t1) / (2 t_s)); the uniform band carries int pbar r dA = F R_c per face,
  // R_c = (2/3)(r_o^3 - r_i^3)/(r_o^2 - r_i^2).
  const StopHistory history = StopHistory::constant_deceleration(1200, 6.0, 45, 0.4, 0);
  const PadContactModel pad = default_pad();
  const double F = 45e5 * 1.96e-3, eta = 0.8364, s = 0.9;
  const PolarField p = SweptPadLoad::uniform(pad, F, 36);
  FrictionalHeatFlux flux(eta, history);
  flux.set_step(1.0, 1.5, p, p, s);
  const double omega0 = 1200 * 2 * M_PI / 60, ri = 0.066, ro = 0.120;
  const double Rc = 2.0 / 3.0 * (ro * ro * ro - ri * ri * ri) / (ro * ro - ri * ri);
  const double expected = eta * 0.4 * omega0 * (1 - 2.5 / 12.0) * s * F * 2 * Rc;
  EXPECT_NEAR(flux.heat_rate_W(), expected, 1e-12 * expected);
  // Pointwise: q = factor pbar r inside the band, zero outside; p = s pbar.
  const double pbar = F / (M_PI * (ro * ro - ri * ri));
  EXPECT_NEAR(flux.pressure(0, 0.1, 0.3), s * pbar, 1e-9 * pbar);
  EXPECT_NEAR(flux.flux(1, 0.1, 0.3), eta * 0.4 * omega0 * (1 - 2.5 / 12.0) * s * pbar * 0.1,
              1e-9 * pbar);
  EXPECT_EQ(flux.flux(0, 0.125, 0.3), 0.0);
}

TEST(FrictionalHeatFlux, ValuesAtTheSolversPointsAreThePointwiseFormula) {
  const StopHistory history = StopHistory::constant_deceleration(1200, 6.0, 45, 0.4, 0);
  const PadContactModel pad = default_pad();
  const PolarGrid grid = PolarGrid::uniform(0.066, 0.120, 5, 24);
  const PolarField inner =
      PolarField::sample(grid, [](double r, double phi) { return 1e6 * (1 + r * std::cos(phi)); });
  const PolarField outer = PolarField::sample(
      grid, [](double r, double phi) { return 2e6 * (1 - r * std::sin(2 * phi)); });
  std::vector<dealii::Point<3>> points;
  std::vector<unsigned> face;
  for (int k = 0; k < 40; ++k) {
    const double r = 0.060 + 0.0017 * k, phi = 0.37 * k;
    points.emplace_back(r * std::cos(phi), r * std::sin(phi), k % 2 ? 0.011 : -0.011);
    face.push_back(k % 2);
  }
  FrictionalHeatFlux flux(0.8, history);
  flux.set_points(points, face);
  flux.set_step(0.2, 0.21, inner, outer, 1.1);
  ASSERT_EQ(flux.values_at_points().size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double r = std::hypot(points[k][0], points[k][1]);
    const double phi = std::atan2(points[k][1], points[k][0]);
    EXPECT_NEAR(flux.values_at_points()[k], flux.flux(face[k], r, phi),
                1e-12 * std::abs(flux.flux(face[k], r, phi)) + 1e-300)
        << k;
  }
  // A new pressure grid relocates the points' stencils.
  const PolarField coarse = SweptPadLoad::uniform(pad, 1000.0, 8);
  flux.set_step(0.3, 0.31, coarse, coarse, 1.0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double r = std::hypot(points[k][0], points[k][1]);
    const double phi = std::atan2(points[k][1], points[k][0]);
    EXPECT_NEAR(flux.values_at_points()[k], flux.flux(face[k], r, phi), 1e-9) << k;
  }
}

TEST(FrictionalHeatFlux, AnUnloadedStepHasNoFluxAndNoNan) {
  const StopHistory history = StopHistory::constant_deceleration(1200, 6.0, 45, 0.4, 0);
  const PolarField p = SweptPadLoad::uniform(default_pad(), 1000.0, 8);
  FrictionalHeatFlux flux(0.8, history);
  flux.set_step(7.0, 7.01, p, p, 0.0); // after standstill, zero load scale
  EXPECT_EQ(flux.heat_rate_W(), 0.0);
  EXPECT_EQ(flux.flux(0, 0.1, 0.0), 0.0);
  EXPECT_THROW(FrictionalHeatFlux(0.0, history), std::exception);
}
