#include "fe_thermal/stop_history.h"

#include "common/csv_table.h"
#include "common/disc_kinematics.h"
#include "common/errors.h"
#include "common/stop_ranges.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fe_thermal {

namespace {
constexpr double rpm_to_rad_s = 2.0 * M_PI / 60.0;
// The plausible range of a history's samples, from the judder's declared stop ranges
// (common/stop_ranges.h): the speed never exceeds the initial speed (the disc decelerates); the
// brake pressure P_b = P0 + BPV stays >= 0, so for an oscillation about P0 its peaks stay
// below 2 P0.
constexpr double max_speed_rpm = common::stop_ranges::initial_speed_max_rpm;
constexpr double max_pressure_bar = 2 * common::stop_ranges::line_pressure_max_bar;
} // namespace

StopHistory StopHistory::read_csv(const std::filesystem::path& file, double t_end_s) {
  const common::CsvTable table = common::read_csv(file);
  const std::string f = file.string();
  StopHistory h;
  const auto t = table.column_values("time_s");
  const auto n = table.column_values("speed_rpm");
  const auto p = table.column_values("pressure_bar");
  const auto m = table.column_values("mu");
  common::require(
      table.n_rows() >= 2,
      common::cat(f, ": the stop history needs at least 2 rows, found ", table.n_rows()));
  for (std::size_t i = 0; i < table.n_rows(); ++i) {
    const std::string where = common::location(f, table.line_of_row[i]);
    common::require(std::isfinite(t[i]) && std::isfinite(n[i]) && std::isfinite(p[i]) &&
                        std::isfinite(m[i]),
                    where + ": time_s, speed_rpm, pressure_bar and mu must be finite");
    if (i > 0) // (the message reads t[i - 1]: build it only where that exists)
      common::require(t[i] > t[i - 1],
                      common::cat(where, ", column 'time_s': ", t[i],
                                  " s is not after the previous row's ", t[i - 1], " s"));
    common::require(n[i] >= 0 && n[i] <= max_speed_rpm,
                    common::cat(where, ", column 'speed_rpm': ", n[i],
                                " rpm; expected a disc speed in [0, ", max_speed_rpm,
                                "] rpm (a stop decelerates from its initial speed, at most "
                                "Stop/Initial speed's ",
                                max_speed_rpm, " rpm)"));
    common::require(p[i] >= 0 && p[i] <= max_pressure_bar,
                    common::cat(where, ", column 'pressure_bar': ", p[i],
                                " bar; expected a brake pressure in [0, ", max_pressure_bar,
                                "] bar (it varies about the line pressure, at most Stop/Line "
                                "pressure's ",
                                common::stop_ranges::line_pressure_max_bar,
                                " bar, and cannot fall below 0: twice that)"));
    common::require(m[i] >= 0 && m[i] < 2,
                    common::cat(where, ", column 'mu': ", m[i], "; expected in [0, 2)"));
  }
  common::require(t.front() <= 1e-12 && t.back() >= t_end_s - 1e-9,
                  common::cat(f, ": the history covers t = ", t.front(), " ... ", t.back(),
                              " s, but the thermal run needs 0 ... ", t_end_s,
                              " s (shorten 'Time stepping/End time' or give a longer history)"));
  {
    // The frictional power mu p omega heats the disc: zero at every row is a history that does
    // not brake (legal: a cooling run, but rarely what is meant).
    double power = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      power = std::max(power, m[i] * p[i] * n[i]);
    if (power == 0)
      std::cerr << "[thermal] warning: " << f
                << ": mu x pressure_bar x speed_rpm is 0 at every row: the history does not "
                   "brake, no frictional heat enters the disc\n";
  }
  h.time_ = t;
  h.pressure_ = p;
  h.mu_ = m;
  h.omega_.resize(n.size());
  for (std::size_t i = 0; i < n.size(); ++i)
    h.omega_[i] = n[i] * rpm_to_rad_s;

  if (table.has_column("angle_deg") && table.has_column("revolutions")) {
    // The judder writes the disc angle wrapped to [0, 360) and the revolutions since t = 0
    // (docs/formats.md): the revolutions give the number of whole turns at any speed and sample
    // rate, angle_deg the angle within the turn (it has the finer resolution). Both columns must
    // tell the same angle.
    const auto a = table.column_values("angle_deg");
    const auto rev = table.column_values("revolutions");
    h.angle_.resize(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string where = common::location(f, table.line_of_row[i], "revolutions");
      common::require(std::isfinite(a[i]) && std::isfinite(rev[i]),
                      where + ": angle_deg or revolutions not finite");
      const double from_revolutions = a[0] + 360.0 * (rev[i] - rev[0]);
      h.angle_[i] = a[i] + 360.0 * std::round((from_revolutions - a[i]) / 360.0);
      common::require(std::abs(h.angle_[i] - from_revolutions) < 1.0,
                      common::cat(where, ": revolutions = ", rev[i], " puts the disc at ",
                                  from_revolutions, " deg but angle_deg = ", a[i],
                                  " (expected the same angle modulo 360)"));
    }
  } else if (table.has_column("angle_deg")) {
    // Unwrap: the angle increases with time (docs/formats.md); jumps down by ~360 are wraps.
    const auto a = table.column_values("angle_deg");
    h.angle_.resize(a.size());
    double turns = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      common::require(std::isfinite(a[i]),
                      common::location(f, table.line_of_row[i], "angle_deg") + ": not finite");
      if (i > 0 && a[i] + turns * 360.0 < h.angle_[i - 1] - 180.0)
        turns += 1;
      h.angle_[i] = a[i] + turns * 360.0;
    }
  } else {
    h.angle_.assign(t.size(), 0.0);
    for (std::size_t i = 1; i < t.size(); ++i)
      h.angle_[i] = h.angle_[i - 1] +
                    0.5 * (h.omega_[i] + h.omega_[i - 1]) * (t[i] - t[i - 1]) * 180.0 / M_PI;
  }
  if (table.has_column("angle_deg")) {
    // The angle columns against the speed and the time axis: a speed_rpm in rad/s (9.55 times
    // less) or a time_s in ms (1000 times more) heated the disc from the wrong speed without a
    // word, the angle columns intact. The same tolerance as the measured-run reader's.
    const double revs_speed = common::integrate_speed_deg(t, n).back() / 360.0;
    const double revs_angle = (h.angle_.back() - h.angle_.front()) / 360.0;
    if (common::speed_contradicts_angle(revs_speed, revs_angle))
      throw common::InputError(common::cat(
          f, ": column 'speed_rpm' integrates over time_s to ", revs_speed,
          " revolutions, the angle columns (angle_deg",
          table.has_column("revolutions") ? ", revolutions" : "", ") to ", revs_angle,
          ": speed_rpm must be the disc speed in rpm (rad/s reads 9.55 times less) and time_s in "
          "s (ms reads 1000 times more)"));
  }
  // A stop decelerates: a speed that ends well above where it starts is a history written in
  // reverse (or not a stop).
  if (n.back() > n.front() + std::max(1.0, 0.05 * n.front()))
    std::cerr << common::cat("[thermal] warning: ", f, ": the disc speed rises from ", n.front(),
                             " rpm (line ", table.line_of_row.front(), ") to ", n.back(),
                             " rpm (line ", table.line_of_row.back(),
                             "): a stop decelerates; rows in reverse order?\n");
  h.power_.resize(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    h.power_[i] = h.mu_[i] * h.pressure_[i] * h.omega_[i];
  if (table.has_column("torque_Nm")) {
    // The friction power M_b omega of the history (the heat weights' energy,
    // pad_position_weights.h). A friction torque is >= 0; a measured one may dip below zero by its
    // noise near standstill, where it stands for no friction power (max(0, M)), not for a reversed
    // one.
    const auto M = table.column_values("torque_Nm");
    h.torque_power_.resize(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      common::require(std::isfinite(M[i]),
                      common::location(f, table.line_of_row[i], "torque_Nm") + ": not finite");
      h.torque_power_[i] = std::max(0.0, M[i]) * h.omega_[i];
    }
    // The net friction work of the torque column, int M omega dt: negative when the column is
    // mostly below zero, i.e. its sign reversed (a rig's convention), which max(0, M) would turn
    // into a history with no friction power at all.
    double work = 0, work_abs = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double dt = t[i] - t[i - 1];
      work += 0.5 * (M[i] * h.omega_[i] + M[i - 1] * h.omega_[i - 1]) * dt;
      work_abs += 0.5 * (std::abs(M[i]) * h.omega_[i] + std::abs(M[i - 1]) * h.omega_[i - 1]) * dt;
    }
    common::require(!(work < 0 && work_abs > 0),
                    common::cat(f, ", column 'torque_Nm': the friction work int M omega dt is ",
                                work,
                                " J, negative: the torque is below zero through the stop "
                                "(expected the brake torque >= 0, which opposes the rotation; a "
                                "measured one dips below 0 only by its noise); is the column's "
                                "sign reversed?"));
  }
  h.description_ =
      common::cat(f, " (", t.size(), " samples, ", t.front(), " ... ", t.back(), " s)");
  return h;
}

