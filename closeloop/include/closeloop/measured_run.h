#pragma once
// A measured brake-dynamometer run in the exchange format `brake-dyno-run/1`
// (../shared/spec/measured-run-format.md; as implemented: docs/closeloop.md):
//
//   <run>/run.json       conditions, sensor layout (required keys: format, initial_speed_rpm,
//                        line_pressure_bar, initial_disc_temperature_C)
//   <run>/channels.csv   time series (required columns time_s, speed_rpm, pressure_bar, torque_Nm)
//   <run>/dtv0.csv       cold face run-out (common::FaceRunout rules)
//
//   const MeasuredRun run = MeasuredRun::read("runs/stop-45bar");
//   run.warnings();        // unknown keys, undeclared or missing channels, ...
//   run.filled_defaults(); // optional keys taken from the paper's rig
//   run.disc_angle_deg();  // a(t), unwrapped, and run.angle_source() says where it came from
//
// Reading validates every rule of the spec; a violation is a common::InputError whose message
// names the file, the line (CSV) and the column or key. Warnings never stop the reading.
// Units are those of the names: rpm, bar, N m, C, um, mm, deg, s.
#include "closeloop/channel_table.h"
#include "common/face_runout.h"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace closeloop {

/// A thermocouple or displacement sensor fixed in the rig frame (run.json).
struct SensorPosition {
  std::string channel;     ///< column name in channels.csv, e.g. "disp_inner_2_um"
  std::string face;        ///< "inner" (piston side) or "outer" (finger side)
  double radius_mm = 95.7; ///< radius on the disc [mm]
  double angle_deg = 0.0;  ///< rig angle from the pad centre line, positive with the surface [deg]
};

/// The contents of run.json, with optional keys filled from the paper's rig.
struct RunConditions {
  std::string format = "brake-dyno-run/1";
  std::string name;
  std::string description;
  double initial_speed_rpm = 1200;
  double line_pressure_bar = 45;
  double initial_disc_temperature_C = 50;
  double ambient_temperature_C = 25;
  double inertia_kgm2 = 34;
  bool inertia_declared = true; ///< run.json gave inertia_kgm2 (else the default filled it)
  double sample_rate_Hz = 2000;
  std::optional<double> disc_angle_at_t0_deg; ///< a(0) [deg], for runs without angle_deg
  std::vector<SensorPosition> thermocouples;
  std::vector<SensorPosition> displacement_sensors;
};

/// Where the disc angle a(t) comes from.
enum class AngleSource {
  encoder,       ///< the angle_deg channel, unwrapped
  initial_angle, ///< disc_angle_at_t0_deg + integral of speed_rpm
  unknown        ///< neither: a(0) = 0 assumed, the phase to dtv0.csv must be estimated
};
std::string to_string(AngleSource s);

