#include "common/disc_kinematics.h"

#include "common/errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace common {

double median_spacing(const std::vector<double>& x) {
  if (x.size() < 2)
    return 0.0;
  std::vector<double> d(x.size() - 1);
  for (std::size_t i = 1; i < x.size(); ++i)
    d[i - 1] = x[i] - x[i - 1];
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

std::vector<double> fill_gaps(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = y.size();
  std::vector<double> out(y);
  std::vector<std::size_t> valid;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(y[k]))
      valid.push_back(k);
  if (valid.empty())
    return std::vector<double>(n, 0.0);
  for (std::size_t k = 0; k < valid.front(); ++k)
    out[k] = y[valid.front()];
  for (std::size_t k = valid.back() + 1; k < n; ++k)
    out[k] = y[valid.back()];
  for (std::size_t m = 1; m < valid.size(); ++m) {
    const std::size_t i = valid[m - 1], j = valid[m];
    for (std::size_t k = i + 1; k < j; ++k)
      out[k] = y[i] + (y[j] - y[i]) * (t[k] - t[i]) / (t[j] - t[i]);
  }
  return out;
}

std::vector<double> cumulative_trapezoid(const std::vector<double>& t,
                                         const std::vector<double>& y) {
  std::vector<double> I(t.size(), 0.0);
  for (std::size_t k = 1; k < t.size(); ++k)
    I[k] = I[k - 1] + 0.5 * (y[k] + y[k - 1]) * (t[k] - t[k - 1]);
  return I;
}

std::vector<double> integrate_speed_deg(const std::vector<double>& t,
                                        const std::vector<double>& speed_rpm) {
  std::vector<double> I = cumulative_trapezoid(t, speed_rpm);
  for (double& x : I)
    x *= 6.0; // 1 rpm = 6 deg/s
  return I;
}

bool speed_contradicts_angle(double revolutions_from_speed, double revolutions_from_angle) {
  return revolutions_from_angle >= 1.0 &&
         !(revolutions_from_speed >= 0.8 * revolutions_from_angle &&
           revolutions_from_speed <= 1.25 * revolutions_from_angle);
}

std::vector<double> unwrap_encoder_angle(const std::vector<double>& t,
                                         const std::vector<double>& a,
                                         const std::vector<double>& I) {
  const std::size_t n = t.size();
  std::vector<std::size_t> valid;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(a[k]))
      valid.push_back(k);
  require(!valid.empty(), "disc kinematics: the encoder angle has no valid sample");
  std::vector<double> u(n, 0.0);
  u[valid[0]] = a[valid[0]];
  for (std::size_t m = 1; m < valid.size(); ++m) {
    const std::size_t i = valid[m - 1], j = valid[m];
    const double raw = a[j] - a[i];
    const double predicted = I[j] - I[i];
    const double turns = std::round((predicted - raw) / 360.0);
    u[j] = u[i] + raw + 360.0 * turns;
    const double dI = I[j] - I[i];
    for (std::size_t k = i + 1; k < j; ++k)
      u[k] = u[i] + (u[j] - u[i]) * (dI > 0 ? (I[k] - I[i]) / dI : (t[k] - t[i]) / (t[j] - t[i]));
  }
  for (std::size_t k = 0; k < valid.front(); ++k)
    u[k] = u[valid.front()] - (I[valid.front()] - I[k]);
  for (std::size_t k = valid.back() + 1; k < n; ++k)
    u[k] = u[valid.back()] + (I[k] - I[valid.back()]);
  return u;
}

namespace {
// Uniform cubic B-spline weights of the four control points that act on local s in [0, 1].
void bspline_weights(double s, double w[4]) {
  const double s2 = s * s, s3 = s2 * s;
  w[0] = (1 - 3 * s + 3 * s2 - s3) / 6.0;
  w[1] = (4 - 6 * s2 + 3 * s3) / 6.0;
  w[2] = (1 + 3 * s + 3 * s2 - 3 * s3) / 6.0;
  w[3] = s3 / 6.0;
}

} // namespace

