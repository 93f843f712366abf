#pragma once
// A stiff, accuracy-controlled one-step integrator for x' = f(t, x): the Rosenbrock method
// RODAS3 (Sandu et al., Atmos. Environ. 31, 1997; Hairer & Wanner II, Sec. IV.7), 4 stages,
// order 3, stiffly accurate and L-stable, with an embedded 2nd-order solution for the error
// estimate. Each stage solves one linear system with the same matrix
//   G = I / (h gamma) - J,   J = df/dx(t_n, x_n),   gamma = 1/2,
//   G k_i = f(t_n + alpha_i h, x_n + sum_j a_ij k_j) + sum_j (c_ij / h) k_j + gamma_i h df/dt,
//   x_{n+1} = x_n + sum_i m_i k_i,     error = k_4 (= x_{n+1} - embedded solution).
// Being L-stable, the pads' rotation mode (~87 kHz, heavily damped) is damped out at step sizes
// that follow the 20-40 Hz judder, instead of dictating them as in an explicit method.
// A Rosenbrock method needs the exact Jacobian for its order: the operator provides it (and the
// model's hand-written one is checked against finite differences in the tests).
#include "common/errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace judder {

/// The operator of x' = f(t, x) with its Jacobians (mfem's TimeDependentOperator, fixed size).
template <int N>
class OdeOperator {
public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  virtual ~OdeOperator() = default;
  /// f(t, x).
  virtual void rhs(double t, const Eigen::Ref<const Vector>& x, Eigen::Ref<Vector> dxdt) const = 0;
  /// df/dx at (t, x).
  virtual void
  jacobian(double t, const Eigen::Ref<const Vector>& x, Eigen::Ref<Matrix> J) const = 0;
  /// df/dt at (t, x) (zero for an autonomous system).
  virtual void time_derivative(double /*t*/,
                               const Eigen::Ref<const Vector>& /*x*/,
                               Eigen::Ref<Vector> dfdt) const {
    dfdt.setZero();
  }
  /// Kinematic pairs (i, j): component i obeys x_i' = x_j, i.e. row i of the Jacobian is the
  /// unit row e_j, for every (t, x) (a position and its velocity). The integrator then solves
  /// its stage systems on the other components only (a Schur complement: 10 instead of 18
  /// unknowns for the judder model); j must not itself be the first of a pair. The declaration
  /// is checked against every Jacobian (std::logic_error if a row is not e_j). Default: none.
  virtual std::vector<std::pair<int, int>> kinematic_pairs() const { return {}; }
};

struct IntegratorOptions {
  double relative_tolerance = 1e-6;
  /// Absolute tolerance per component (units of that component); components with a zero here
  /// are controlled by the relative tolerance only.
  Eigen::VectorXd absolute_tolerance;
  double max_step = 1e-3;  ///< [s]
  double min_step = 1e-14; ///< [s]: below this, step() reports failure
  double safety = 0.9;
  double max_growth = 5.0;
  double min_shrink = 0.2;
};

/// The result of one attempted step.
struct StepResult {
  bool accepted = false;
  double error_norm = 0;       ///< weighted RMS of the error estimate (accepted if <= 1)
  double dt_next = 0;          ///< proposed next step [s] (never above max_step)
  int dominant_component = -1; ///< index of the largest weighted error (diagnostics)
};

template <int N>
class RosenbrockIntegrator {
public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  /// Pre: options.absolute_tolerance has N entries (>= 0), relative_tolerance > 0.
  RosenbrockIntegrator(const OdeOperator<N>& op, IntegratorOptions options)
      : op_(op)
      , opt_(std::move(options)) {
    common::require(opt_.absolute_tolerance.size() == N,
                    "RosenbrockIntegrator: absolute tolerance vector of the wrong size");
    common::require(opt_.relative_tolerance > 0, "RosenbrockIntegrator: relative tolerance <= 0");
    std::vector<bool> kinematic(N, false);
    for (const auto& [i, j] : op_.kinematic_pairs()) {
      if (i < 0 || i >= N || j < 0 || j >= N || i == j || kinematic[i])
        throw std::logic_error("RosenbrockIntegrator: invalid kinematic pair");
      kinematic[i] = true;
      pairs_.push_back({i, j});
    }
    for (const auto& [i, j] : pairs_)
      if (kinematic[j])
        throw std::logic_error("RosenbrockIntegrator: a kinematic pair's velocity is itself a "
                               "position of a pair");
    for (int i = 0; i < N; ++i)
      if (!kinematic[i])
        free_.push_back(i);
    slot_.assign(N, -1);
    for (std::size_t q = 0; q < free_.size(); ++q)
      slot_[free_[q]] = static_cast<int>(q);
  }

