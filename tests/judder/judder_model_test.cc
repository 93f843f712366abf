// The 8-DOF model's structure: symmetric positive-definite stiffness, stability of the
// frictionless and the default linearised system, the static gain of NOTES 3 and the hand-written
// Jacobian against finite differences.
#include "judder/judder_model.h"
#include "judder/judder_simulation.h"
#include "judder_test_support.h"

#include "common/thermal_dtv_table.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

namespace {

using judder::JudderModel;

JudderModel::Parameters paper_parameters() {
  return judder::testing::parameters().model_parameters();
}

// The model with the paper's parameters and the default magic-formula friction law.
JudderModel paper_model() {
  const auto rp = judder::testing::parameters();
  return JudderModel(rp.model_parameters(),
                     std::make_shared<judder::MagicFormulaFriction>(rp.friction_options()),
                     nullptr);
}

Eigen::Matrix<double, 16, 16> first_order_matrix(const JudderModel::Matrix& J) {
  return J.block<16, 16>(0, 0);
}

double max_real_part(const Eigen::Matrix<double, 16, 16>& A) {
  Eigen::EigenSolver<Eigen::Matrix<double, 16, 16>> es(A);
  return es.eigenvalues().real().maxCoeff();
}

TEST(JudderModel, FrictionlessStiffnessMatrixIsSymmetricPositiveDefinite) {
  const JudderModel model = paper_model();
  const JudderModel::Matrix8 K = model.stiffness_matrix();
  // Symmetry is the check that kinematics and moment equations come from one derivation
  // (erratum 1: the printed outer-pad kinematics give an indefinite, non-symmetric K).
  EXPECT_LE((K - K.transpose()).norm(), 1e-12 * K.norm());
  Eigen::SelfAdjointEigenSolver<JudderModel::Matrix8> es(0.5 * (K + K.transpose()));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  const JudderModel::Matrix8 C = model.damping_matrix();
  EXPECT_LE((C - C.transpose()).norm(), 1e-12 * C.norm());
}

TEST(JudderModel, FrictionlessLinearSystemIsAsymptoticallyStable) {
  const JudderModel model = paper_model();
  const JudderModel::Matrix8 M = model.mass_matrix();
  Eigen::Matrix<double, 16, 16> A = Eigen::Matrix<double, 16, 16>::Zero();
  A.block<8, 8>(0, 8).setIdentity();
  A.block<8, 8>(8, 0) = -M.inverse() * model.stiffness_matrix();
  A.block<8, 8>(8, 8) = -M.inverse() * model.damping_matrix();
  EXPECT_LT(max_real_part(A), 0.0);
}

TEST(JudderModel, PadRotationModeSitsNear87kHzWithThePapersInertia) {
  // Why the integrator must be stiff (NOTES 12): J = 9e-7 kg m^2 puts the pad rotation far
  // above the judder frequencies.
  const JudderModel model = paper_model();
  const JudderModel::Matrix8 K = model.stiffness_matrix();
  const auto& p = model.parameters();
  const double f = std::sqrt(K(JudderModel::theta_i, JudderModel::theta_i) / p.J_pi) / (2 * M_PI);
  EXPECT_GT(f, 5e4);
  EXPECT_LT(f, 1.2e5);
}

TEST(JudderModel, LinearisedModelWithDefaultFrictionIsStable) {
  const auto rp = judder::testing::parameters();
  judder::JudderSimulation sim(rp, std::make_shared<judder::ThicknessExcitation>());
  JudderModel::Vector x = sim.initial_state();
  JudderModel::Matrix J;
  sim.model().jacobian(0.0, x, J);
  EXPECT_LT(max_real_part(first_order_matrix(J)), 0.0);
}

TEST(JudderModel, JacobianMatchesCentralFiniteDifferences) {
  auto rp = judder::testing::parameters(
      {"Friction/Pressure source=instantaneous", "Excitation/DTV0 harmonics=2:40:10; 3:8:70"});
  const auto ex = judder::make_excitation(rp);
  judder::JudderSimulation sim(rp, ex);
  const JudderModel& model = sim.model();
  // A state away from the Coulomb kinks (|v| ~ v_eps, loads non-zero) and from standstill.
  JudderModel::Vector x;
  x << 3e-6, -1e-6, 2e-5, -4e-6, 1.5e-6, -1e-5, 2.5e-6, 1e-8, // q
      3e-3, 5e-5, -2e-2, -2e-3, -7e-5, 3e-2, 2e-3, 1e-5,      // v
      1.234, 110.0;
  JudderModel::Matrix J;
  model.jacobian(0.3, x, J);
  JudderModel::Vector fp, fm;
  for (int k = 0; k < JudderModel::n_states; ++k) {
    const double h = 1e-6 * std::max(std::abs(x(k)), k < 8 ? 1e-5 : (k < 16 ? 1e-3 : 1.0));
    JudderModel::Vector xp = x, xm = x;
    xp(k) += h, xm(k) -= h;
    model.rhs(0.3, xp, fp);
    model.rhs(0.3, xm, fm);
    const JudderModel::Vector fd = (fp - fm) / (2 * h);
    const double scale = std::max(fd.norm(), J.col(k).norm());
    if (scale == 0)
      continue;
    EXPECT_LE((fd - J.col(k)).norm(), 1e-5 * scale) << "column " << k;
  }
}

// The model without its kinematic-pair declaration: the integrator's full 18 x 18 solve.
class UndeclaredPairs : public judder::OdeOperator<18> {
public:
  explicit UndeclaredPairs(const JudderModel& m)
      : m_(m) {}
  void rhs(double t, const Eigen::Ref<const Vector>& x, Eigen::Ref<Vector> f) const override {
    m_.rhs(t, x, f);
  }
  void jacobian(double t, const Eigen::Ref<const Vector>& x, Eigen::Ref<Matrix> J) const override {
    m_.jacobian(t, x, J);
  }
  void time_derivative(double t, const Eigen::Ref<const Vector>& x,
                       Eigen::Ref<Vector> d) const override {
    m_.time_derivative(t, x, d);
  }

private:
  const JudderModel& m_;
};

TEST(JudderModel, ReducedStageSolvesOnItsKinematicPairsFollowTheFullSolve) {
  // 0.05 s of the paper's stop (two revolutions, ~700 steps) with the thermal table's time
  // dependence absent and the magic formula on: the integrator's reduced (10 unknowns) and full
  // (18) solves of the same stage systems give the same trajectory up to rounding and its
  // amplification by the step-size control.
  auto rp = judder::testing::parameters({"Excitation/DTV0 harmonics=2:46:0"});
  const auto ex = judder::make_excitation(rp);
  judder::JudderSimulation sim(rp, ex);
  const JudderModel& model = sim.model();
  ASSERT_EQ(model.kinematic_pairs().size(), 9u);
  const UndeclaredPairs full_op(model);
  judder::IntegratorOptions o;
  o.relative_tolerance = 1e-7;
  o.absolute_tolerance = Eigen::VectorXd::Constant(18, 1e-12);
  o.max_step = 5e-4;
  judder::RosenbrockIntegrator<18> reduced(model, o), full(full_op, o);
  JudderModel::Vector xr = sim.quasi_static_state(0.0), xf = xr;
  double tr = 0, tf = 0, hr = 1e-6, hf = 1e-6;
  while (tr < 0.05)
    hr = reduced.step(xr, tr, std::min(hr, 0.05 - tr)).dt_next;
  while (tf < 0.05)
    hf = full.step(xf, tf, std::min(hf, 0.05 - tf)).dt_next;
  const auto pr = model.outputs(tr, xr), pf = model.outputs(tf, xf);
  EXPECT_NEAR(pr.pressure_Pa, pf.pressure_Pa, 1e-6 * pf.pressure_Pa);
  EXPECT_NEAR(pr.torque_Nm, pf.torque_Nm, 1e-6 * pf.torque_Nm);
  EXPECT_NEAR(xr(JudderModel::speed_index), xf(JudderModel::speed_index),
              1e-12 * xf(JudderModel::speed_index));
  EXPECT_GT(reduced.n_accepted(), 100u);
}

TEST(JudderModel, UniformOneMicronThickeningRaisesPressureBy0_0746Bar) {
  const JudderModel::Parameters p = paper_parameters();
  // Independent derivation (NOTES 3), by hand from Eqs. (1)-(4) at rest, frictionless: the inner
  // face moves +0.5 um and drives three contacts (3 k_p) in series with two piston contacts
  // (2 k_ph) and the hydraulic spring k_hc; the outer face moves -0.5 um against 3 k_p in series
  // with 2 k_pc (finger). The caliper (guide pins 2 (k_cc1 + k_cc2) = 4 k_cc to ground) balances
  // the two chains: k_in (d - x_c) = k_out (d + x_c) + 4 k_cc x_c.
  auto series = [](std::initializer_list<double> k) {
    double c = 0;
    for (double v : k)
      c += 1.0 / v;
    return 1.0 / c;
  };
  const double d = 0.5e-6;
  const double k_in = series({3 * 7.4e7, 2 * 4e8, 3.48e7});
  const double k_out = series({3 * 7.4e7, 2 * 3.48e7});
  const double k_g = 4 * 7.5e8;
  const double x_c = d * (k_in - k_out) / (k_in + k_out + k_g);
  const double dp_expected_bar = k_in * (d - x_c) / 1.96e-3 / 1e5;
  EXPECT_NEAR(dp_expected_bar, 0.0746, 0.01 * 0.0746);

  // The model: a thermal table holding a uniform 1 um thickening (mean included), frictionless
  // copy, static solve K q = F(u) with F the model's force at q = 0.
  JudderModel::Parameters pf = p;
  pf.constant_mu = true, pf.mu_constant = 0;
  pf.mu_ph = pf.mu_pc = pf.mu_pci = pf.mu_pco = 0;
  std::vector<double> ang;
  for (int k = 0; k <= 36; ++k)
    ang.push_back(10.0 * k);
  const common::ThermalDtvTable table(95.7, {0.0, 1.0}, ang,
                                      {std::vector<double>(37, 1.0), std::vector<double>(37, 1.0)});
  auto ex = std::make_shared<judder::ThicknessExcitation>();
  ex->set_thermal_table(table, 4, /*include_mean=*/true);
  const JudderModel model(pf, nullptr, ex);
  JudderModel::Vector x = JudderModel::Vector::Zero();
  x(JudderModel::speed_index) = 100;
  JudderModel::Vector f;
  model.rhs(0.5, x, f);
  const JudderModel::Matrix8 M = model.mass_matrix();
  const Eigen::Matrix<double, 8, 1> F = M * f.segment<8>(8);
  const Eigen::Matrix<double, 8, 1> q = model.stiffness_matrix().ldlt().solve(F);
  x.head<8>() = q;
  const double dp_model_bar = (model.outputs(0.5, x).pressure_Pa - p.P0) / 1e5;
  EXPECT_NEAR(dp_model_bar, dp_expected_bar, 1e-9 * dp_expected_bar);
}

TEST(JudderModel, LeadingContactSeesTheAngleTwelveDegreesAhead) {
  const JudderModel model = paper_model();
  EXPECT_NEAR(model.contact_offset(0), 12 * M_PI / 180, 1e-15);
  EXPECT_EQ(model.contact_offset(1), 0.0);
  EXPECT_NEAR(model.contact_offset(2), -12 * M_PI / 180, 1e-15);
}

TEST(JudderModel, CoulombAuxiliaryFrictionNeverAddsEnergy) {
  // Power of the four auxiliary friction forces on their sliding velocities (erratum 2).
  auto rp = judder::testing::parameters({"Excitation/DTV0 source=none"});
  judder::JudderSimulation sim(rp, judder::make_excitation(rp));
  const JudderModel& m = sim.model();
  const auto& p = m.parameters();
  std::srand(7);
  for (int trial = 0; trial < 200; ++trial) {
    JudderModel::Vector x = JudderModel::Vector::Random();
    x.head<8>() *= 1e-5;
    x.segment<8>(8) *= 1e-2;
    x(JudderModel::speed_index) = 100;
    const auto o = m.outputs(0, x);
    const double v_li = x(8 + JudderModel::x_ni) - p.L5 * x(8 + JudderModel::theta_i);
    const double v_lo = x(8 + JudderModel::x_no) - p.L5 * x(8 + JudderModel::theta_o);
    const double v_h = x(8 + JudderModel::x_ti) - p.L3 * x(8 + JudderModel::theta_i);
    const double v_c = x(8 + JudderModel::x_to) + p.L3 * x(8 + JudderModel::theta_o);
    EXPECT_GE(o.F_pci * v_li, 0.0);
    EXPECT_GE(o.F_pco * v_lo, 0.0);
    EXPECT_GE(o.F_rh * v_h, 0.0);
    EXPECT_GE(o.F_rc * v_c, 0.0);
  }
}

} // namespace