StopHistory StopHistory::constant_deceleration(
    double speed_rpm, double stop_time_s, double pressure_bar, double mu, double angle0_deg) {
  common::require(speed_rpm > 0,
                  common::cat("Stop/Initial speed = ", speed_rpm, " rpm: expected > 0"));
  common::require(stop_time_s > 0,
                  common::cat("Stop/Stop duration = ", stop_time_s, " s: expected > 0"));
  common::require(pressure_bar > 0,
                  common::cat("Stop/Line pressure = ", pressure_bar, " bar: expected > 0"));
  common::require(mu > 0 && mu < 2,
                  common::cat("Stop/Friction coefficient = ", mu, ": expected in (0, 2)"));
  StopHistory h;
  // omega is linear, the angle quadratic: sample finely enough for the angle's interpolation
  // error to be far below a degree (the speed and power are exact at any sampling).
  const unsigned n = 4001;
  const double w0 = speed_rpm * rpm_to_rad_s;
  for (unsigned i = 0; i < n; ++i) {
    const double t = stop_time_s * i / (n - 1);
    h.time_.push_back(t);
    h.omega_.push_back(w0 * (1 - t / stop_time_s));
    h.pressure_.push_back(pressure_bar);
    h.mu_.push_back(mu);
    h.angle_.push_back(angle0_deg + (w0 * t - 0.5 * w0 * t * t / stop_time_s) * 180.0 / M_PI);
    h.power_.push_back(mu * pressure_bar * h.omega_.back());
  }
  h.description_ = common::cat("constant deceleration from ", speed_rpm, " rpm to rest in ",
                               stop_time_s, " s at ", pressure_bar, " bar, mu = ", mu);
  return h;
}

