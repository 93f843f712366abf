// Pad lift-off (docs/judder.md, "Unilateral pad contact"): a disc-pad contact opens instead of
// pulling. Where no contact opens, the model is exactly the paper's linear one; where the linear
// one would pull (negative torque, negative pressure), the unilateral one stays physical.
#include "judder/judder_model.h"
#include "judder/judder_simulation.h"
#include "judder/physical_validity.h"
#include "judder_test_support.h"

#include "common/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using judder::JudderModel;

judder::JudderRun run(const std::vector<std::string>& overrides) {
  auto p = judder::testing::parameters(overrides);
  const judder::JudderSimulation sim(p, judder::make_excitation(p));
  return sim.run();
}

// Half a second of the paper's stop at 1200 rpm (10 revolutions), 2 kHz output.
std::vector<std::string> stop(const std::string& dtv, bool unilateral) {
  return {"Stop/Maximum duration=0.5", "Output/Sample rate=2000",
          "Excitation/DTV0 harmonics=" + dtv,
          std::string("Caliper/Unilateral pad contact=") + (unilateral ? "true" : "false")};
}

JudderModel model(bool unilateral) {
  auto rp = judder::testing::parameters();
  rp.model.unilateral_contact = unilateral;
  return JudderModel(rp.model_parameters(),
                     std::make_shared<judder::MagicFormulaFriction>(rp.friction_options()),
                     nullptr);
}

} // namespace

TEST(PadLiftOff, WhereNoContactOpensTheUnilateralModelIsTheLinearOneExactly) {
  // The calibrated default DTV0 (92 um peak-to-peak): every contact stays compressed.
  const auto a = run(stop("2:46:0", true)), b = run(stop("2:46:0", false));
  ASSERT_EQ(a.series.size(), b.series.size());
  EXPECT_EQ(a.series.pressure_bar, b.series.pressure_bar);
  EXPECT_EQ(a.series.torque_Nm, b.series.torque_Nm);
  EXPECT_EQ(a.series.caliper_accel_ms2, b.series.caliper_accel_ms2);
  EXPECT_EQ(a.n_steps, b.n_steps);
}

TEST(PadLiftOff, AnOpenContactCarriesNoTensionAndItsJacobianIsExact) {
  // Inner pad pulled 0.5 mm away from the disc (x_ni > 0 is towards the piston): far beyond the
  // preload P0 s / 3 = 2940 N per contact at 45 bar.
  JudderModel::Vector x = JudderModel::Vector::Zero();
  x(JudderModel::x_ni) = 5e-4;
  x(JudderModel::speed_index) = 125.0;
  const auto uni = model(true), lin = model(false);
  const double preload = 45e5 * 1.96e-3 / 3.0;
  const auto ou = uni.outputs(0.0, x), ol = lin.outputs(0.0, x);
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(ou.contact_inner[j], -preload) << "contact " << j + 1;
    EXPECT_LT(ol.contact_inner[j], -10 * preload) << "the linear contact pulls";
    EXPECT_DOUBLE_EQ(ou.contact_outer[j], ol.contact_outer[j]); // the outer pad is untouched
  }
  // The brake torque M_b = mu (2 P0 s + N_i + N_o) R_e stays >= 0 with the inner pad lifted.
  EXPECT_GE(ou.torque_Nm, 0.0);
  EXPECT_LT(ol.torque_Nm, 0.0);
  // Jacobian against central differences at a lifted state, away from the switch and from the
  // Coulomb kinks (the state of JudderModel.JacobianMatchesCentralFiniteDifferences, inner pad
  // pulled back): the open contacts contribute nothing, the rest is unchanged.
  JudderModel::Vector y;
  y << 6e-5, -1e-6, 2e-5, -4e-6, 1.5e-6, -1e-5, 2.5e-6, 1e-8, // q
      3e-3, 5e-5, -2e-2, -2e-3, -7e-5, 3e-2, 2e-3, 1e-5,      // v
      1.234, 110.0;
  for (int j = 0; j < 3; ++j) // 6e-5 m: k_p x = 4440 N > the preload, every inner contact open
    ASSERT_DOUBLE_EQ(uni.outputs(0.3, y).contact_inner[j], -preload);
  JudderModel::Matrix J;
  uni.jacobian(0.3, y, J);
  for (int k = 0; k < JudderModel::n_states; ++k) {
    // A step 10x that of the model test: the lifted pad's loads are larger, and with them the
    // rounding error of the difference quotient (the rhs of theta_i is ~1e8 here).
    const double h = 1e-5 * std::max(std::abs(y(k)), k < 8 ? 1e-5 : (k < 16 ? 1e-3 : 1.0));
    JudderModel::Vector yp = y, ym = y, fp, fm;
    yp(k) += h, ym(k) -= h;
    uni.rhs(0.3, yp, fp);
    uni.rhs(0.3, ym, fm);
    const JudderModel::Vector fd = (fp - fm) / (2 * h);
    const double scale = std::max(fd.norm(), J.col(k).norm());
    if (scale > 0) {
      EXPECT_LE((fd - J.col(k)).norm(), 1e-5 * scale) << "column " << k;
    }
  }
}

TEST(PadLiftOff, WhereTheLinearModelPullsTheUnilateralOneLiftsOffAndStaysPhysical) {
  // DTV0 1.4 mm peak-to-peak at 45 bar: the linear contact makes the torque negative (the pads
  // would pull the disc forward), a result the judder stage refuses.
  const auto lin = run(stop("2:700:0", false));
  const auto p_lin = judder::testing::parameters(stop("2:700:0", false));
  EXPECT_THROW(judder::require_physical_results(lin.series, p_lin), common::InputError);
  // With lift-off the contacts open: torque and pressure stay >= 0, the run is a result.
  const auto uni = run(stop("2:700:0", true));
  const auto p_uni = judder::testing::parameters(stop("2:700:0", true));
  EXPECT_NO_THROW(judder::require_physical_results(uni.series, p_uni));
  const auto& T = uni.series.torque_Nm;
  EXPECT_GE(*std::min_element(T.begin(), T.end()), 0.0);
  // ... and some contact did open: the torque reaches 0 (both pads off) at times.
  EXPECT_LT(*std::min_element(T.begin(), T.end()), 1.0);
}