class MeasuredRun {
public:
  /// The required channels, in the order the writer puts them.
  static const std::array<const char*, 4> required_channels;
  static constexpr const char* format_id = "brake-dyno-run/1";
  /// |time_s| beyond this is refused [s] (a corrupt sample, not a stop).
  static constexpr double max_abs_time_s = 1e6;
  /// A record ending above this fraction of initial_speed_rpm with the line pressure still
  /// applied (> half of line_pressure_bar) gets the warning "the stop is incomplete".
  static constexpr double cut_stop_speed_fraction = 0.05;
  /// A record whose first time_s is later than this [s] (or whose times are all negative) is
  /// read with the times relative to its first sample (the format fixes no time origin; the
  /// models start the stop at t = 0), with a warning. Below it the times are kept as they are
  /// (a first sample just after the brake application).
  static constexpr double max_start_time_s = 0.1;
  /// The brake application: the first sample whose pressure_bar reaches this fraction of the
  /// record's 99th percentile (the models apply the line pressure as a step at t = 0; half
  /// way up a pressure's rise is where a step lines up with it). A record with more than
  /// max_start_time_s before it (a logger's pre-trigger part, at positive or negative times)
  /// is read from the application on, the times taken from there, with a warning.
  static constexpr double application_pressure_fraction = 0.5;
  /// Not a pre-trigger part but a pressure channel that rises late: before the application the
  /// disc loses more than this fraction of its start speed ...
  static constexpr double pre_trigger_max_speed_loss = 0.1;
  /// ... with more than this share of the record's torque impulse. With the brake released the
  /// disc is driven or coasts on the rig's drag (a few per cent of a brake torque): over a
  /// pre-trigger part as long as the stop that is a few per cent of the impulse and of the
  /// speed; a braked disc loses both in proportion (docs/closeloop.md, "a pre-trigger part").
  static constexpr double pre_trigger_max_impulse_share = 0.1;
  /// The record's time axis against the stop's mechanics: the brake torque's impulse over the
  /// stop to standstill over the angular momentum lost, inertia_kgm2 (omega_0 - omega_end),
  /// must lie in [1/max_momentum_ratio, max_momentum_ratio] (about 1 on a dynamometer: the
  /// torque is what decelerates the disc; a factor 10 leaves room for an undeclared inertia,
  /// rig drag and a transducer's gain, not for time_s in milliseconds: 1000).
  static constexpr double max_momentum_ratio = 10.0;
  /// A declared inertia_kgm2 whose momentum ratio (above) lies outside [1/x, x] for this x gets
  /// a warning naming the inertia the impulse implies: on a dynamometer the brake torque's
  /// impulse is I (omega_0 - omega_end) less the rig's drag and windage (a few per cent), read
  /// by a torque transducer within its tolerance (more than 10 % off fails a rig's daily
  /// check): 25 % is beyond both together (docs/closeloop.md, "the stop's mechanics").
  static constexpr double inertia_warning_ratio = 1.25;
  /// The angle_deg channel between two valid samples less than half a turn apart (by the speed
  /// integral) may differ from the speed's advance by at most this [deg]: more is a sample
  /// that contradicts the speed (a 50 % speed error over half a turn is 90 deg).
  static constexpr double max_encoder_disagreement_deg = 90.0;
  /// The unwrapped angle_deg may fall below its highest value so far by at most this [deg]
  /// (encoder dither at standstill, torsional vibration): more is an angle running backwards.
  static constexpr double max_encoder_step_back_deg = 5.0;
  /// A required channel or angle_deg with more than this fraction of its samples missing gets
  /// a warning (legal: the format's dropouts; suspicious: every other row empty, a channel at a
  /// lower rate than the table).
  static constexpr double max_missing_fraction_quiet = 0.25;
  /// initial_disc_temperature_C against each thermocouple's start, the median of its first
  /// start_temperature_window_s (at least 5 samples): the soaked disc, before the surface has
  /// heated much (it heats as sqrt(t): at the paper's 1200 rpm / 45 bar stop, 675 N m and
  /// 85 kW into the two faces of the 66-120 mm ring, 1.35 MW/m^2, a semi-infinite grey-iron
  /// surface of effusivity 13 400 W s^0.5/(m^2 K) heats by 2 q sqrt(t / pi) / e = 11 K in
  /// 0.01 s, about 8 K at the window's median; the synth's surrogate gives 6.4 K).
  static constexpr double start_temperature_window_s = 0.01;
  /// More than this apart [K] is a warning: the heating in the window (below 10 K up to about
  /// twice the paper's power), a soak's spread and a thermocouple's tolerance (about 10 K).
  static constexpr double max_start_temperature_warning_K = 30.0;
  static constexpr double max_start_temperature_error_K = 100.0;
  /// The soak's spread and a thermocouple's tolerance [K] (not the surface's heating: a
  /// channel in F with much heating is caught by the distance instead; 123 against 50 C is
  /// a channel in F, 95 against 50 C a warm start).
  static constexpr double start_temperature_unit_fit_K = 10.0;
  /// A dtv0.csv whose largest |inner_um|, |outer_um| is below this [um] gets a warning (mm in
  /// the um columns?): a machined disc's face run-out is tens of um, its DTV a few um, and a
  /// displacement sensor resolves about 0.1 um.
  static constexpr double max_implausible_runout_um = 1.0;

  MeasuredRun() = default;
  /// Builds a run from parts (the writer's side): the channel table must contain the required
  /// channels; dtv0_rows are (angle_deg, radius_mm, inner_um, outer_um). Only that is checked
  /// here: the full validation is read(), and the synth reads every folder it writes back.
  MeasuredRun(RunConditions conditions,
              ChannelTable channels,
              std::vector<std::array<double, 4>> dtv0_rows);

  /// Reads and validates a run folder. Throws common::InputError naming file, line, column/key.
  static MeasuredRun read(const std::filesystem::path& folder);