DiscKinematics DiscKinematics::fit(const std::vector<double>& t,
                                   const std::vector<double>& angle_deg,
                                   const std::vector<double>& speed_rpm,
                                   Options o) {
  require(t.size() == angle_deg.size() && t.size() == speed_rpm.size(),
          cat("disc kinematics: ", t.size(), " times, ", angle_deg.size(), " angles and ",
              speed_rpm.size(), " speeds"));
  require(o.knot_spacing_s > 0,
          cat("disc kinematics: knot spacing ", o.knot_spacing_s, " s must be > 0"));
  std::vector<std::size_t> valid;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(angle_deg[k]) && std::isfinite(t[k]))
      valid.push_back(k);
  require(valid.size() >= 8,
          cat("disc kinematics: ", valid.size(), " valid angle samples; at least 8 are needed"));
  require(angle_deg[valid.back()] - angle_deg[valid.front()] > 1.0,
          cat("disc kinematics: the disc turns by ",
              angle_deg[valid.back()] - angle_deg[valid.front()],
              " deg over the record: no stop to follow"));

  // Where the disc stands. (1) From the speed signal: the first sample from which every reading
  // of the next 50 ms is at or below max(standstill speed, 3 sigma of the speed's noise) (a
  // speed sensor reads zero, or noise about it, once the disc stands). (2) Failing that, the
  // angle's plateau at the end of the record: the first sample of the final encoder count (the
  // count estimated as the smallest step the angle makes). The spline covers the samples up to
  // the stop, so it sees the whole approach to standstill; its end is the stop.
  std::size_t k_stop = valid.back();
  bool at_standstill = false;
  {
    std::vector<double> d2;
    for (std::size_t k = 1; k + 1 < t.size(); ++k)
      if (std::isfinite(speed_rpm[k - 1]) && std::isfinite(speed_rpm[k]) &&
          std::isfinite(speed_rpm[k + 1]) &&
          !(speed_rpm[k - 1] == speed_rpm[k] && speed_rpm[k] == speed_rpm[k + 1]))
        d2.push_back(std::abs(speed_rpm[k + 1] - 2 * speed_rpm[k] + speed_rpm[k - 1]));
    double noise = 0;
    if (!d2.empty()) {
      std::nth_element(d2.begin(), d2.begin() + d2.size() / 2, d2.end());
      noise = 1.4826 * d2[d2.size() / 2] / std::sqrt(6.0);
    }
    const double threshold = std::max(o.standstill_speed_rpm, 3.0 * noise);
    for (std::size_t k = 0; k < t.size() && !at_standstill; ++k) {
      if (!std::isfinite(speed_rpm[k]) || !(t[k] > t[valid.front()]))
        continue;
      bool all = true, any = false;
      for (std::size_t j = k; j < t.size() && t[j] <= t[k] + 0.05; ++j)
        if (std::isfinite(speed_rpm[j])) {
          any = true;
          all = all && speed_rpm[j] <= threshold;
        }
      if (any && all && t.back() - t[k] >= 0.05) {
        k_stop = k;
        at_standstill = true;
      }
    }
    if (!at_standstill) {
      double q = std::numeric_limits<double>::infinity();
      for (std::size_t m = 1; m < valid.size(); ++m) {
        const double step = std::abs(angle_deg[valid[m]] - angle_deg[valid[m - 1]]);
        if (step > 1e-9)
          q = std::min(q, step);
      }
      const double a_last = angle_deg[valid.back()];
      std::size_t m = valid.size() - 1;
      while (m > 0 && std::abs(angle_deg[valid[m - 1]] - a_last) <= 0.5 * q)
        --m;
      if (t[valid.back()] - t[valid[m]] >= 0.02) {
        k_stop = valid[m];
        at_standstill = true;
      }
    }
  }
  std::vector<std::size_t> rows;
  for (const auto k : valid)
    if (k <= k_stop)
      rows.push_back(k);
  require(rows.size() >= 8, cat("disc kinematics: only ", rows.size(),
                                " angle samples before the disc stands (at t = ", t[k_stop],
                                " s); at least 8 are needed"));
  DiscKinematics d;
  d.t0_ = t[rows.front()];
  const double t1 = t[rows.back()];
  const std::size_t n_int = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil((t1 - d.t0_) / o.knot_spacing_s)));
  d.h_ = (t1 - d.t0_) / static_cast<double>(n_int);
  if (d.h_ <= 0)
    d.h_ = o.knot_spacing_s;
  const std::size_t n_c = n_int + 3;

  // Least squares for the control points: normal equations (banded), with a small penalty on
  // the third difference of the control points so that an interval without samples (a long
  // dropout) is bridged smoothly instead of left singular. The angle is referred to its first
  // value to keep the system well scaled.
  const double a_ref = angle_deg[rows.front()];
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n_c, n_c);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n_c);
  for (const auto k : rows) {
    double s = (t[k] - d.t0_) / d.h_;
    std::size_t i = static_cast<std::size_t>(std::floor(s));
    if (i >= n_int)
      i = n_int - 1;
    s -= static_cast<double>(i);
    double w[4];
    bspline_weights(s, w);
    for (int p = 0; p < 4; ++p) {
      b(i + p) += w[p] * (angle_deg[k] - a_ref);
      for (int q = 0; q < 4; ++q)
        A(i + p, i + q) += w[p] * w[q];
    }
  }
  const double lambda = 1e-6 * A.trace() / static_cast<double>(n_c);
  for (std::size_t i = 0; i + 3 < n_c; ++i) {
    const double c[4] = {-1, 3, -3, 1};
    for (int p = 0; p < 4; ++p)
      for (int q = 0; q < 4; ++q)
        A(i + p, i + q) += lambda * c[p] * c[q];
  }
  const Eigen::VectorXd c = A.ldlt().solve(b);
  require(c.allFinite(), "disc kinematics: the spline fit of the angle failed (singular system)");
  d.coef_.resize(n_int);
  for (std::size_t i = 0; i < n_int; ++i) {
    const double c0 = c(i), c1 = c(i + 1), c2 = c(i + 2), c3 = c(i + 3);
    const double h = d.h_;
    d.coef_[i] = {a_ref + (c0 + 4 * c1 + c2) / 6.0, (c2 - c0) / 2.0 / h,
                  (c0 - 2 * c1 + c2) / 2.0 / (h * h),
                  (-c0 + 3 * c1 - 3 * c2 + c3) / 6.0 / (h * h * h)};
  }
  double ss = 0;
  for (const auto k : rows) {
    const double r = angle_deg[k] - d.spline_angle_deg(t[k]);
    ss += r * r;
  }
  // The stop: with a plateau, its first sample (the disc has reached its final angle, to the
  // encoder's resolution: the tail then sees that angle); else where the spline's speed falls
  // to the standstill speed in the last second before the end of the fit (the fit's end
  // otherwise).
  d.t_stop_ = std::numeric_limits<double>::infinity(); // the spline's own speed while searching
  if (at_standstill)
    d.t_stop_ = t1;
  else {
    const double t_search = std::max(d.t0_, t1 - 1.0);
    const int n_probe = 400;
    double prev_t = t_search, prev_v = d.speed_rpm(t_search);
    for (int j = 1; j <= n_probe; ++j) {
      const double tt = t_search + (t1 - t_search) * j / n_probe;
      const double v = d.speed_rpm(tt);
      if (prev_v > o.standstill_speed_rpm && v <= o.standstill_speed_rpm) {
        // Secant between the probes.
        d.t_stop_ = prev_t + (tt - prev_t) * (prev_v - o.standstill_speed_rpm) /
                                 std::max(prev_v - v, 1e-300);
        break;
      }
      prev_t = tt, prev_v = v;
    }
  }
  if (!std::isfinite(d.t_stop_))
    d.t_stop_ = t1;
  d.rms_ = std::sqrt(ss / static_cast<double>(rows.size()));
  {
    const double dof = std::max(1.0, static_cast<double>(rows.size()) - static_cast<double>(n_c));
    d.cov_ = (ss / dof) * A.ldlt().solve(Eigen::MatrixXd::Identity(n_c, n_c));
  }
  return d;
}

