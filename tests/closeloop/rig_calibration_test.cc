// The calibrations of the close-loop's baseline (rig_calibration.h): each is the identity at its
// neutral value and changes exactly what it says; the friction curve's velocity scale reproduces
// another reading of the magic formula's x exactly (checked against the friction law configured
// with that reading, an independent path through MagicFormulaFriction).
#include "closeloop/rig_calibration.h"
#include "common/errors.h"
#include "judder/magic_formula_friction.h"

#include "../judder/judder_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace closeloop;

namespace {
judder::JudderRunParameters defaults() {
  return judder::testing::parameters();
}
double mu(const judder::JudderRunParameters& p, double omega, double pressure = 45) {
  const judder::MagicFormulaFriction law(p.friction_options());
  return law.evaluate(law.velocity_variable(omega), pressure).mu;
}
} // namespace

TEST(FrictionCurveCalibration, IsTheIdentityAtNeutral) {
  auto p = defaults();
  const auto q = p;
  FrictionCurveCalibration().modify_model_inputs(p);
  EXPECT_EQ(p.friction.y_s, q.friction.y_s);
  EXPECT_EQ(p.friction.D, q.friction.D);
  EXPECT_EQ(p.friction.alpha_deg, q.friction.alpha_deg);
  EXPECT_EQ(p.friction.E, q.friction.E);
}

TEST(FrictionCurveCalibration, LevelScalesMuAtEverySpeedAndPressure) {
  FrictionCurveCalibration c;
  c.set_parameters({1.2, 1.0, 0.0, 0.0});
  auto p = defaults();
  const auto q = p;
  c.modify_model_inputs(p);
  // Exactly at the table's pressures; between them the factors (alpha in degrees) are
  // interpolated linearly, which keeps the scaling to a few 1e-6.
  for (const double w : {1.0, 10.0, 60.0, 125.0}) {
    for (const double pr : q.friction.pressures_bar)
      EXPECT_NEAR(mu(p, w, pr), 1.2 * mu(q, w, pr), 1e-12) << w << " rad/s, " << pr << " bar";
    for (const double pr : {20.0, 30.0, 37.0})
      EXPECT_NEAR(mu(p, w, pr) / (1.2 * mu(q, w, pr)), 1.0, 1e-5)
          << w << " rad/s, " << pr << " bar";
  }
}

TEST(FrictionCurveCalibration, VelocityScaleReproducesTheAngularReadingExactly) {
  // Baseline x = omega R_e [m/s]; 10^kappa = 1 / R_e turns it into x = omega [rad/s].
  FrictionCurveCalibration c;
  auto p = defaults();
  c.set_parameters({1.0, 1.0, std::log10(1.0 / p.brake.effective_radius_m()), 0.0});
  auto angular = defaults();
  angular.friction.velocity = judder::MagicFormulaFriction::VelocityVariable::angular_speed_radps;
  c.modify_model_inputs(p);
  for (const double w : {0.5, 5.0, 31.4, 125.7})
    EXPECT_NEAR(mu(p, w), mu(angular, w), 1e-12) << w << " rad/s";
  EXPECT_EQ(c.equivalent_velocity_reading(defaults()), "angular speed rad/s");
  EXPECT_EQ(FrictionCurveCalibration().equivalent_velocity_reading(defaults()),
            "sliding speed m/s");
}

TEST(FrictionCurveCalibration, AsymptoteRatioMovesOnlyTheAsymptote) {
  // At large x mu tends to y_s; at x -> 0 the slope B C D = tan(alpha) is kept.
  FrictionCurveCalibration c;
  c.set_parameters({1.0, 0.9, 0.0, 0.0});
  auto p = defaults();
  const auto q = p;
  c.modify_model_inputs(p);
  EXPECT_NEAR(p.friction.y_s[3], 0.9 * q.friction.y_s[3], 1e-12);
  EXPECT_NEAR(p.friction.D[3], q.friction.D[3], 1e-12);
  const double w = 1e-4; // x = 1e-5 m/s
  EXPECT_NEAR(mu(p, w) / mu(q, w), 1.0, 1e-3);
}

