#include "judder/magic_formula_friction.h"

#include "common/errors.h"

#include <Eigen/Dense>

#include <cmath>

namespace judder {

namespace {
constexpr double deg = M_PI / 180.0;
const char* factor_names[4] = {"y_s", "D", "E", "alpha"};

// C and B of Eq. (15) from the factors (erratum 9: C = 1 + [1 + c1/pi asin(y_s/D)]).
void shape(const MagicFormulaFriction::Factors& f, double c1, double& C, double& B) {
  C = 1.0 + (1.0 + c1 / M_PI * std::asin(f.y_s / f.D));
  B = std::tan(f.alpha_deg * deg) / (C * f.D);
}

void check_factors(const MagicFormulaFriction::Factors& f, double c1, const std::string& where) {
  common::require(f.D > 0 && f.D < 2, common::cat(where, ": D = ", f.D, " outside (0, 2)"));
  common::require(f.y_s > 0 && f.y_s < f.D,
                  common::cat(where, ": y_s = ", f.y_s, " must lie in (0, D = ", f.D, ")"));
  common::require(f.E <= 1.0 && f.E > -10.0,
                  common::cat(where, ": E = ", f.E, " outside (-10, 1] (E > 1 folds the curve)"));
  common::require(f.alpha_deg > 0 && f.alpha_deg < 90,
                  common::cat(where, ": alpha = ", f.alpha_deg,
                              " deg outside (0, 90) (tan(alpha) must be positive; Table 1's "
                              "91.169 at 45 bar is erratum 10, read 71.169)"));
  double C, B;
  shape(f, c1, C, B);
  common::require(C > 1.0 && C < 2.0,
                  common::cat(where, ": C = ", C, " from c1 = ", c1,
                              " outside (1, 2): the curve would not approach y_s (use c1 = -2)"));
}
} // namespace

MagicFormulaFriction::MagicFormulaFriction(Options o)
    : options_(std::move(o)) {
  const std::size_t n = options_.pressures_bar.size();
  const std::vector<double>* cols[4] = {&options_.y_s, &options_.D, &options_.E,
                                        &options_.alpha_deg};
  common::require(n >= 1, "Friction/Table pressures: at least one pressure is required");
  for (int k = 0; k < 4; ++k)
    common::require(cols[k]->size() == n,
                    common::cat("Friction/Table ", factor_names[k], ": ", cols[k]->size(),
                                " values given, expected ", n, " (one per table pressure)"));
  for (std::size_t i = 1; i < n; ++i)
    common::require(options_.pressures_bar[i] > options_.pressures_bar[i - 1],
                    common::cat("Friction/Table pressures: not strictly increasing at ",
                                options_.pressures_bar[i], " bar"));
  for (std::size_t i = 0; i < n; ++i)
    check_factors(
        {options_.y_s[i], options_.D[i], options_.E[i], options_.alpha_deg[i]}, options_.c1,
        common::cat("Friction/Table y_s, D, E, alpha at ", options_.pressures_bar[i], " bar"));
  if (options_.interpolation == PressureInterpolation::quadratic_fit) {
    common::require(n >= 3, "Friction/Pressure interpolation = quadratic fit needs at least 3 "
                            "table pressures");
    // Least squares in a scaled variable (p / 45) for conditioning.
    Eigen::MatrixXd A(n, 3);
    for (std::size_t i = 0; i < n; ++i) {
      const double s = options_.pressures_bar[i];
      A(i, 0) = 1, A(i, 1) = s, A(i, 2) = s * s;
    }
    for (int k = 0; k < 4; ++k) {
      Eigen::VectorXd b(n);
      for (std::size_t i = 0; i < n; ++i)
        b(i) = (*cols[k])[i];
      const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
      for (int j = 0; j < 3; ++j)
        quad_[k][j] = c(j);
    }
  }
}

void MagicFormulaFriction::interpolate(double p, double out[4], double dout[4]) const {
  const auto& P = options_.pressures_bar;
  const std::vector<double>* cols[4] = {&options_.y_s, &options_.D, &options_.E,
                                        &options_.alpha_deg};
  const std::size_t n = P.size();
  if (options_.interpolation == PressureInterpolation::quadratic_fit) {
    for (int k = 0; k < 4; ++k) {
      out[k] = quad_[k][0] + quad_[k][1] * p + quad_[k][2] * p * p;
      dout[k] = quad_[k][1] + 2 * quad_[k][2] * p;
    }
    return;
  }
  if (n == 1) {
    for (int k = 0; k < 4; ++k)
      out[k] = (*cols[k])[0], dout[k] = 0.0;
    return;
  }
  // Interval [i, i+1] containing p; outside the table the end interval is extended linearly,
  // so that the instantaneous pressure (42-49 bar around 45 bar) sees a smooth slope rather
  // than a kink at the last tabulated pressure.
  std::size_t i = 0;
  while (i + 2 < n && p > P[i + 1])
    ++i;
  const double w = (p - P[i]) / (P[i + 1] - P[i]);
  for (int k = 0; k < 4; ++k) {
    const double a = (*cols[k])[i], b = (*cols[k])[i + 1];
    out[k] = a + w * (b - a);
    dout[k] = (b - a) / (P[i + 1] - P[i]);
  }
}

MagicFormulaFriction::Factors MagicFormulaFriction::factors(double p_bar) const {
  double v[4], d[4];
  interpolate(p_bar, v, d);
  const Factors f{v[0], v[1], v[2], v[3]};
  const auto& P = options_.pressures_bar;
  if (p_bar >= P.front() && p_bar <= P.back())
    check_factors(f, options_.c1, common::cat("friction factors interpolated at ", p_bar, " bar"));
  else
    check_factors(f, options_.c1,
                  common::cat("friction factors extrapolated to ", p_bar,
                              " bar, outside the friction table's pressures (Friction/Table "
                              "pressures: ",
                              P.front(), "-", P.back(),
                              " bar; the brake pressure follows Stop/Line pressure): the table "
                              "cannot be extended that far; give the table at that pressure"));
  return f;
}

MagicFormulaFriction::Factors MagicFormulaFriction::factors_derivative(double p_bar) const {
  double v[4], d[4];
  interpolate(p_bar, v, d);
  return {d[0], d[1], d[2], d[3]};
}

double MagicFormulaFriction::velocity_variable(double omega) const {
  return velocity_variable_derivative() * omega;
}

double MagicFormulaFriction::velocity_variable_derivative() const {
  switch (options_.velocity) {
  case VelocityVariable::sliding_speed_mps:
    return options_.effective_radius_m;
  case VelocityVariable::angular_speed_radps:
    return 1.0;
  case VelocityVariable::vehicle_speed_mps:
    return options_.rolling_radius_m;
  case VelocityVariable::vehicle_speed_kmh:
    return 3.6 * options_.rolling_radius_m;
  }
  return 1.0;
}

double MagicFormulaFriction::formula(double x, const Factors& f, double c1) {
  double C, B;
  shape(f, c1, C, B);
  const double bx = B * x;
  const double u = bx - f.E * (bx - std::atan(bx));
  return f.D * std::sin(C * std::atan(u));
}

MagicFormulaFriction::Value MagicFormulaFriction::evaluate(double x, double p_bar) const {
  double v[4], d[4];
  interpolate(p_bar, v, d);
  const Factors f{v[0], v[1], v[2], v[3]};
  double C, B;
  shape(f, options_.c1, C, B);
  const double bx = B * x;
  const double u = bx - f.E * (bx - std::atan(bx));
  const double du_dx = B - f.E * (B - B / (1.0 + bx * bx));
  const double arg = C * std::atan(u);
  Value out;
  out.mu = f.D * std::sin(arg);
  out.dmu_dx = f.D * std::cos(arg) * C / (1.0 + u * u) * du_dx;
  // d mu / d p through the four factors: central difference of the closed form along the
  // interpolation direction (smooth in the factors; step 1e-3 bar keeps the relative error
  // ~1e-8, accurate enough for the Rosenbrock Jacobian).
  const double h = 1e-3;
  Factors fp = f, fm = f;
  const double* dd = d;
  fp.y_s += h * dd[0], fp.D += h * dd[1], fp.E += h * dd[2], fp.alpha_deg += h * dd[3];
  fm.y_s -= h * dd[0], fm.D -= h * dd[1], fm.E -= h * dd[2], fm.alpha_deg -= h * dd[3];
  out.dmu_dp = (dd[0] == 0 && dd[1] == 0 && dd[2] == 0 && dd[3] == 0)
                   ? 0.0
                   : (formula(x, fp, options_.c1) - formula(x, fm, options_.c1)) / (2 * h);
  return out;
}

MagicFormulaFriction::VelocityVariable
MagicFormulaFriction::parse_velocity_variable(const std::string& s) {
  if (s == "sliding speed m/s")
    return VelocityVariable::sliding_speed_mps;
  if (s == "angular speed rad/s")
    return VelocityVariable::angular_speed_radps;
  if (s == "vehicle speed m/s")
    return VelocityVariable::vehicle_speed_mps;
  if (s == "vehicle speed km/h")
    return VelocityVariable::vehicle_speed_kmh;
  throw common::InputError("Friction/Velocity variable: '" + s +
                           "' is not one of: sliding speed m/s, angular speed rad/s, vehicle "
                           "speed m/s, vehicle speed km/h");
}

std::string MagicFormulaFriction::to_string(VelocityVariable v) {
  switch (v) {
  case VelocityVariable::sliding_speed_mps:
    return "sliding speed m/s";
  case VelocityVariable::angular_speed_radps:
    return "angular speed rad/s";
  case VelocityVariable::vehicle_speed_mps:
    return "vehicle speed m/s";
  case VelocityVariable::vehicle_speed_kmh:
    return "vehicle speed km/h";
  }
  return "?";
}

} // namespace judder
