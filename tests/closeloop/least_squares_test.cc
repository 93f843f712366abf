// The close-loop's least squares (least_squares.h): the box-constrained Levenberg-Marquardt
// against a closed-form optimum, the active set at a bound, profiling out directions, and the
// uncertainty: classical and cluster-robust agree for white noise and the robust one covers a
// misfit correlated in time (Monte Carlo coverage).
#include "closeloop/least_squares.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace closeloop;

namespace {
// y = 2 + 3 exp(-t / 0.4) + noise, parameters scaled to boxes a in [0, 5], b in [0, 10],
// tau in [0.05, 2].
struct Decay {
  std::vector<double> t, y;
  double a(const Eigen::VectorXd& x) const { return 5 * x(0); }
  double b(const Eigen::VectorXd& x) const { return 10 * x(1); }
  double tau(const Eigen::VectorXd& x) const { return 0.05 + 1.95 * x(2); }
  Eigen::VectorXd residual(const Eigen::VectorXd& x, double sigma) const {
    Eigen::VectorXd z(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      z(i) = (y[i] - a(x) - b(x) * std::exp(-t[i] / tau(x))) / sigma;
    return z;
  }
};

Decay decay(std::mt19937_64& rng, double sigma, double block_error = 0.0, int n = 200) {
  Decay d;
  std::normal_distribution<double> g(0.0, 1.0);
  double e = 0;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * i / n;
    if (i % 20 == 0)
      e = block_error * g(rng); // a misfit constant over blocks of 20 samples
    d.t.push_back(t);
    d.y.push_back(2 + 3 * std::exp(-t / 0.4) + sigma * g(rng) + e);
  }
  return d;
}
} // namespace

TEST(LeastSquares, LevenbergMarquardtFindsTheOptimumOfANonlinearFit) {
  std::mt19937_64 rng(1);
  const Decay d = decay(rng, 0.01);
  const auto f = [&](const Eigen::VectorXd& x) { return d.residual(x, 0.01); };
  const Eigen::VectorXd x0 = Eigen::Vector3d(0.2, 0.2, 0.8);
  LeastSquaresOptions o;
  o.max_iterations = 50;
  const auto r = minimize_in_box(f, x0, Eigen::VectorXd::Constant(3, 1e-6), o);
  EXPECT_NEAR(d.a(r.x), 2.0, 0.01);
  EXPECT_NEAR(d.b(r.x), 3.0, 0.02);
  EXPECT_NEAR(d.tau(r.x), 0.4, 0.005);
  EXPECT_NEAR(r.rss / d.t.size(), 1.0, 0.25); // noise only left
}

TEST(LeastSquares, AParameterPushedOutOfItsBoxStaysAtTheBoundAndTheOthersConverge) {
  // The best a is 2, but its box is [0, 1.5] (x in [0, 0.3] scaled): it must end at 1.5 and
  // b, tau still fit.
  std::mt19937_64 rng(2);
  const Decay d = decay(rng, 0.01);
  const auto f = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd y = x;
    y(0) = 0.3 * x(0);
    return d.residual(y, 0.01);
  };
  LeastSquaresOptions o;
  o.max_iterations = 60;
  const auto r =
      minimize_in_box(f, Eigen::Vector3d(0.5, 0.2, 0.8), Eigen::VectorXd::Constant(3, 1e-6), o);
  EXPECT_NEAR(r.x(0), 1.0, 1e-9);
  // With a held at 1.5 the decay absorbs the rest: the fit is far better than at the start.
  EXPECT_LT(r.rss, 0.2 * f(Eigen::Vector3d(1.0, 0.2, 0.8)).squaredNorm());
}

TEST(LeastSquares, ProfilingRemovesTheProfiledDirectionsExactly) {
  Eigen::MatrixXd A(5, 3);
  A << 1, 2, 3, 0, 1, 1, 1, 0, 1, 2, 2, 4, 0, 0, 0; // third column = first + second
  const Eigen::MatrixXd Q = orthonormal_basis(A);
  EXPECT_EQ(Q.cols(), 2);
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(5, 1, 5);
  const Eigen::VectorXd r = project_out(Q, v);
  EXPECT_LT((A.transpose() * r).norm(), 1e-12);
  EXPECT_NEAR(project_out(Q, r).norm(), r.norm(), 1e-12);
}

TEST(LeastSquares, RobustAndClassicalSigmaAgreeForWhiteNoiseAndCover) {
  // 300 fits: the 2-sigma interval covers the truth of tau in ~95 % of them; the robust sigma
  // (10 clusters of 20 samples) is within 25 % of the classical one on average.
  std::mt19937_64 rng(3);
  int covered = 0;
  double ratio = 0;
  const int m = 300;
  std::vector<int> clusters;
  for (int i = 0; i < 200; ++i)
    clusters.push_back(i / 20);
  for (int k = 0; k < m; ++k) {
    const Decay d = decay(rng, 0.05);
    const auto f = [&](const Eigen::VectorXd& x) { return d.residual(x, 0.05); };
    LeastSquaresOptions o;
    o.max_iterations = 30;
    const auto r =
        minimize_in_box(f, Eigen::Vector3d(0.4, 0.3, 0.2), Eigen::VectorXd::Constant(3, 1e-6), o);
    const auto s = fit_statistics(r.J, r.z, clusters);
    covered += std::abs(d.tau(r.x) - 0.4) <= 2 * s.sigma(2) * 1.95;
    ratio += s.sigma_robust(2) / s.sigma_classical(2) / m;
  }
  EXPECT_GE(covered, 0.92 * m);
  EXPECT_NEAR(ratio, 1.0, 0.25);
}

TEST(LeastSquares, RobustSigmaCoversAMisfitCorrelatedInTime) {
  // A block-constant misfit (correlated over 20 samples) of 3 x the noise: the classical sigma
  // under-covers the truth of a; the reported sigma (robust) covers it in >= 80 % of fits.
  std::mt19937_64 rng(4);
  int covered = 0, covered_classical = 0;
  const int m = 300;
  std::vector<int> clusters;
  for (int i = 0; i < 200; ++i)
    clusters.push_back(i / 20);
  for (int k = 0; k < m; ++k) {
    const Decay d = decay(rng, 0.02, 0.06);
    const auto f = [&](const Eigen::VectorXd& x) { return d.residual(x, 0.02); };
    LeastSquaresOptions o;
    o.max_iterations = 30;
    const auto r =
        minimize_in_box(f, Eigen::Vector3d(0.4, 0.3, 0.2), Eigen::VectorXd::Constant(3, 1e-6), o);
    const auto s = fit_statistics(r.J, r.z, clusters);
    covered += std::abs(d.a(r.x) - 2.0) <= 2 * s.sigma(0) * 5;
    covered_classical += std::abs(d.a(r.x) - 2.0) <= 2 * s.sigma_classical(0) * 5;
  }
  EXPECT_GE(covered, 0.8 * m);
  EXPECT_LT(covered_classical, covered);
}

TEST(LeastSquares, BicPenalisesParametersByLogN) {
  EXPECT_NEAR(bic(100.0, 100, 0), 0.0, 1e-12);
  EXPECT_NEAR(bic(100.0, 100, 2), 2 * std::log(100.0), 1e-12);
}
