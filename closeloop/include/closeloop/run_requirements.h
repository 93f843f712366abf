#pragma once
// What a measured run must hold before close-loop can say anything about it.
//
// The residual is compared per complete disc revolution (trend + orders 1..max_order, i.e.
// 2 max_order + 1 coefficients per revolution and channel, docs/closeloop.md). A run with fewer
// revolutions or samples than that cannot separate an order from the noise, and "no significant
// missing effect" on it would be a verdict without evidence. Required, else an InputError naming
// the run's channels.csv and what is missing:
//   - at least min_revolutions complete revolutions recorded at >= 20 rpm (from the unwrapped
//     disc angle a(t));
//   - at least 2 (2 max_order + 1) samples per revolution at the run's initial speed (twice the
//     coefficients fitted per revolution), at the lower of run.json's sample_rate_Hz and the
//     rate of time_s (its median interval).
#include "closeloop/measured_run.h"

#include "common/stop_conditions.h"

#include <filesystem>
#include <string>
#include <vector>

namespace closeloop {

inline constexpr double min_revolutions_for_close_loop = 2.0;

/// How far outside the friction ring [Brake/Pad inner radius, Brake/Pad outer radius] a sensor
/// or a dtv0.csv ring may be [mm]: real rigs read the disc just beside the pad track (the
/// paper's disc reaches 8 mm beyond its pads' 120 mm; a displacement sensor often looks at
/// the rim beyond the pads, a thermocouple may be embedded at the track's edge). 20 mm covers
/// that; a radius further out is off the disc's friction face.
inline constexpr double friction_ring_margin_mm = 20.0;

/// The largest Stop/Standstill speed a measured run's model may stop at: 2 % of the run's
/// initial speed, at least the default 1 rpm [rpm]. The model's stop ends at the standstill
/// speed (with the measured kinematics, their fitted stop does), so a higher one cuts the last
/// part of the measured stop out of the simulation while the residuals still compare it: at a
/// constant deceleration 2 % of n0 ends the stop 2 % of its duration early (0.03 s of a 1.5 s
/// stop; the residuals leave out 0.05 s around standstill anyway) and loses 0.02^2 = 0.04 % of
/// its revolutions. The probe's 200 rpm of a 300 rpm stop ended it after 0.48 of 1.53 s.
double max_standstill_speed_rpm(double initial_speed_rpm);
inline constexpr double standstill_speed_fraction = 0.02;

/// How much longer than the measured stop Stop/Maximum duration must be for a free-running
/// model (Close loop/Measured kinematics = false): its stop follows the calibrated friction
/// and inertia, which the search varies (friction level down to 0.4, inertia up to 2 times):
/// a cap just above the measured stop would cut the stops of the search's trial models.
inline constexpr double free_running_duration_factor = 2.0;

/// The measured stop's end: the first sample of `run` whose speed is at or below
/// `standstill_rpm`; the record's end if the speed never gets there [s].
double measured_stop_time_s(const MeasuredRun& run, double standstill_rpm);

/// Throws common::InputError naming the entry, its value, the run (`folder`) and the limit if
/// Stop/Standstill speed (`p.standstill_speed_rpm`) exceeds max_standstill_speed_rpm of the
/// run's initial speed: the model's stop would end before the measured one (a verdict of a
/// missing effect from a truncated simulation).
void require_standstill_speed_fits_run(const MeasuredRun& run,
                                       const std::filesystem::path& folder,
                                       double standstill_speed_rpm);

/// Throws common::InputError naming Stop/Maximum duration, its value, the run and the stop it
/// would cut if `max_duration_s` ends the model's stop before the measured run's: with the
/// measured kinematics (`kinematics_stop_time_s` finite), their stop (the judder integrates to
/// the lesser of the two); free-running, free_running_duration_factor times the measured stop
/// (measured_stop_time_s at `standstill_speed_rpm`).
void require_duration_covers_stop(const MeasuredRun& run,
                                  const std::filesystem::path& folder,
                                  double max_duration_s,
                                  double standstill_speed_rpm,
                                  double kinematics_stop_time_s);

/// A thermal table DTV_T(t) (its rows' times `table_times_s`, named by `table`) against the
/// model's stop of `stop_time_s` (the run `run_name`): the judder holds the first row before
/// the table starts and the last after it ends, so a table of another stop, or with time_s in
/// ms, is applied without a word: judder::thermal_table_span_warnings, the judder stage's
/// warnings, for the run's stop.
std::vector<std::string> check_thermal_table_span(const std::vector<double>& table_times_s,
                                                  const std::string& table,
                                                  const std::string& run_name,
                                                  double stop_time_s);

/// Throws common::InputError if `run` (read from `folder`) is too short or too coarsely sampled
/// for a residual decomposition up to `max_order`.
void require_usable_for_close_loop(const MeasuredRun& run,
                                   const std::filesystem::path& folder,
                                   int max_order);

/// The radii `run` (read from `folder`) places its sensors and its dtv0.csv rings at, against
/// the friction ring of the model's `brake` (what the forward model computes a sensor's reading
/// on). A thermocouple or displacement sensor more than friction_ring_margin_mm outside the
/// ring: common::InputError naming the run.json key (thermocouples[0].radius_mm), the value,
/// the ring and the entries that set it, with a unit hint (m, in) where the value fits one;
/// outside the ring by less: a warning (the thermal surrogate gives it the ring edge's
/// temperature, the cold run-out is held at the nearest measured ring). A dtv0.csv ring more
/// than the margin outside: a warning (the model uses the ring nearest R_e, held outside the
/// measured radii). Returns the warnings.
std::vector<std::string> check_radii_against_friction_ring(const MeasuredRun& run,
                                                           const std::filesystem::path& folder,
                                                           const common::BrakeGeometry& brake);

/// A run whose run.json does not declare inertia_kgm2 starts the inertia calibration
/// (InertiaCalibration) at start_kgm2 (the paper rig's default, or Stop/Rotating inertia: what
/// start_source names) and searches its box, [0.5, 2] times that. Where the record's brake
/// torque implies an inertia outside the box (MeasuredRun::implied_inertia), the calibration
/// cannot reach it and the fit would put the difference on other rig parameters: a warning
/// naming the implied inertia, the start, its source and the box. None for a declared inertia
/// (the reader warns of one the torque contradicts) or a record without a standstill.
std::vector<std::string> check_undeclared_inertia(const MeasuredRun& run,
                                                  const std::filesystem::path& folder,
                                                  double start_kgm2,
                                                  const std::string& start_source);

} // namespace closeloop