TEST(FrictionCurveCalibration, OutOfRangeValuesAreErrorsNamingTheParameter) {
  FrictionCurveCalibration c;
  try {
    c.set_parameters({3.0, 1.0, 0.0, 0.0});
    FAIL();
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction_level"), std::string::npos) << e.what();
  }
  EXPECT_THROW(c.set_parameters({1.0, 1.0}), common::InputError);
}

TEST(CaliperStiffnessCalibration, ScalesTheTwoLoadPathsOnly) {
  CaliperStiffnessCalibration c;
  c.set_parameters({1.3, 0.8});
  auto p = defaults();
  const auto q = p;
  c.modify_model_inputs(p);
  EXPECT_DOUBLE_EQ(p.model.k_hc, 1.3 * q.model.k_hc);
  EXPECT_DOUBLE_EQ(p.model.k_pc, 0.8 * q.model.k_pc);
  EXPECT_EQ(p.model.k_p, q.model.k_p);
  EXPECT_EQ(p.model.k_ph, q.model.k_ph);
  EXPECT_EQ(p.model.k_cc, q.model.k_cc);
}

TEST(AngleOffsetCalibration, MovesTheKinematicsAndTheInitialAngle) {
  AngleOffsetCalibration c;
  c.set_parameters({0.4});
  auto p = defaults();
  p.kinematics = std::make_shared<const common::DiscKinematics>(
      common::DiscKinematics::constant_deceleration(1200, 6, 10));
  const auto q = p;
  c.modify_model_inputs(p);
  EXPECT_NEAR(p.kinematics->angle_deg(1.0), q.kinematics->angle_deg(1.0) + 0.4, 1e-12);
  EXPECT_NEAR(p.initial_angle_deg, q.initial_angle_deg + 0.4, 1e-12);
  EXPECT_EQ(p.kinematics->speed_rpm(1.0), q.kinematics->speed_rpm(1.0));
  EXPECT_TRUE(c.parameters()[0].per_run); // each run's own reference
}

TEST(InertiaCalibration, ScalesTheSpeedBalanceOnly) {
  InertiaCalibration c(34.0);
  c.set_parameters({1.05});
  ChannelTable s({0.0, 0.1, 0.2});
  s.add("speed_balance_Nm", {500, 510, 520});
  s.add("torque_Nm", {500, 510, 520});
  c.modify_true_signals(s, {});
  EXPECT_NEAR(s.values("speed_balance_Nm")[1], 1.05 * 510, 1e-12);
  EXPECT_EQ(s.values("torque_Nm")[1], 510);
  EXPECT_NEAR(c.inertia_kgm2(), 35.7, 1e-12);
}

TEST(FrictionPressureLevelCalibration, ScalesMuOnlyInTheRunsAtItsPressure) {
  FrictionPressureLevelCalibration c(45.0, {25.0, 35.0});
  ASSERT_EQ(c.parameters().size(), 2u);
  EXPECT_EQ(c.parameters()[0].name, "friction_level_at_25bar");
  c.set_parameters({0.8, 1.1});
  for (const auto& [pressure, level] :
       std::vector<std::pair<double, double>>{{25.0, 0.8}, {35.0, 1.1}, {45.0, 1.0}}) {
    auto p = defaults();
    p.stop.line_pressure_bar = pressure;
    const auto q = p;
    c.modify_model_inputs(p);
    for (const double w : {1.0, 10.0, 60.0})
      EXPECT_NEAR(mu(p, w, 25.0), level * mu(q, w, 25.0), 1e-12) << pressure << " bar, " << w;
  }
  EXPECT_THROW(c.set_parameters({0.8}), common::InputError);
  EXPECT_THROW(c.set_parameters({0.1, 1.0}), common::InputError);
}
