#pragma once
// The stop as the FE stage needs it: disc speed, brake pressure and friction coefficient over
// time, and the disc-frame angle at the pad centre line (for the rig-frame virtual sensors).
//
// Sources: the judder stage's timeseries.csv (columns by name: time_s, speed_rpm, pressure_bar,
// mu; optional angle_deg [+ revolutions], torque_Nm) or a constant-deceleration stop built from
// parameters (tests and the stand-alone default). Values are piecewise linear between samples. The
// judder series carries the 2nd-order pressure variation at 40 Hz; the FE step (10 ms) is longer
// than its sampling interval, so the heat input of a step uses the exact integral of the
// piecewise-linear samples over the step (mean_friction_power_factor), never a point value.
#include <filesystem>
#include <string>
#include <vector>

namespace fe_thermal {

class StopHistory {
public:
  /// Reads a timeseries.csv. InputError naming file and column if a required column is missing,
  /// a value is non-finite or outside its plausible range (speed_rpm [0, 30000], the maximum of
  /// Stop/Initial speed; pressure_bar [0, 1000], twice the maximum of Stop/Line pressure;
  /// mu [0, 2)), time is not strictly increasing, or the series does not cover [0, t_end_s]
  /// (t_end_s: the simulated time needed).
  static StopHistory read_csv(const std::filesystem::path& file, double t_end_s);

  /// omega(t) = omega0 (1 - t / t_stop) (0 after), constant pressure and mu, a(0) = angle0.
  /// InputError for non-positive speed/duration/pressure or mu outside (0, 2).
  static StopHistory constant_deceleration(double initial_speed_rpm,
                                           double stop_time_s,
                                           double pressure_bar,
                                           double mu,
                                           double angle0_deg);

  double omega(double t_s) const;        ///< disc speed [rad/s]
  double pressure_bar(double t_s) const; ///< brake pressure P_b [bar]
  double mu(double t_s) const;           ///< friction coefficient [-]
  /// Disc-frame angle at the pad centre line [deg], unwrapped (increasing with time).
  double angle_deg(double t_s) const;

  /// (1 / (t1 - t0)) int_{t0}^{t1} mu P_b omega dt [bar rad/s], exact for the piecewise-linear
  /// product of samples (trapezoidal on the merged sample grid).
  double mean_friction_power_factor(double t0_s, double t1_s) const;
  /// (1 / (t1 - t0)) int_{t0}^{t1} P_b dt [bar].
  double mean_pressure_bar(double t0_s, double t1_s) const;

  /// The window [t0, t1] binned by the disc-frame angle at the pad centre line: arc k is
  /// [s_k, s_{k+1}) [rad] (periodic, s_n = s_0 + 2 pi), arc_starts_rad strictly ascending and
  /// spanning less than 2 pi. Per arc, the integrals over the times when the pad centre was in
  /// it, exact for the piecewise-linear samples (the angle is linear between samples, so each
  /// sample interval is split where it crosses an arc boundary):
  struct AngleBins {
    std::vector<double> time_s;         ///< int dt [s]
    std::vector<double> pressure_bar_s; ///< int P_b dt [bar s]
    /// int (friction power) dt: M_b omega [J] if the history has a torque_Nm column (the
    /// judder's friction torque, from its contact forces), else mu P_b omega [bar rad]
    std::vector<double> friction_energy;
  };
  AngleBins bin_by_angle(double t0_s, double t1_s, const std::vector<double>& arc_starts_rad) const;
  /// The first time at which the (unwrapped, non-decreasing) angle reaches angle_deg; the
  /// history's start or end time outside its range.
  double time_at_angle(double angle_deg) const;

  /// The history has the friction torque M_b (column torque_Nm): the angle bins' friction
  /// energy is M_b omega dt (the judder's friction power at its contacts) rather than
  /// mu P_b omega dt (the hydraulic pressure's; both have the same mean, not the same
  /// phase-locked variation: docs/fe_thermal-physics.md §3a).
  bool has_torque() const { return !torque_power_.empty(); }
  /// (1 / (t1 - t0)) int_{t0}^{t1} max(0, M_b) omega dt [W] of the torque_Nm column; pre:
  /// has_torque().
  double mean_torque_power_W(double t0_s, double t1_s) const {
    return mean_of(torque_power_, t0_s, t1_s);
  }

  double start_time() const { return time_.front(); }
  double end_time() const { return time_.back(); }
  const std::string& description() const { return description_; }

private:
  double interpolate(const std::vector<double>& v, double t_s) const;
  double mean_of(const std::vector<double>& v, double t0_s, double t1_s) const;

  std::vector<double> time_, omega_, pressure_, mu_, angle_, power_;
  std::vector<double> torque_power_; ///< M_b omega [W] (empty without torque_Nm)
  std::string description_;
};

} // namespace fe_thermal
