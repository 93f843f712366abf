#include "closeloop/least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace closeloop {

Eigen::MatrixXd forward_jacobian(const ResidualFunction& f,
                                 const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& z,
                                 const Eigen::VectorXd& steps,
                                 std::size_t* n_evaluations) {
  const Eigen::Index k = x.size();
  Eigen::MatrixXd J(z.size(), k);
  for (Eigen::Index j = 0; j < k; ++j) {
    Eigen::VectorXd xp = x;
    const double h = (x(j) + steps(j) <= 1.0) ? steps(j) : -steps(j);
    xp(j) += h;
    J.col(j) = (f(xp) - z) / h;
    if (n_evaluations)
      ++*n_evaluations;
  }
  return J;
}

LeastSquaresResult minimize_in_box(const ResidualFunction& f_raw,
                                   const Eigen::VectorXd& x0,
                                   const Eigen::VectorXd& steps,
                                   const LeastSquaresOptions& o,
                                   const Eigen::VectorXd* z0,
                                   const Eigen::MatrixXd* Q) {
  auto proj = [&](const Eigen::VectorXd& v) { return Q ? project_out(*Q, v) : v; };
  LeastSquaresResult r;
  r.x = x0.cwiseMax(0.0).cwiseMin(1.0);
  Eigen::VectorXd z_raw;
  if (z0) {
    z_raw = *z0;
  } else {
    z_raw = f_raw(r.x);
    ++r.n_evaluations;
  }
  r.z = proj(z_raw);
  r.rss = r.z.squaredNorm();
  const Eigen::Index k = r.x.size();
  auto jac = [&]() {
    r.J_raw = forward_jacobian(f_raw, r.x, z_raw, steps, &r.n_evaluations);
    r.J = Q ? project_out(*Q, r.J_raw) : r.J_raw;
  };
  jac();
  if (k == 0)
    return r;
  double lambda = 1e-3;
  for (int it = 0; it < o.max_iterations; ++it) {
    const Eigen::MatrixXd JtJ = r.J.transpose() * r.J;
    const Eigen::VectorXd g = r.J.transpose() * r.z;
    // Active set: a parameter at a bound of its box whose descent direction points out of the
    // box is held there for this iteration (projecting the full step instead distorts it and
    // can stall the fit next to a bound).
    std::vector<bool> active(k, false);
    for (Eigen::Index j = 0; j < k; ++j)
      active[j] = (r.x(j) <= 1e-12 && g(j) > 0) || (r.x(j) >= 1 - 1e-12 && g(j) < 0);
    bool accepted = false, converged = false;
    for (int tries = 0; tries < o.max_tries && !accepted; ++tries) {
      Eigen::MatrixXd A = JtJ;
      Eigen::VectorXd rhs = -g;
      for (Eigen::Index j = 0; j < k; ++j) {
        A(j, j) += lambda * std::max(JtJ(j, j), 1e-12) + 1e-14;
        if (active[j]) {
          A.row(j).setZero();
          A.col(j).setZero();
          A(j, j) = 1.0;
          rhs(j) = 0.0;
        }
      }
      const Eigen::VectorXd dx = A.ldlt().solve(rhs);
      const Eigen::VectorXd x_new = (r.x + dx).cwiseMax(0.0).cwiseMin(1.0);
      if (!dx.allFinite() || (x_new - r.x).norm() < 1e-10) {
        converged = true;
        break;
      }
      const Eigen::VectorXd zr_new = f_raw(x_new);
      ++r.n_evaluations;
      const Eigen::VectorXd z_new = proj(zr_new);
      const double rss_new = z_new.squaredNorm();
      if (std::isfinite(rss_new) && rss_new < r.rss) {
        const double gain = (r.rss - rss_new) / std::max(r.rss, 1e-300);
        r.x = x_new, r.z = z_new, r.rss = rss_new, z_raw = zr_new;
        lambda = std::max(lambda / 3.0, 1e-9);
        accepted = true;
        jac();
        if (gain < o.min_gain)
          converged = true;
      } else {
        lambda *= 4.0;
      }
    }
    r.iterations = it + 1;
    if (!accepted || converged)
      break;
  }
  return r;
}