double StopHistory::interpolate(const std::vector<double>& v, double t) const {
  if (t <= time_.front())
    return v.front();
  if (t >= time_.back())
    return v.back();
  const auto it = std::upper_bound(time_.begin(), time_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - time_.begin());
  const double w = (t - time_[i - 1]) / (time_[i] - time_[i - 1]);
  return (1 - w) * v[i - 1] + w * v[i];
}

double StopHistory::mean_of(const std::vector<double>& v, double t0, double t1) const {
  if (t1 <= t0)
    return interpolate(v, t0);
  // Trapezoid over the samples inside (t0, t1) plus the interpolated end points: exact for the
  // piecewise-linear interpolant of v.
  double integral = 0.0, ta = t0, va = interpolate(v, t0);
  auto it = std::upper_bound(time_.begin(), time_.end(), t0);
  for (; it != time_.end() && *it < t1; ++it) {
    const double vb = v[static_cast<std::size_t>(it - time_.begin())];
    integral += 0.5 * (va + vb) * (*it - ta);
    ta = *it;
    va = vb;
  }
  integral += 0.5 * (va + interpolate(v, t1)) * (t1 - ta);
  return integral / (t1 - t0);
}

double StopHistory::omega(double t) const {
  return interpolate(omega_, t);
}
double StopHistory::pressure_bar(double t) const {
  return interpolate(pressure_, t);
}
double StopHistory::mu(double t) const {
  return interpolate(mu_, t);
}
double StopHistory::angle_deg(double t) const {
  if (t > time_.back()) // the disc has stopped (or keeps its last speed)
    return angle_.back() + omega_.back() * (t - time_.back()) * 180.0 / M_PI;
  return interpolate(angle_, t);
}
double StopHistory::mean_friction_power_factor(double t0, double t1) const {
  return mean_of(power_, t0, t1);
}
double StopHistory::mean_pressure_bar(double t0, double t1) const {
  return mean_of(pressure_, t0, t1);
}

} // namespace fe_thermal