  /// Attempts one step of size dt from (t, x).
  /// Contract: on acceptance (error_norm <= 1) x becomes x(t + dt) (3rd order), t += dt and
  /// dt_next is the step the controller proposes; on rejection x and t are unchanged and
  /// dt_next < dt is the step to retry with. Throws NumericalError if the stage matrix is
  /// singular or the result is not finite on a step that is already at min_step.
  StepResult step(Vector& x, double& t, double dt) {
    // Coefficients of RODAS3 (lower-triangular a_ij, c_ij stored row-wise).
    static constexpr double gamma = 0.5;
    static constexpr double a21 = 0.0, a31 = 2.0, a32 = 0.0, a41 = 2.0, a42 = 0.0, a43 = 1.0;
    static constexpr double c21 = 4.0, c31 = 1.0, c32 = -1.0, c41 = 1.0, c42 = -1.0,
                            c43 = -8.0 / 3.0;
    static constexpr double alpha3 = 1.0, alpha4 = 1.0;
    static constexpr double gsum1 = 0.5, gsum2 = 1.5; // gamma_i = sum_j gamma_ij (0 for 3, 4)
    static constexpr double m1 = 2.0, m2 = 0.0, m3 = 1.0, m4 = 1.0;
    static constexpr double error_order = 3.0; // min(p, p_embedded) + 1

    // J, f and df/dt depend on (t, x) only: a retry after a rejected step (same t, same x, a
    // smaller dt) reuses them; only G and its factorisation change with dt. Bitwise equality,
    // so the result is the same as if they were evaluated again.
    if (!(have_start_ && t == t_start_ && x == x_start_)) {
      op_.jacobian(t, x, J_);
      check_kinematic_rows();
      op_.rhs(t, x, f0_);
      op_.time_derivative(t, x, dfdt_);
      ++n_rhs_;
      t_start_ = t;
      x_start_ = x;
      have_start_ = true;
      ++n_jacobian_;
    }
    factorize(1.0 / (dt * gamma));
    ++n_lu_;

    // Stage 1 and 2 use f(t_n, x_n) (a21 = 0): RODAS3 needs 3 new f evaluations per step (2
    // on a retry).
    Vector rhs = f0_ + gsum1 * dt * dfdt_;
    k1_ = solve(rhs);
    rhs = f0_ + (c21 / dt) * k1_ + gsum2 * dt * dfdt_;
    (void)a21;
    k2_ = solve(rhs);
    y_ = x + a31 * k1_ + a32 * k2_;
    op_.rhs(t + alpha3 * dt, y_, f_);
    rhs = f_ + (c31 * k1_ + c32 * k2_) / dt;
    k3_ = solve(rhs);
    y_ = x + a41 * k1_ + a42 * k2_ + a43 * k3_;
    op_.rhs(t + alpha4 * dt, y_, f_);
    rhs = f_ + (c41 * k1_ + c42 * k2_ + c43 * k3_) / dt;
    k4_ = solve(rhs);
    n_rhs_ += 2;

    const Vector xn = x + m1 * k1_ + m2 * k2_ + m3 * k3_ + m4 * k4_;
    // Weighted RMS norm of the error estimate k4 (Hairer-Wanner (4.11)).
    double s = 0, e_max = -1;
    StepResult r;
    for (int i = 0; i < N; ++i) {
      const double sc = opt_.absolute_tolerance(i) +
                        opt_.relative_tolerance * std::max(std::abs(x(i)), std::abs(xn(i)));
      const double e = sc > 0 ? k4_(i) / sc : 0.0;
      s += e * e;
      if (std::abs(e) > e_max)
        e_max = std::abs(e), r.dominant_component = i;
    }
    r.error_norm = std::sqrt(s / N);
    const bool finite = xn.allFinite() && std::isfinite(r.error_norm);
    if (!finite)
      r.error_norm = 1e10;
    const double fac =
        std::clamp(opt_.safety * std::pow(std::max(r.error_norm, 1e-10), -1.0 / error_order),
                   opt_.min_shrink, opt_.max_growth);
    r.accepted = finite && r.error_norm <= 1.0;
    r.dt_next = std::min(dt * (r.accepted ? fac : std::min(fac, 0.5)), opt_.max_step);
    if (r.accepted) {
      x = xn;
      t += dt;
      ++n_accepted_;
    } else {
      ++n_rejected_;
      if (dt <= opt_.min_step)
        throw common::NumericalError(common::cat(
            "Rosenbrock integrator: step size ", dt, " s at t = ", t,
            " s is below the minimum and the step is still rejected (error norm ", r.error_norm,
            (finite ? ")" : ", non-finite state)"), ": the model is unstable or ill-posed"));
      r.dt_next = std::max(r.dt_next, opt_.min_step);
    }
    return r;
  }