  /// Writes run.json (every key, optional ones included; disc_angle_at_t0_deg only if set),
  /// channels.csv (`digits` significant digits, NaN as "nan") and dtv0.csv, each file
  /// atomically (common::write_file_atomically). Creates the folder.
  void write(const std::filesystem::path& folder, int digits = 8) const;

  const RunConditions& conditions() const { return conditions_; }
  const ChannelTable& channels() const { return channels_; }
  const common::FaceRunout& dtv0() const { return dtv0_; }
  const std::vector<std::array<double, 4>>& dtv0_rows() const { return dtv0_rows_; }

  /// Non-fatal findings (unknown keys, channels named in run.json but absent, ...).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Optional run.json keys that were absent and got the paper-rig default ("inertia_kgm2 = 34").
  const std::vector<std::string>& filled_defaults() const { return filled_; }
  /// The stop's mechanics (a record that reaches standstill with a positive brake torque): the
  /// rotating inertia its brake torque implies, impulse / (omega_0 - omega_end) [kg m^2], with
  /// what it was measured over; nullopt where the record has no end to measure.
  struct ImpliedInertia {
    double inertia_kgm2;
    double from_rpm, to_rpm, duration_s;
  };
  const std::optional<ImpliedInertia>& implied_inertia() const { return implied_inertia_; }
  /// What the run cannot be used for ("no thermocouple channels: temperatures not compared").
  std::vector<std::string> missing_information() const;

  /// The run.json key that describes a sensor's channel ("thermocouples[0]"); empty for a
  /// channel placed at the paper rig's position (default_sensor_position).
  std::string sensor_key(const std::string& channel) const;

  bool has_temperatures() const { return !conditions_.thermocouples.empty(); }
  bool has_displacements() const { return !conditions_.displacement_sensors.empty(); }

  /// a(t) at every sample [deg], unwrapped (increases while the disc turns forward).
  const std::vector<double>& disc_angle_deg() const { return disc_angle_deg_; }
  AngleSource angle_source() const { return angle_source_; }
  /// The disc-frame angle seen by a sensor at rig angle theta: a(t) - theta [deg], unwrapped.
  std::vector<double> disc_angle_seen_by(double rig_angle_deg) const;

private:
  void validate_channels(const std::string& file, const std::vector<std::size_t>& line_of_row);
  void place_time_origin(const std::string& file);
  void drop_pre_trigger(const std::string& file, std::vector<std::size_t>& line_of_row);
  void check_sample_rate(const std::string& json_file,
                         const std::string& file,
                         const std::vector<std::size_t>& line_of_row);
  void reconcile_sensors(const std::string& file);
  void check_complete_stop(const std::string& file);
  void check_declared_conditions(const std::string& json_file, const std::string& file);
  void check_declared_temperature(const std::string& json_file, const std::string& file);
  void check_dtv0_magnitude(const std::string& file);
  void check_stop_mechanics(const std::string& json_file,
                            const std::string& file,
                            const std::vector<std::size_t>& line_of_row);
  void compute_disc_angle(const std::string& file);
  void check_encoder_angle(const std::string& file, const std::vector<std::size_t>& line_of_row);
  /// The speed at the record's start: the median of speed_rpm over its first 0.1 s (at least 5
  /// samples); NaN if none is valid.
  double start_speed_rpm() const;
  /// The median of a channel over the record's first window_s (at least 5 samples); NaN if none.
  double start_median(const std::string& channel, double window_s) const;

  RunConditions conditions_;
  std::optional<ImpliedInertia> implied_inertia_;
  ChannelTable channels_;
  common::FaceRunout dtv0_;
  std::vector<std::array<double, 4>> dtv0_rows_;
  std::vector<std::string> warnings_, filled_;
  std::map<std::string, std::string> sensor_keys_; ///< channel -> run.json key of its sensor
  std::vector<double> disc_angle_deg_;
  AngleSource angle_source_ = AngleSource::unknown;
};

/// The paper rig's sensor layout (NOTES 4; spec example): thermocouples temp_inner_C /
/// temp_outer_C at R_e = 95.7 mm, rig angle 0; displacement sensors disp_<face>_<k>_um at
/// 80, 95.7, 115 mm, rig angle 90 deg. Used to place channels that run.json does not describe.
std::optional<SensorPosition> default_sensor_position(const std::string& channel);

} // namespace closeloop
