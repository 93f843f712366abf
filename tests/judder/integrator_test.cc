// RODAS3: observed order on problems with exact solutions, L-stability on a stiff problem,
// the step contract (rejection leaves the state untouched) and error control.
#include "judder/rosenbrock_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace {

using Vec2 = Eigen::Matrix<double, 2, 1>;
using Mat2 = Eigen::Matrix<double, 2, 2>;

// Damped oscillator x'' + 2 zeta w x' + w^2 x = 0.
class Oscillator : public judder::OdeOperator<2> {
public:
  double w = 2 * M_PI * 40, zeta = 0.05;
  void rhs(double, const Eigen::Ref<const Vec2>& x, Eigen::Ref<Vec2> f) const override {
    f << x(1), -w * w * x(0) - 2 * zeta * w * x(1);
  }
  void jacobian(double, const Eigen::Ref<const Vec2>&, Eigen::Ref<Mat2> J) const override {
    J << 0, 1, -w * w, -2 * zeta * w;
  }
  Vec2 exact(double t) const { // x(0) = 1, x'(0) = 0
    const double wd = w * std::sqrt(1 - zeta * zeta), s = zeta * w;
    const double x = std::exp(-s * t) * (std::cos(wd * t) + s / wd * std::sin(wd * t));
    const double v = -std::exp(-s * t) * (w * w / wd) * std::sin(wd * t);
    return Vec2(x, v);
  }
};

// Prothero-Robinson: y' = lambda (y - g(t)) + g'(t), y = g for y(0) = g(0); second component
// keeps the system 2-dimensional (y2' = -y2, exact e^-t). Non-autonomous: exercises df/dt.
class ProtheroRobinson : public judder::OdeOperator<2> {
public:
  double lambda = -1e6;
  static double g(double t) { return std::sin(t) + 2; }
  void rhs(double t, const Eigen::Ref<const Vec2>& x, Eigen::Ref<Vec2> f) const override {
    f << lambda * (x(0) - g(t)) + std::cos(t), -x(1);
  }
  void jacobian(double, const Eigen::Ref<const Vec2>&, Eigen::Ref<Mat2> J) const override {
    J << lambda, 0, 0, -1;
  }
  void time_derivative(double t, const Eigen::Ref<const Vec2>&, Eigen::Ref<Vec2> d) const override {
    d << -lambda * std::cos(t) - std::sin(t), 0;
  }
};

judder::IntegratorOptions loose() {
  judder::IntegratorOptions o;
  o.relative_tolerance = 1e10; // accept every step: fixed-step convergence study
  o.absolute_tolerance = Eigen::VectorXd::Constant(2, 1e10);
  o.max_step = 1.0;
  return o;
}

template <class Op>
double
fixed_step_error(const Op& op, Vec2 x, double t_end, int n, Vec2 (*exact)(const Op&, double)) {
  judder::RosenbrockIntegrator<2> integ(op, loose());
  double t = 0;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    const auto r = integ.step(x, t, h);
    EXPECT_TRUE(r.accepted);
  }
  return (x - exact(op, t_end)).norm();
}

TEST(Rodas3, ObservedOrderIsThreeOnTheDampedOscillator) {
  Oscillator op;
  auto exact = [](const Oscillator& o, double t) { return o.exact(t); };
  double e_prev = 0;
  const double T = 0.1; // four periods
  for (int k = 0; k < 4; ++k) {
    const int n = 100 << k;
    const double e = fixed_step_error<Oscillator>(op, Vec2(1, 0), T, n, exact);
    if (k > 0) {
      const double order = std::log2(e_prev / e);
      EXPECT_GT(order, 2.8) << "n = " << n;
      EXPECT_LT(order, 3.3) << "n = " << n;
    }
    e_prev = e;
  }
}

TEST(Rodas3, StiffNonAutonomousProblemIsAccurateAtStepsFarAboveTheStiffTimeScale) {
  // h |lambda| = 1e4: an explicit method would explode; the L-stable, stiffly accurate method
  // follows y = g(t). Its stiff component shows the known order reduction of Rosenbrock methods
  // on Prothero-Robinson (observed order 1 at h lambda = -1e4, with an error already below 1e-6),
  // while the non-stiff component keeps order 3.
  ProtheroRobinson op;
  auto run = [&](int n) {
    judder::RosenbrockIntegrator<2> integ(op, loose());
    Vec2 x(2, 1);
    double t = 0;
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(integ.step(x, t, 1.0 / n).accepted);
    return Vec2(std::abs(x(0) - ProtheroRobinson::g(1.0)), std::abs(x(1) - std::exp(-1.0)));
  };
  const Vec2 e1 = run(100), e2 = run(200);
  EXPECT_LT(e1(0), 1e-6);
  EXPECT_LT(e2(0), e1(0));
  EXPECT_GT(std::log2(e1(0) / e2(0)), 0.9);
  EXPECT_GT(std::log2(e1(1) / e2(1)), 2.8);
  EXPECT_LT(std::log2(e1(1) / e2(1)), 3.3);
}

TEST(Rodas3, RejectedStepLeavesStateAndTimeUnchanged) {
  Oscillator op;
  judder::IntegratorOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = Eigen::VectorXd::Constant(2, 1e-12);
  judder::RosenbrockIntegrator<2> integ(op, o);
  Vec2 x(1, 0);
  double t = 0;
  const auto r = integ.step(x, t, 1e-2); // far too large for 1e-10
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(t, 0.0);
  EXPECT_EQ(x, Vec2(1, 0));
  EXPECT_LT(r.dt_next, 1e-2);
}