DiscKinematics
DiscKinematics::constant_deceleration(double speed0_rpm, double stop_time_s, double a0_deg) {
  require(speed0_rpm > 0 && stop_time_s > 0,
          cat("disc kinematics: constant deceleration needs a positive speed (", speed0_rpm,
              " rpm) and stop time (", stop_time_s, " s)"));
  DiscKinematics d;
  d.t0_ = 0;
  d.h_ = stop_time_s;
  d.coef_ = {{a0_deg, 6.0 * speed0_rpm, -3.0 * speed0_rpm / stop_time_s, 0.0}};
  d.t_stop_ = stop_time_s;
  return d;
}

Eigen::VectorXd DiscKinematics::speed_functional(double t) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(cov_.rows());
  if (cov_.size() == 0 || t >= t_stop_)
    return g;
  double u;
  const std::size_t i = piece(t, u);
  const double s = u / h_;
  const double w[4] = {-0.5 * (1 - s) * (1 - s), 1.5 * s * s - 2 * s, 0.5 + s - 1.5 * s * s,
                       0.5 * s * s};
  for (int p = 0; p < 4; ++p)
    if (i + p < static_cast<std::size_t>(g.size()))
      g(i + p) = w[p] / h_ / 6.0;
  return g;
}

double DiscKinematics::speed_difference_sigma_rpm(double t1, double t2) const {
  if (cov_.size() == 0)
    return 0.0;
  const Eigen::VectorXd g = speed_functional(t2) - speed_functional(t1);
  return std::sqrt(std::max(0.0, g.dot(cov_ * g)));
}

