#pragma once
// All parameters of `brake-judder judder`, declared once in a common::ParameterHandler
// (subsections Caliper, Geometry, Friction, Stop, Excitation, Integrator, Output) with units,
// the paper's defaults and ranges, and parsed into plain structs. Cross-parameter checks that a
// Patterns:: range cannot express are InputErrors naming the entries.
#include "judder/judder_model.h"
#include "judder/magic_formula_friction.h"

#include "common/disc_kinematics.h"
#include "common/stop_conditions.h"
#include "common/thermal_dtv_table.h"

#include "common/parameter_handler.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace judder {

/// The calibrated default excitation, Excitation/DTV0 harmonics' default: a 2nd-order DTV0 whose
/// amplitude was chosen so that the without-T-M default case reproduces the paper's max BPV of
/// 6.5 bar (per-revolution peak-to-peak); docs/judder.md, "Calibration of DTV0". Fig. 9 (the
/// measured DTV0) is not in the text (NOTES 3), so this is a calibrated input, not a paper value.
inline constexpr const char* calibrated_dtv0_harmonics = "2:46:0";
/// Excitation/DTV0 file harmonics' default: the orders of a DTV0 file kept.
inline constexpr int default_dtv0_file_harmonics = 30;

struct JudderRunParameters {
  /// The caliper/pad model's own parameters. Its stop- and geometry-derived members (P0, R_e, s,
  /// inertia) are NOT kept here: they are NaN in this copy and filled from `stop`, `brake` and
  /// inertia() by model_parameters(), the one place that derives them.
  JudderModel::Parameters model;
  /// The friction law; its effective and rolling radii are NaN here and filled by
  /// friction_options() from `brake` and rolling_radius_m.
  MagicFormulaFriction::Options friction;

  /// P0, omega0, T0 (T0 is recorded in the summary: the model is isothermal) and R_e, s: the
  /// quantities shared with the other stages, declared once in common/stop_conditions.h.
  common::StopConditions stop;
  common::BrakeGeometry brake;

  // Stop (the judder's own entries)
  double quarter_vehicle_mass_kg = 435;
  double rolling_radius_m = 0.28;
  double given_inertia_kgm2 = 0; ///< 0: use m_v R_t^2
  double standstill_speed_rpm = 1;
  double max_duration_s = 30;
  double initial_angle_deg = 0;
  double startup_revolutions = 3; ///< revolutions at frozen speed before t = 0 (initial state)

  // Excitation
  std::string dtv0_source = "harmonics"; ///< "harmonics", "file" or "none"
  std::string dtv0_harmonics;
  std::string dtv0_file;
  /// How warnings about the DTV0 file name it (not a .prm entry: set by programs such as `run`,
  /// which passes a scaled copy of the case's file); empty: Excitation/DTV0 file.
  std::string dtv0_file_origin;
  double dtv0_radius_mm = 0; ///< 0: R_e
  int dtv0_file_harmonics = default_dtv0_file_harmonics;
  std::string thermal_file;
  bool thermal_include_mean = false;
  int thermal_harmonics = 30;
  /// In-memory DTV_T(t, phi) used instead of reading `thermal_file` (not a .prm entry: set by
  /// programs such as the close-loop's T-M growth effect). InputError if both are set.
  std::optional<common::ThermalDtvTable> thermal_table;

  // Friction-scale history (not a .prm entry: set by programs such as the close-loop's
  // friction fade). mu_pd(t) = s(t) mu_pd, s the linear interpolant of (friction_scale_time_s,
  // friction_scale), held at the end values outside; empty = no scaling (s = 1). Times [s]
  // strictly increasing, factors [-] > 0, equal lengths (checked by JudderSimulation).
  std::vector<double> friction_scale_time_s;
  std::vector<double> friction_scale;

  /// Prescribed (measured) disc kinematics (not a .prm entry: set by the close-loop, whose
  /// forward model drives the judder with the measured angle and speed). If set, the stop
  /// follows it: initial speed and angle are its values at t = 0, the stop ends at its
  /// standstill, and Stop/Initial speed, Initial disc angle and the inertia do not enter the
  /// simulation (JudderModel::Parameters::kinematics).
  std::shared_ptr<const common::DiscKinematics> kinematics;

  // Integrator
  double relative_tolerance = 1e-5;
  double displacement_tolerance_m = 1e-9;
  double max_step_s = 5e-4;
  double initial_step_s = 1e-6;

  // Output
  double sample_rate_Hz = 2000;
  bool extra_columns = true;
  bool write_analysis = true;
  bool quiet = false;

  JudderRunParameters();

  /// Rotating inertia actually used [kg m^2].
  double inertia() const;
  /// `model` with P0 = stop's line pressure, R_e and s = brake's, inertia = inertia().
  JudderModel::Parameters model_parameters() const;
  /// `friction` with R_e = brake's and the rolling radius.
  MagicFormulaFriction::Options friction_options() const;
  /// An upper bound of the friction coefficient the disc-pad law can give [-]: the largest of
  /// Friction/Constant mu and (magic formula) the table's peaks D and asymptotes y_s.
  double max_friction_coefficient() const;
  /// The most the brake can deliver with the pads clamped by Stop/Line pressure: mu_max x 2 x
  /// P0 x Brake/Piston area x R_e [N m] (both pads, the clamp load on each).
  double max_clamped_torque_Nm() const;

  static void declare(common::ParameterHandler& prm);
  /// Reads every entry; InputError for inconsistent combinations (naming the entries).
  static JudderRunParameters parse(common::ParameterHandler& prm);
};

} // namespace judder