TEST(Rodas3, AdaptiveStepsMeetTheRequestedAccuracy) {
  Oscillator op;
  for (double tol : {1e-5, 1e-8}) {
    judder::IntegratorOptions o;
    o.relative_tolerance = tol;
    o.absolute_tolerance = Eigen::VectorXd::Constant(2, tol);
    o.max_step = 1e-2;
    judder::RosenbrockIntegrator<2> integ(op, o);
    Vec2 x(1, 0);
    double t = 0, dt = 1e-5;
    const double T = 0.25; // ten periods
    while (t < T) {
      const auto r = integ.step(x, t, std::min(dt, T - t));
      dt = r.dt_next;
    }
    const double e = (x - op.exact(T)).norm() / op.exact(0).norm();
    // Local control gives a global error a modest multiple of the tolerance (10 periods).
    EXPECT_LT(e, 300 * tol) << "tol " << tol;
  }
}

// Counts the operator's evaluations, to check what a retried step evaluates again.
class CountingOscillator : public Oscillator {
public:
  mutable int n_jacobian = 0, n_rhs = 0;
  void rhs(double t, const Eigen::Ref<const Vec2>& x, Eigen::Ref<Vec2> f) const override {
    ++n_rhs;
    Oscillator::rhs(t, x, f);
  }
  void jacobian(double t, const Eigen::Ref<const Vec2>& x, Eigen::Ref<Mat2> J) const override {
    ++n_jacobian;
    Oscillator::jacobian(t, x, J);
  }
};

TEST(Rodas3, ARetriedStepReusesTheJacobianAndGivesTheResultOfAFreshStep) {
  judder::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = Eigen::VectorXd::Constant(2, 1e-10);
  CountingOscillator op;
  judder::RosenbrockIntegrator<2> integ(op, o);
  Vec2 x(1, 0);
  double t = 0;
  const auto rejected = integ.step(x, t, 1e-2);
  ASSERT_FALSE(rejected.accepted);
  EXPECT_EQ(op.n_jacobian, 1);
  EXPECT_EQ(op.n_rhs, 3);
  const auto retried = integ.step(x, t, rejected.dt_next);
  EXPECT_EQ(op.n_jacobian, 1); // same (t, x): J, f(t, x) reused
  EXPECT_EQ(op.n_rhs, 5);      // the two stage evaluations only
  EXPECT_EQ(integ.n_jacobian(), 1u);
  EXPECT_EQ(integ.n_rhs(), 5u);

  // The same step taken by an integrator that never saw the rejected one: bitwise equal.
  CountingOscillator op2;
  judder::RosenbrockIntegrator<2> fresh(op2, o);
  Vec2 x2(1, 0);
  double t2 = 0;
  const auto direct = fresh.step(x2, t2, rejected.dt_next);
  EXPECT_EQ(retried.accepted, direct.accepted);
  EXPECT_EQ(retried.error_norm, direct.error_norm);
  EXPECT_EQ(retried.dt_next, direct.dt_next);
  EXPECT_EQ(x, x2);
  EXPECT_EQ(t, t2);

  // After a rejection, a different state at the same time is evaluated afresh.
  CountingOscillator op3;
  judder::RosenbrockIntegrator<2> other(op3, o);
  Vec2 z(1, 0);
  double tz = 0;
  ASSERT_FALSE(other.step(z, tz, 1e-2).accepted);
  z(0) = 0.5;
  other.step(z, tz, 1e-6);
  EXPECT_EQ(op3.n_jacobian, 2);
}

// The oscillator with its kinematic pair declared (x' = v): the integrator solves for k_v alone.
class KinematicOscillator : public Oscillator {
public:
  std::vector<std::pair<int, int>> kinematic_pairs() const override { return {{0, 1}}; }
};

TEST(Rodas3, DeclaredKinematicPairsGiveTheStepsOfTheFullSolveToRounding) {
  judder::IntegratorOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = Eigen::VectorXd::Constant(2, 1e-10);
  o.max_step = 1e-2;
  Oscillator full_op;
  KinematicOscillator reduced_op;
  judder::RosenbrockIntegrator<2> full(full_op, o), reduced(reduced_op, o);
  Vec2 xf(1, 0), xr(1, 0);
  double tf = 0, tr = 0, dtf = 1e-5, dtr = 1e-5;
  for (int n = 0; n < 200; ++n) {
    dtf = full.step(xf, tf, dtf).dt_next;
    dtr = reduced.step(xr, tr, dtr).dt_next;
  }
  EXPECT_EQ(full.n_accepted(), reduced.n_accepted());
  EXPECT_NEAR(tf, tr, 1e-12 * tf);
  EXPECT_LT((xf - xr).norm(), 1e-9 * xf.norm());
  // Both against the exact solution, so that "equal" is not "equally wrong".
  EXPECT_LT((xr - reduced_op.exact(tr)).norm(), 1e-5);
}

// A declaration that the Jacobian does not honour is refused at the first step.
class WronglyDeclaredOscillator : public Oscillator {
public:
  std::vector<std::pair<int, int>> kinematic_pairs() const override { return {{1, 0}}; }
};

TEST(Rodas3, AKinematicPairTheJacobianDoesNotHaveIsAProgrammingError) {
  WronglyDeclaredOscillator op;
  judder::IntegratorOptions o;
  o.absolute_tolerance = Eigen::VectorXd::Constant(2, 1e-8);
  judder::RosenbrockIntegrator<2> integ(op, o);
  Vec2 x(1, 0);
  double t = 0;
  EXPECT_THROW(integ.step(x, t, 1e-4), std::logic_error);
}

} // namespace
