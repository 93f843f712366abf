#pragma once
// The disc-pad friction coefficient mu_pd: the paper's semi-empirical "magic formula" law,
// Eq. (15), with the factors of Table 1 interpolated over brake pressure.
//
//   mu(x, P) = D sin{ C atan[ B x - E (B x - atan(B x)) ] },
//   C = 1 + [1 + c1/pi asin(y_s/D)]      (c1 = -2: C = 2 - (2/pi) asin(y_s/D), erratum 9),
//   B = tan(alpha) / (C D)               (B C D = tan(alpha): the slope at x = 0),
//
// so that mu(0) = 0, mu peaks at D and tends to y_s for large x (the start of the stop).
// The factors y_s, D, E, alpha are tabulated at a few pressures (Table 1 with erratum 10:
// alpha(45 bar) = 71.169 deg) and interpolated in P (piecewise linear, extrapolated linearly
// from the end intervals, or a least-squares quadratic: "fitted by Matlab").
// x is the "relative velocity between disc and pad"; its unit is not given by the paper
// (erratum 9), so the caller converts the disc speed to x with a chosen VelocityVariable.
#include <string>
#include <vector>

namespace judder {

class MagicFormulaFriction {
public:
  /// Which physical quantity (and unit) is the x of Eq. (15).
  enum class VelocityVariable {
    sliding_speed_mps,   ///< omega R_e [m/s]
    angular_speed_radps, ///< omega [rad/s]
    vehicle_speed_mps,   ///< omega R_t [m/s]
    vehicle_speed_kmh,   ///< 3.6 omega R_t [km/h]
  };
  enum class PressureInterpolation { piecewise_linear, quadratic_fit };

  struct Factors {
    double y_s = 0.289;        ///< initial value [-]
    double D = 0.459;          ///< peak value [-]
    double E = 0.9;            ///< curvature factor [-]
    double alpha_deg = 71.169; ///< slope angle at x = 0 [deg]
  };

  struct Options {
    std::vector<double> pressures_bar{15, 25, 35, 45};
    std::vector<double> y_s{0.317, 0.299, 0.299, 0.289};
    std::vector<double> D{0.504, 0.484, 0.472, 0.459};
    std::vector<double> E{0.9, 0.9, 0.9, 0.9};
    std::vector<double> alpha_deg{72.746, 72.078, 71.653, 71.169};
    double c1 = -2.0;
    VelocityVariable velocity = VelocityVariable::sliding_speed_mps;
    PressureInterpolation interpolation = PressureInterpolation::piecewise_linear;
    double effective_radius_m = 0.0957; ///< R_e, for sliding_speed_mps
    double rolling_radius_m = 0.28;     ///< R_t, for the vehicle-speed variables
  };

  /// Validates the table (InputError naming the offending factor: lengths, increasing
  /// pressures, 0 < y_s < D, 0 < alpha < 90 deg, C in (0, 2], E <= 1).
  explicit MagicFormulaFriction(Options options);

  /// Factors interpolated at pressure p [bar]. Throws InputError if the interpolated factors
  /// leave their valid range (|p| far outside the table).
  Factors factors(double p_bar) const;
  /// d(factors)/dp [1/bar] at p (same interpolation).
  Factors factors_derivative(double p_bar) const;

  /// x of Eq. (15) for a disc angular speed omega [rad/s], and dx/domega.
  double velocity_variable(double omega_radps) const;
  double velocity_variable_derivative() const;

  struct Value {
    double mu;     ///< [-]
    double dmu_dx; ///< d mu / d x [1/unit of x]
    double dmu_dp; ///< d mu / d p [1/bar]
  };
  /// mu and its partial derivatives at x (unit of the velocity variable) and pressure p [bar].
  Value evaluate(double x, double p_bar) const;
  /// mu from the formula with explicit factors (no interpolation), for tests.
  static double formula(double x, const Factors& f, double c1);

  const Options& options() const { return options_; }
  static VelocityVariable parse_velocity_variable(const std::string& s);
  static std::string to_string(VelocityVariable v);

private:
  // Interpolated factor vector [y_s, D, E, alpha] and its derivative in p.
  void interpolate(double p_bar, double out[4], double dout[4]) const;
  Options options_;
  double quad_[4][3] = {}; // least-squares quadratic coefficients per factor (a0 + a1 p + a2 p^2)
};

} // namespace judder
