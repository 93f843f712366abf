#pragma once
// Box-constrained nonlinear least squares for the close-loop's fits (calibration, candidate
// effects, joint refits): minimise ||z(x)||^2 over x in [0, 1]^k (every parameter scaled to its
// search box), and the statistics at the optimum.
//
// Levenberg-Marquardt with a forward-difference Jacobian (per-parameter steps, taken inward at a
// bound), damped normal equations (J^T J + lambda diag(J^T J)) dx = -J^T z, steps projected on
// the box, lambda / 3 on success and x 4 on failure (Ceres' and MINPACK's classic strategy).
//
// Statistics (n residuals, k parameters):
//   classical   cov = s^2 (J^T J)^-1, s^2 = RSS / (n - k) (the reduced chi^2 absorbs a noise
//               estimate that is off);
//   robust      cov = G/(G-1) (J^T J)^-1 [sum_g (J_g^T z_g)(J_g^T z_g)^T] (J^T J)^-1 with the
//               residuals grouped in G clusters (time windows of the runs): a misfit that the
//               model cannot remove, correlated in time, inflates it where white noise does not
//               (the cluster-robust "sandwich", Liang & Zeger 1986);
//   the reported sigma is the larger of the two, per parameter; an eigenvalue of J^T J below
//   1e-10 of the largest marks its parameters unidentified (sigma = inf).
#include <Eigen/Dense>

#include <cstddef>
#include <functional>
#include <vector>

namespace closeloop {

using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

struct LeastSquaresOptions {
  int max_iterations = 12;
  int max_tries = 6;      ///< damping increases per iteration before giving up
  double min_gain = 1e-7; ///< relative RSS decrease below which the fit has converged
};

struct LeastSquaresResult {
  Eigen::VectorXd x;     ///< optimum (box-scaled)
  Eigen::VectorXd z;     ///< residual at x (projected if a basis Q was given)
  Eigen::MatrixXd J;     ///< Jacobian at x (box-scaled; projected if Q was given)
  Eigen::MatrixXd J_raw; ///< Jacobian of f itself at x (before any projection)
  double rss = 0;        ///< ||z||^2
  std::size_t n_evaluations = 0;
  int iterations = 0;
};

/// Forward-difference Jacobian of f at x (z = f(x)); steps[j] in box units, taken inward
/// (negative) where x_j + step > 1.
Eigen::MatrixXd forward_jacobian(const ResidualFunction& f,
                                 const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& z,
                                 const Eigen::VectorXd& steps,
                                 std::size_t* n_evaluations = nullptr);

/// LM from x0 (z0: f(x0) if already known, unprojected). If Q (orthonormal columns) is given,
/// the residual minimised is (I - Q Q^T) f(x): the directions of Q (the calibration's and the
/// model's other parameters, linearised) are profiled out, so a candidate only gets credit for
/// what they cannot explain.
LeastSquaresResult minimize_in_box(const ResidualFunction& f,
                                   const Eigen::VectorXd& x0,
                                   const Eigen::VectorXd& steps,
                                   const LeastSquaresOptions& options,
                                   const Eigen::VectorXd* z0 = nullptr,
                                   const Eigen::MatrixXd* Q = nullptr);

struct FitStatistics {
  Eigen::MatrixXd covariance; ///< box units: the larger of classical and robust (per diagonal)
  Eigen::VectorXd sigma;      ///< sqrt of the diagonal (inf: unidentified), box units
  Eigen::VectorXd sigma_classical, sigma_robust;
  std::vector<bool> unidentified;
};

/// Statistics at an optimum: J (n x k), z (n), cluster[i] the group of residual i (empty: no
/// robust estimate).
FitStatistics
fit_statistics(const Eigen::MatrixXd& J, const Eigen::VectorXd& z, const std::vector<int>& cluster);

/// BIC = n ln(RSS / n) + k ln n.
double bic(double rss, std::size_t n, int k);

/// An orthonormal basis of the column space of A (rank by singular values above 1e-9 of the
/// largest), and the projection onto its complement.
Eigen::MatrixXd orthonormal_basis(const Eigen::MatrixXd& A);
Eigen::VectorXd project_out(const Eigen::MatrixXd& Q, const Eigen::VectorXd& v);
Eigen::MatrixXd project_out(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& V);

} // namespace closeloop