FitStatistics fit_statistics(const Eigen::MatrixXd& J,
                             const Eigen::VectorXd& z,
                             const std::vector<int>& cluster) {
  FitStatistics s;
  const Eigen::Index k = J.cols();
  const double n = static_cast<double>(J.rows());
  s.unidentified.assign(k, false);
  s.sigma = Eigen::VectorXd::Constant(k, std::numeric_limits<double>::infinity());
  s.sigma_classical = s.sigma;
  s.sigma_robust = s.sigma;
  s.covariance = Eigen::MatrixXd::Zero(k, k);
  if (k == 0)
    return s;
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJ);
  const double emax = es.eigenvalues().cwiseAbs().maxCoeff();
  Eigen::MatrixXd inv = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const double e = es.eigenvalues()(i);
    if (e > 1e-10 * std::max(emax, 1e-300) && e > 0)
      inv += es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose() / e;
    else
      for (Eigen::Index j = 0; j < k; ++j)
        if (std::abs(es.eigenvectors()(j, i)) > 1e-3)
          s.unidentified[j] = true;
  }
  const double s2 = z.squaredNorm() / std::max(1.0, n - static_cast<double>(k));
  const Eigen::MatrixXd classical = s2 * inv;
  Eigen::MatrixXd robust = classical;
  if (!cluster.empty() && static_cast<Eigen::Index>(cluster.size()) == J.rows()) {
    std::map<int, Eigen::VectorXd> score;
    for (Eigen::Index i = 0; i < J.rows(); ++i) {
      auto it = score.find(cluster[i]);
      if (it == score.end())
        it = score.emplace(cluster[i], Eigen::VectorXd::Zero(k)).first;
      it->second += J.row(i).transpose() * z(i);
    }
    const double G = static_cast<double>(score.size());
    if (G >= 2) {
      Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(k, k);
      for (const auto& [c, g] : score)
        meat += g * g.transpose();
      robust = (G / (G - 1.0)) * inv * meat * inv;
    }
  }
  s.covariance = classical;
  for (Eigen::Index j = 0; j < k; ++j) {
    s.sigma_classical(j) = std::sqrt(std::max(0.0, classical(j, j)));
    s.sigma_robust(j) = std::sqrt(std::max(0.0, robust(j, j)));
    if (robust(j, j) > classical(j, j)) {
      // Inflate row and column j so that the covariance stays a covariance.
      const double f = std::sqrt(robust(j, j) / std::max(classical(j, j), 1e-300));
      s.covariance.row(j) *= f;
      s.covariance.col(j) *= f;
    }
    s.sigma(j) = s.unidentified[j] ? std::numeric_limits<double>::infinity()
                                   : std::max(s.sigma_classical(j), s.sigma_robust(j));
  }
  return s;
}

double bic(double rss, std::size_t n, int k) {
  const double nn = static_cast<double>(std::max<std::size_t>(n, 1));
  return nn * std::log(std::max(rss, 1e-300) / nn) + k * std::log(nn);
}

Eigen::MatrixXd orthonormal_basis(const Eigen::MatrixXd& A) {
  if (A.cols() == 0 || A.rows() == 0)
    return Eigen::MatrixXd(A.rows(), 0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU);
  const auto& sv = svd.singularValues();
  const double smax = sv.size() ? sv(0) : 0.0;
  Eigen::Index r = 0;
  while (r < sv.size() && sv(r) > 1e-9 * std::max(smax, 1e-300))
    ++r;
  return svd.matrixU().leftCols(r);
}

Eigen::VectorXd project_out(const Eigen::MatrixXd& Q, const Eigen::VectorXd& v) {
  if (Q.cols() == 0)
    return v;
  return v - Q * (Q.transpose() * v);
}

Eigen::MatrixXd project_out(const Eigen::MatrixXd& Q, const Eigen::MatrixXd& V) {
  if (Q.cols() == 0)
    return V;
  return V - Q * (Q.transpose() * V);
}

} // namespace closeloop