DiscKinematics DiscKinematics::shifted(double delta_deg) const {
  DiscKinematics d = *this;
  for (auto& p : d.coef_)
    p.c0 += delta_deg;
  return d;
}

std::size_t DiscKinematics::piece(double t, double& u) const {
  double s = (t - t0_) / h_;
  long i = static_cast<long>(std::floor(s));
  i = std::clamp<long>(i, 0, static_cast<long>(coef_.size()) - 1);
  u = t - (t0_ + static_cast<double>(i) * h_);
  return static_cast<std::size_t>(i);
}

double DiscKinematics::angle_deg(double t) const {
  if (coef_.empty())
    return 0.0;
  return spline_angle_deg(std::min(t, t_stop_));
}

double DiscKinematics::spline_angle_deg(double t) const {
  double u;
  const Piece& p = coef_[piece(t, u)];
  return p.c0 + u * (p.c1 + u * (p.c2 + u * p.c3));
}

double DiscKinematics::speed_rpm(double t) const {
  if (coef_.empty() || t >= t_stop_)
    return 0.0;
  double u;
  const Piece& p = coef_[piece(t, u)];
  // The disc does not turn backwards: a spline that dips below zero near the corner at
  // standstill is held at zero.
  return std::max(0.0, (p.c1 + u * (2 * p.c2 + 3 * u * p.c3)) / 6.0);
}

double DiscKinematics::acceleration_rpm_s(double t) const {
  if (coef_.empty() || t >= t_stop_)
    return 0.0;
  double u;
  const Piece& p = coef_[piece(t, u)];
  return (2 * p.c2 + 6 * u * p.c3) / 6.0;
}

double DiscKinematics::angle_rad(double t) const {
  return angle_deg(t) * M_PI / 180.0;
}
double DiscKinematics::omega_radps(double t) const {
  return speed_rpm(t) * M_PI / 30.0;
}
double DiscKinematics::omega_dot_radps2(double t) const {
  return acceleration_rpm_s(t) * M_PI / 30.0;
}

std::string DiscKinematics::description() const {
  return cat("measured kinematics: cubic spline of the angle, ", coef_.size(), " pieces of ", h_,
             " s from t = ", t0_, " s, standstill at ", t_stop_, " s, initial speed ",
             initial_speed_rpm(), " rpm, angle fit RMS ", rms_, " deg");
}

} // namespace common