namespace fe_thermal {

StopHistory::AngleBins
StopHistory::bin_by_angle(double t0, double t1, const std::vector<double>& starts) const {
  const std::size_t n = starts.size();
  common::require(n >= 1 && starts.back() < starts.front() + 2 * M_PI,
                  common::cat("StopHistory::bin_by_angle: ", n,
                              " arc starts; expected at least one, spanning less than 2 pi"));
  AngleBins bins;
  bins.time_s.assign(n, 0.0);
  bins.pressure_bar_s.assign(n, 0.0);
  bins.friction_energy.assign(n, 0.0);
  const std::vector<double>& power = has_torque() ? torque_power_ : power_;
  t0 = std::max(t0, time_.front());
  t1 = std::min(t1, time_.back());
  if (!(t1 > t0))
    return bins;
  constexpr double two_pi = 2 * M_PI, deg = M_PI / 180.0;
  // The arc holding angle x [rad]: x - s_0 wrapped to [0, 2 pi) against s_k - s_0.
  const auto arc_of = [&](double x) {
    double y = std::fmod(x - starts.front(), two_pi);
    if (y < 0)
      y += two_pi;
    const auto it = std::upper_bound(starts.begin(), starts.end(), starts.front() + y);
    return static_cast<std::size_t>(it - starts.begin()) - 1;
  };
  // The sample intervals inside [t0, t1] (the end points interpolated).
  std::vector<double> ts = {t0};
  for (auto it = std::upper_bound(time_.begin(), time_.end(), t0); it != time_.end() && *it < t1;
       ++it)
    ts.push_back(*it);
  ts.push_back(t1);
  std::vector<double> cut;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double ta = ts[i], tb = ts[i + 1];
    const double A0 = interpolate(angle_, ta) * deg, A1 = interpolate(angle_, tb) * deg;
    const double P0 = interpolate(pressure_, ta), P1 = interpolate(pressure_, tb);
    const double W0 = interpolate(power, ta), W1 = interpolate(power, tb);
    // Fractions s in (0, 1) of the interval where the angle crosses an arc boundary.
    cut.assign(1, 0.0);
    const double lo = std::min(A0, A1), hi = std::max(A0, A1);
    if (hi > lo)
      for (const double b : starts)
        for (double m = std::ceil((lo - b) / two_pi); b + m * two_pi < hi; m += 1) {
          const double x = b + m * two_pi;
          if (x > lo)
            cut.push_back((x - A0) / (A1 - A0));
        }
    std::sort(cut.begin(), cut.end());
    cut.push_back(1.0);
    for (std::size_t c = 0; c + 1 < cut.size(); ++c) {
      const double sa = cut[c], sb = cut[c + 1];
      if (!(sb > sa))
        continue;
      const std::size_t k = arc_of(A0 + 0.5 * (sa + sb) * (A1 - A0));
      const double dt = (sb - sa) * (tb - ta);
      // Trapezoid of the linear P and power over the sub-interval: exact.
      bins.time_s[k] += dt;
      bins.pressure_bar_s[k] += dt * (P0 + 0.5 * (sa + sb) * (P1 - P0));
      bins.friction_energy[k] += dt * (W0 + 0.5 * (sa + sb) * (W1 - W0));
    }
  }
  return bins;
}

double StopHistory::time_at_angle(double a) const {
  if (a <= angle_.front())
    return time_.front();
  if (a >= angle_.back())
    return time_.back();
  const std::size_t i =
      static_cast<std::size_t>(std::lower_bound(angle_.begin(), angle_.end(), a) - angle_.begin());
  // angle_[i - 1] < a <= angle_[i]
  const double w = (a - angle_[i - 1]) / (angle_[i] - angle_[i - 1]);
  return time_[i - 1] + w * (time_[i] - time_[i - 1]);
}

} // namespace fe_thermal
