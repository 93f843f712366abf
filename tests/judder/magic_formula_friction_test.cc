// The magic-formula friction law (Eq. 15, errata 9-10).
#include "judder/magic_formula_friction.h"

#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using judder::MagicFormulaFriction;

TEST(MagicFormulaFriction, ReproducesTableFactorsAtTheTablePressures) {
  const MagicFormulaFriction f(MagicFormulaFriction::Options{});
  const auto& o = f.options();
  for (std::size_t i = 0; i < o.pressures_bar.size(); ++i) {
    const auto k = f.factors(o.pressures_bar[i]);
    EXPECT_DOUBLE_EQ(k.y_s, o.y_s[i]);
    EXPECT_DOUBLE_EQ(k.D, o.D[i]);
    EXPECT_DOUBLE_EQ(k.alpha_deg, o.alpha_deg[i]);
  }
  // halfway between 35 and 45 bar; beyond 45 bar the last interval is extended
  EXPECT_NEAR(f.factors(40).D, 0.5 * (0.472 + 0.459), 1e-15);
  EXPECT_NEAR(f.factors(50).D, 0.459 - 0.5 * (0.472 - 0.459), 1e-15);
}

TEST(MagicFormulaFriction, StartsAtZeroPeaksAtDAndTendsToInitialValue) {
  const MagicFormulaFriction::Factors k{0.289, 0.459, 0.9, 71.169};
  EXPECT_EQ(MagicFormulaFriction::formula(0.0, k, -2), 0.0);
  EXPECT_NEAR(MagicFormulaFriction::formula(1e7, k, -2), k.y_s, 1e-4);
  double peak = 0;
  for (double x = 0; x < 20; x += 1e-3)
    peak = std::max(peak, MagicFormulaFriction::formula(x, k, -2));
  EXPECT_NEAR(peak, k.D, 1e-6);
  // slope at the origin: B C D = tan(alpha)
  const double h = 1e-7;
  EXPECT_NEAR(MagicFormulaFriction::formula(h, k, -2) / h, std::tan(71.169 * M_PI / 180), 1e-4);
}

TEST(MagicFormulaFriction, StartValueAt1200rpmDependsOnTheUnitOfX) {
  // NOTES erratum 9: 0.367 with x = sliding speed at R_e [m/s], 0.299 with x = omega [rad/s].
  MagicFormulaFriction::Options o;
  const double omega = 1200 * 2 * M_PI / 60;
  o.velocity = MagicFormulaFriction::VelocityVariable::sliding_speed_mps;
  const MagicFormulaFriction a(o);
  EXPECT_NEAR(a.evaluate(a.velocity_variable(omega), 45).mu, 0.367, 5e-4);
  o.velocity = MagicFormulaFriction::VelocityVariable::angular_speed_radps;
  const MagicFormulaFriction b(o);
  EXPECT_NEAR(b.evaluate(b.velocity_variable(omega), 45).mu, 0.2997, 5e-4);
}

TEST(MagicFormulaFriction, DerivativesMatchFiniteDifferences) {
  for (auto interp : {MagicFormulaFriction::PressureInterpolation::piecewise_linear,
                      MagicFormulaFriction::PressureInterpolation::quadratic_fit}) {
    MagicFormulaFriction::Options o;
    o.interpolation = interp;
    const MagicFormulaFriction f(o);
    for (double x : {0.05, 0.9, 3.0, 12.0}) {
      for (double p : {41.0, 47.5}) {
        const auto v = f.evaluate(x, p);
        const double hx = 1e-6 * x, hp = 1e-4;
        const double dx = (f.evaluate(x + hx, p).mu - f.evaluate(x - hx, p).mu) / (2 * hx);
        const double dp = (f.evaluate(x, p + hp).mu - f.evaluate(x, p - hp).mu) / (2 * hp);
        EXPECT_NEAR(v.dmu_dx, dx, 1e-6 * std::abs(dx) + 1e-9);
        EXPECT_NEAR(v.dmu_dp, dp, 1e-5 * std::abs(dp) + 1e-9);
      }
    }
  }
}

TEST(MagicFormulaFriction, PrintedAlphaOf91DegreesIsRejectedNamingTheFactor) {
  MagicFormulaFriction::Options o;
  o.alpha_deg.back() = 91.169;
  try {
    const MagicFormulaFriction f(o);
    FAIL() << "accepted alpha = 91.169 deg";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("45 bar"), std::string::npos) << e.what();
  }
}

TEST(MagicFormulaFriction, MismatchedTableLengthsAreRejected) {
  MagicFormulaFriction::Options o;
  o.D.pop_back();
  EXPECT_THROW(MagicFormulaFriction{o}, common::InputError);
}

} // namespace

TEST(MagicFormulaFriction, APressureTheTableCannotBeExtendedToNamesTheTableAndTheLinePressure) {
  // Table 1 (15-45 bar) extended linearly to 500 bar gives D < 0: the error says it is an
  // extrapolation and which settings to change (found by a hostile-input probe: the message
  // named no parameter).
  const MagicFormulaFriction f(MagicFormulaFriction::Options{});
  EXPECT_NO_THROW((void)f.factors(45.0));
  EXPECT_NO_THROW((void)f.factors(49.0)); // a BPV excursion just above the table: extended
  try {
    (void)f.factors(500.0);
    FAIL() << "accepted 500 bar";
  } catch (const common::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("extrapolated to 500 bar"), std::string::npos) << m;
    EXPECT_NE(m.find("Friction/Table pressures: 15-45 bar"), std::string::npos) << m;
    EXPECT_NE(m.find("Stop/Line pressure"), std::string::npos) << m;
  }
}
