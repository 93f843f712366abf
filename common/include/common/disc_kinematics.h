#pragma once
// The disc's rotation over a stop: the angle a(t) at the pad centre line and the speed, from an
// encoder or from the speed signal. One module for everything that needs the angle from
// measured data: the measured-run reader (a(t) at every sample), the close-loop's forward model
// (the measured kinematics drive the judder model, so the model cannot drift in phase against
// the data), the revolution statistics.
//
// Conventions (measured-run format, "Angles"): a(t) is the disc-frame angle found under the pad
// centre line [deg]; it *increases* while the disc turns and is kept unwrapped (no jumps at 360);
// speed in rpm (1 rpm = 6 deg/s).
#include <Eigen/Dense>

#include <cstddef>
#include <string>
#include <vector>

namespace common {

/// y with its missing samples (NaN) bridged linearly in t; the ends hold the first / last valid
/// value. All NaN: zeros. Pre: t strictly increasing, same length as y.
std::vector<double> fill_gaps(const std::vector<double>& t, const std::vector<double>& y);

/// Median spacing of x (the nominal sampling interval of jittery data, robust to gaps); 0 for
/// fewer than two samples.
double median_spacing(const std::vector<double>& x);

/// Cumulative trapezoidal integral of y over t, starting at 0 (a torque [N m] gives its impulse
/// [N m s]). Pre: same lengths.
std::vector<double> cumulative_trapezoid(const std::vector<double>& t,
                                         const std::vector<double>& y);

/// Cumulative trapezoidal integral of a speed [rpm] over t [s] in degrees, starting at 0.
std::vector<double> integrate_speed_deg(const std::vector<double>& t,
                                        const std::vector<double>& speed_rpm);

/// A speed channel's revolutions against an angle channel's over the same record: true when the
/// angle covers at least one revolution and the speed's lie outside [0.8, 1.25] times them
/// (more than a speed's calibration and a few revolutions' resolution: a speed in rad/s reads
/// 9.55 times less, a time in ms 1000 times more). The one tolerance of every reader that has
/// both (stop histories, measured runs).
bool speed_contradicts_angle(double revolutions_from_speed, double revolutions_from_angle);

/// Unwraps an encoder angle in [0, 360) (NaN = dropout) with the speed integral as the guide:
/// between two valid samples i < j the disc turned by the encoder difference plus an unknown
/// number of whole turns, and that number is the one that brings the difference closest to the
/// speed integral's advance I_j - I_i. This stays right at any sample rate as long as the speed
/// is known to better than half a turn per interval (the naive (-180, 180] rule fails below two
/// samples per revolution). Samples inside a dropout are shared out along the speed integral;
/// before the first / after the last valid sample the speed integral extrapolates.
/// Pre: at least one valid angle; speed_integral_deg from integrate_speed_deg on the same t.
std::vector<double> unwrap_encoder_angle(const std::vector<double>& t,
                                         const std::vector<double>& angle_deg,
                                         const std::vector<double>& speed_integral_deg);

/// Smooth kinematics of one stop: a least-squares cubic spline through the unwrapped angle, so
/// that the speed is its derivative (the model's angle integrated from that speed reproduces the
/// measured angle: no phase drift) and the deceleration its second derivative.
///
/// The stop: the disc stands once the speed has fallen to the standstill speed; from then on
/// the angle is constant and the speed zero. The spline covers [t_first, t_stop] only, so the
/// corner of the speed at standstill is not smeared into the stop.
class DiscKinematics {
public:
  struct Options {
    double knot_spacing_s = 0.1;     ///< [s] spline knot spacing (deceleration resolved to this)
    double standstill_speed_rpm = 1; ///< [rpm] the stop ends at this speed
  };

  DiscKinematics() = default;

  /// From sampled unwrapped angles [deg] (NaN skipped) at strictly increasing t [s], with the
  /// speed signal [rpm] (NaN = dropout) used only to find where the disc stands. InputError if
  /// fewer than 8 valid samples or the disc does not turn.
  static DiscKinematics fit(const std::vector<double>& t,
                            const std::vector<double>& angle_deg,
                            const std::vector<double>& speed_rpm,
                            Options options);

  /// Constant deceleration from speed0 [rpm] to standstill, angle a0 [deg] at t = 0 (tests,
  /// synthetic kinematics).
  static DiscKinematics constant_deceleration(double speed0_rpm, double stop_time_s, double a0_deg);

  double angle_deg(double t) const;          ///< a(t), unwrapped [deg]
  double speed_rpm(double t) const;          ///< da/dt / 6 [rpm], 0 once standing
  double acceleration_rpm_s(double t) const; ///< d speed / dt [rpm/s]
  double angle_rad(double t) const;          ///< [rad]
  double omega_radps(double t) const;        ///< [rad/s]
  double omega_dot_radps2(double t) const;   ///< [rad/s^2]

  /// The same motion with every angle moved by delta_deg (a phase correction).
  DiscKinematics shifted(double delta_deg) const;

  double start_time_s() const { return t0_; }    ///< first knot (first valid sample)
  double stop_time_s() const { return t_stop_; } ///< standstill reached
  /// Speed at the start of the fit and at t = 0 (extrapolated with the first piece if the record
  /// starts later) [rpm].
  double initial_speed_rpm() const { return speed_rpm(0.0); }
  bool empty() const { return coef_.empty(); }

  /// RMS of the fit's residual angle [deg] (encoder quantisation and speed noise).
  double rms_residual_deg() const { return rms_; }
  /// Standard deviation [rpm] of speed(t2) - speed(t1) from the fit's covariance (the angle
  /// residual taken as white noise); 0 for kinematics that were not fitted.
  double speed_difference_sigma_rpm(double t1, double t2) const;
  std::string description() const;

private:
  // Piece i covers [t0_ + i h, t0_ + (i + 1) h]; a = c0 + c1 u + c2 u^2 + c3 u^3, u = t - t_i.
  struct Piece {
    double c0, c1, c2, c3;
  };
  std::size_t piece(double t, double& u) const;
  double spline_angle_deg(double t) const; // the spline itself, also past the stop

  // Coefficients of speed(t) [rpm] in the control points (zero past the stop).
  Eigen::VectorXd speed_functional(double t) const;

  double t0_ = 0, h_ = 1, t_stop_ = 0, rms_ = 0;
  std::vector<Piece> coef_;
  Eigen::MatrixXd cov_; // covariance of the control points [deg^2] (fit only)
};

} // namespace common