  std::size_t n_accepted() const { return n_accepted_; }
  std::size_t n_rejected() const { return n_rejected_; }
  std::size_t n_rhs() const { return n_rhs_; }
  std::size_t n_lu() const { return n_lu_; }
  /// Jacobian evaluations (one per step from a new (t, x); a retried step reuses it).
  std::size_t n_jacobian() const { return n_jacobian_; }
  const IntegratorOptions& options() const { return opt_; }

private:
  using Reduced = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>;
  using ReducedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>;

  /// The declared kinematic pairs against a newly evaluated Jacobian (once per (t, x), not per
  /// factorisation: a retried step refactorises the same J).
  void check_kinematic_rows() const {
    for (const auto& [i, j] : pairs_)
      for (int c = 0; c < N; ++c)
        if (J_(i, c) != (c == j ? 1.0 : 0.0))
          throw std::logic_error(common::cat("RosenbrockIntegrator: Jacobian row ", i,
                                             " is not the unit row of the declared pair (", i,
                                             ", ", j, ")"));
  }

  /// Factorises G = d I - J, on the non-kinematic components if there are kinematic pairs:
  /// row i of a pair (i, j) reads d k_i - k_j = b_i, so k_i = (b_i + k_j) / d, and the other
  /// rows become S k_free = b_free - G(free, i) b_i / d with S = G(free, free) + G(free, i) / d
  /// added to column j.
  void factorize(double d) {
    d_ = d;
    if (pairs_.empty()) {
      G_ = -J_;
      G_.diagonal().array() += d;
      lu_.compute(G_);
      return;
    }
    const int m = static_cast<int>(free_.size());
    S_.resize(m, m);
    for (int q = 0; q < m; ++q)
      for (int p = 0; p < m; ++p)
        S_(p, q) = -J_(free_[p], free_[q]) + (p == q ? d : 0.0);
    for (const auto& [i, j] : pairs_) {
      const int q = slot_[j];
      for (int p = 0; p < m; ++p)
        S_(p, q) -= J_(free_[p], i) / d; // G(free, i) = -J(free, i)
    }
    reduced_lu_.compute(S_);
  }

  /// k = G^-1 b with the factorisation of factorize().
  Vector solve(const Vector& b) {
    if (pairs_.empty())
      return lu_.solve(b);
    const int m = static_cast<int>(free_.size());
    ReducedVector r(m);
    for (int p = 0; p < m; ++p)
      r(p) = b(free_[p]);
    for (const auto& [i, j] : pairs_) {
      const double bi = b(i) / d_;
      for (int p = 0; p < m; ++p)
        r(p) += J_(free_[p], i) * bi; // - G(free, i) b_i / d
    }
    const ReducedVector kf = reduced_lu_.solve(r);
    Vector k;
    for (int p = 0; p < m; ++p)
      k(free_[p]) = kf(p);
    for (const auto& [i, j] : pairs_)
      k(i) = (b(i) + k(j)) / d_;
    return k;
  }

  const OdeOperator<N>& op_;
  IntegratorOptions opt_;
  Matrix J_, G_;
  Eigen::PartialPivLU<Matrix> lu_;
  std::vector<std::pair<int, int>> pairs_; // kinematic pairs (i, j)
  std::vector<int> free_;                  // the other components
  std::vector<int> slot_;                  // component -> its index in free_ (-1: kinematic)
  Reduced S_;
  Eigen::PartialPivLU<Reduced> reduced_lu_;
  double d_ = 0;
  Vector f0_, f_, dfdt_, k1_, k2_, k3_, k4_, y_;
  Vector x_start_;
  double t_start_ = 0;
  bool have_start_ = false;
  std::size_t n_accepted_ = 0, n_rejected_ = 0, n_rhs_ = 0, n_lu_ = 0, n_jacobian_ = 0;
};

} // namespace judder
