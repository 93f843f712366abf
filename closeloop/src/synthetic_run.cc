#include "closeloop/synthetic_run.h"

#include "closeloop/forward_model.h"
#include "closeloop/run_requirements.h"
#include "closeloop/thermal_surrogate.h"

#include "common/errors.h"
#include "common/parameters.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <regex>

namespace closeloop {

using common::cat;
using common::Patterns::Anything;
using common::Patterns::Bool;
using common::Patterns::Double;
using common::Patterns::Integer;
using common::Patterns::Selection;

void SyntheticRun::Options::declare_parameters(common::ParameterHandler& prm) {
  prm.enter_subsection("Measured run");
  prm.declare_entry("Name", "synthetic-stop", Anything(), "[-] run.json 'name'");
  prm.declare_entry("Description", "synthetic run written by brake-judder synth", Anything(),
                    "[-] run.json 'description' (free text)");
  prm.declare_entry("Ambient temperature", "25", Double(-60, 200),
                    "[C] run.json 'ambient_temperature_C' (the spec's example: 25)");
  prm.declare_entry("Model output rate", "10000", Double(10, 1e6),
                    "[Hz] rate of the model's true signals (overrides Output/Sample rate); the "
                    "measurement resamples them, so it should be several times Sample rate");
  prm.declare_entry("Tail after standstill", "0.5", Double(0, 60),
                    "[s] recording after the disc stopped (speed 0, pressure held, torque 0)");
  prm.declare_entry("Disc angle", "encoder", Selection("encoder|initial angle|none"),
                    "[-] how the phase is recorded: an angle_deg channel (encoder), only "
                    "disc_angle_at_t0_deg in run.json, or neither (phase to be estimated)");
  prm.declare_entry("Run-out angles", "360", Integer(8, 36000),
                    "[-] disc-frame angles per radius in dtv0.csv (harmonic DTV0 only; a DTV0 "
                    "file is copied row by row)");
  prm.declare_entry("Run-out radii", "80, 95.7, 115", Anything(),
                    "[mm] radii of dtv0.csv (harmonic DTV0 only; comma-separated, ascending)");
  prm.declare_entry("Mid-plane run-out harmonics", "1:20:30", Anything(),
                    "[um] 'order:amplitude_um:phase_deg; ...' lateral run-out of the mid-plane "
                    "(inner += m, outer -= m: no thickness change, seen by the displacement "
                    "sensors only); harmonic DTV0 only; empty = none");
  prm.declare_entry("Cold displacement channels", "false", Bool(),
                    "[-] without --sensors: write disp_<face>_<k>_um of the paper rig from the "
                    "cold run-out alone (no thermal growth)");
  prm.declare_entry("Thermocouples", "surrogate", Selection("surrogate|none"),
                    "[-] without --sensors: temp_inner_C / temp_outer_C of the paper rig from "
                    "the close-loop's disc-thermal surrogate on the stop's friction power "
                    "(thermal effects b-f act on it), or no thermocouples");
  prm.declare_entry("Add cold run-out to sensor displacements", "true", Bool(),
                    "[-] the virtual sensors' disp_* (thermal, minus the cold ring mean) plus "
                    "the cold run-out at the angle the sensor sees, a(t) - theta");
  prm.declare_entry("Declare omitted channels", "true", Bool(),
                    "[-] run.json keeps listing omitted sensors (a reader must warn and ignore "
                    "them, as for a sensor that failed during the run)");
  prm.declare_entry("Seed", "1", Integer(0, 2147483647),
                    "[-] seed of the random engine (std::mt19937_64): same seed, same run");
  prm.declare_entry("Digits", "8", Integer(4, 17),
                    "[-] significant digits of the values in channels.csv");
  prm.leave_subsection();
}

SyntheticRun::Options SyntheticRun::Options::from_parameters(common::ParameterHandler& prm) {
  Options o;
  prm.enter_subsection("Measured run");
  o.name = prm.get("Name");
  o.description = prm.get("Description");
  o.ambient_temperature_C = prm.get_double("Ambient temperature");
  o.model_output_rate_Hz = prm.get_double("Model output rate");
  o.tail_s = prm.get_double("Tail after standstill");
  const std::string a = prm.get("Disc angle");
  o.angle = a == "encoder"         ? AngleChannel::encoder
            : a == "initial angle" ? AngleChannel::initial_angle
                                   : AngleChannel::none;
  o.runout_angles = prm.get_integer("Run-out angles");
  o.runout_radii_mm =
      common::parse_double_list(prm.get("Run-out radii"), "Measured run/Run-out radii");
  common::require(!o.runout_radii_mm.empty(), "Measured run/Run-out radii: at least one radius");
  for (std::size_t i = 0; i < o.runout_radii_mm.size(); ++i) {
    common::require(o.runout_radii_mm[i] > 0, cat("Measured run/Run-out radii: radius ",
                                                  o.runout_radii_mm[i], " mm must be > 0"));
    common::require(i == 0 || o.runout_radii_mm[i] > o.runout_radii_mm[i - 1],
                    "Measured run/Run-out radii: radii must be strictly ascending");
  }
  o.midplane_runout = common::parse_harmonics(prm.get("Mid-plane run-out harmonics"),
                                              "Measured run/Mid-plane run-out harmonics");
  o.cold_displacement_channels = prm.get_bool("Cold displacement channels");
  o.surrogate_thermocouples = prm.get("Thermocouples") == "surrogate";
  o.add_cold_runout_to_sensors = prm.get_bool("Add cold run-out to sensor displacements");
  o.declare_omitted_channels = prm.get_bool("Declare omitted channels");
  o.seed = static_cast<unsigned long>(prm.get_integer("Seed"));
  o.digits = prm.get_integer("Digits");
  prm.leave_subsection();
  return o;
}

SyntheticRun::SyntheticRun(judder::JudderRunParameters judder_params,
                           Options options,
                           MeasurementChain::Options chain,
                           std::vector<std::shared_ptr<Effect>> effects)
    : judder_(std::move(judder_params))
    , options_(std::move(options))
    , chain_(std::move(chain))
    , effects_(std::move(effects)) {
  judder_.sample_rate_Hz = options_.model_output_rate_Hz;
  common::require(options_.model_output_rate_Hz >= chain_.options().sample_rate_Hz,
                  cat("Measured run/Model output rate = ", options_.model_output_rate_Hz,
                      " Hz is below Measured run/Sample rate = ", chain_.options().sample_rate_Hz,
                      " Hz: the measurement would interpolate between model samples"));
}

void SyntheticRun::set_virtual_sensors(common::CsvTable sensors) {
  // Another table given as --sensors (the FE's dtvT.csv: time_s and 109 phi_* columns) was
  // taken for a table without sensors: a run without thermocouples or displacement sensors,
  // its columns ignored without a word. The sidecar's format, where it has one, names what
  // the table is; a table of the older layout (comments, no sidecar) must still have sensors.
  if (!sensors.meta.is_null() && sensors.meta.contains("table_format")) {
    const auto& f = sensors.meta["table_format"];
    const std::string format = f.is_string() ? f.get<std::string>() : f.dump();
    common::require(format == virtual_sensors_format,
                    cat("synth --sensors '", common::printable(sensors.file), "': its sidecar ",
                        common::csv_sidecar_path(sensors.file).string(), " declares table_format '",
                        common::printable(format), "', not a virtual-sensor table; expected '",
                        virtual_sensors_format,
                        "' (the thermal stage's sensors.csv: time_s, temp_*_C, disp_*_um)",
                        format == "brake-judder-dtvT/1"
                            ? ": a DTV_T table is given with --dtvT, not --sensors"
                            : ""));
  }
  {
    std::size_t n_sensors = 0;
    for (const auto& c : sensors.header)
      n_sensors += is_temperature_channel(c) || is_displacement_channel(c);
    std::string first;
    for (std::size_t j = 0; j < sensors.header.size() && j < 4; ++j)
      first += (j ? ", " : "") + common::printable(sensors.header[j]);
    common::require(n_sensors > 0,
                    cat("synth --sensors '", common::printable(sensors.file),
                        "': no temp_*_C or disp_*_um column (its ", sensors.header.size(),
                        " columns: ", first, sensors.header.size() > 4 ? ", ..." : "",
                        "): not a virtual-sensor table; expected the thermal stage's "
                        "sensors.csv (time_s, temp_<name>_C in deg C, disp_<name>_um in um)"));
  }
  (void)sensors.column("time_s");
  for (std::size_t i = 1; i < sensors.n_rows(); ++i)
    common::require(sensors.rows[i][sensors.column("time_s")] >
                        sensors.rows[i - 1][sensors.column("time_s")],
                    common::location(sensors.file, sensors.line_of_row[i], "time_s") +
                        ": time is not strictly increasing");
  // The sensors' values in their columns' units (the thermal stage writes deg C and um): a
  // table in kelvin or with absurd values was blamed on the synth settings by the reader of
  // the run it would make.
  for (std::size_t j = 0; j < sensors.header.size(); ++j) {
    const std::string& c = sensors.header[j];
    const bool temp = is_temperature_channel(c);
    const bool disp = is_displacement_channel(c);
    if (!temp && !disp)
      continue;
    double lo = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < sensors.n_rows(); ++i)
      lo = std::min(lo, sensors.rows[i][j]);
    for (std::size_t i = 0; i < sensors.n_rows(); ++i) {
      const double v = sensors.rows[i][j];
      if (temp ? (v >= -100.0 && v <= 1500.0) : std::abs(v) <= 1e4)
        continue;
      throw common::InputError(
          cat(common::location(sensors.file, sensors.line_of_row[i], c), ": ", v,
              temp ? " deg C, outside [-100, 1500] deg C (a disc's temperature in a stop)" +
                         std::string(lo > 200.0 ? ": in kelvin? (323.15 K = 50 deg C)" : "")
                   : std::string(" um, beyond 1e4 um (10 mm) of face displacement: in nm, or "
                                 "metres?"),
              "; the --sensors table's columns are in the units of their names (the thermal "
              "stage's sensors.csv)"));
    }
  }
  sensor_positions_.clear();
  // Positions from the sidecar sensors.meta.json (thermal_outputs.cc writes them): an object
  // {"<channel>": {"radius_mm": r, "rig_angle_deg": a}} under properties.sensor_positions.
  std::map<std::string, std::pair<double, double>> side_positions;
  if (!sensors.meta.is_null() && sensors.meta.contains("properties") &&
      sensors.meta["properties"].contains("sensor_positions")) {
    const std::string side = common::csv_sidecar_path(sensors.file).string();
    const auto& pos = sensors.meta["properties"]["sensor_positions"];
    common::require(pos.is_object(), side + ": properties.sensor_positions must be an object");
    for (auto it = pos.begin(); it != pos.end(); ++it) {
      const auto field = [&](const char* key) {
        const std::string what = side + ": properties.sensor_positions." + it.key() + "." + key;
        common::require(it.value().is_object() && it.value().contains(key), what + " is missing");
        const auto& v = it.value()[key];
        common::require(v.is_number() && std::isfinite(v.get<double>()) &&
                            std::abs(v.get<double>()) < 1e6,
                        what +
                            " must be a finite number of magnitude below 1e6 (mm or deg), "
                            "found " +
                            v.dump());
        return v.get<double>();
      };
      side_positions[it.key()] = {field("radius_mm"), field("rig_angle_deg")};
    }
  }
  // Else from the comment lines of the older layout.
  std::optional<double> tc_radius, tc_angle, disp_angle;
  std::map<int, double> disp_radius;
  static const std::regex tc(
      R"(thermocouples: radius ([-+0-9.eE]+) mm, rig angle ([-+0-9.eE]+) deg)");
  static const std::regex da(R"(displacement sensors: rig angle ([-+0-9.eE]+) deg)");
  static const std::regex dr(R"(disp_\*_([0-9]+)_um: radius ([-+0-9.eE]+) mm)");
  // The regexes admit "-", "1e999" or a 30-digit index: a number that does not parse or is not
  // finite is an InputError naming the file and the comment, not std::stod's exception.
  const auto number = [&](const std::string& text, const std::string& comment) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    common::require(end != text.c_str() && *end == '\0' && std::isfinite(v) && std::abs(v) < 1e6,
                    sensors.file + ": comment '" + comment + "': '" + text +
                        "' is not a finite number of magnitude below 1e6 (mm or deg)");
    return v;
  };
  for (const auto& c : sensors.comments) {
    std::smatch m;
    if (std::regex_search(c, m, tc))
      tc_radius = number(m[1], c), tc_angle = number(m[2], c);
    if (std::regex_search(c, m, da))
      disp_angle = number(m[1], c);
    if (std::regex_search(c, m, dr)) {
      common::require(m[1].length() <= 2, sensors.file + ": comment '" + c + "': sensor index '" +
                                              m[1].str() + "' is not a displacement sensor number");
      disp_radius[std::stoi(m[1])] = number(m[2], c);
    }
  }
  // Where each position came from, for the friction-ring check below.
  std::map<std::string, std::string> position_source;
  for (const auto& h : sensors.header) {
    const bool inner = h.find("_inner") != std::string::npos;
    const bool outer = h.find("_outer") != std::string::npos;
    if (!(inner || outer))
      continue;
    SensorPosition pos{h, inner ? "inner" : "outer", 95.7, 0.0};
    if (const auto it = side_positions.find(h); it != side_positions.end()) {
      pos.radius_mm = it->second.first, pos.angle_deg = it->second.second;
      sensor_positions_[h] = pos;
      position_source[h] =
          cat("its sidecar ", common::csv_sidecar_path(sensors.file).string(),
              " (properties.sensor_positions.", common::printable(h), ".radius_mm)");
      continue;
    }
    if (h.rfind("temp_", 0) == 0 && tc_radius) {
      pos.radius_mm = *tc_radius, pos.angle_deg = *tc_angle;
      sensor_positions_[h] = pos;
      position_source[h] = "its comment 'thermocouples: radius ... mm'";
    }
    std::smatch m;
    static const std::regex dk(R"(disp_(inner|outer)_([0-9]+)_um)");
    if (std::regex_match(h, m, dk) && m[2].length() <= 2 && disp_angle &&
        disp_radius.count(std::stoi(m[2]))) {
      pos.radius_mm = disp_radius[std::stoi(m[2])], pos.angle_deg = *disp_angle;
      sensor_positions_[h] = pos;
      position_source[h] = cat("its comment 'disp_*_", m[2].str(), "_um: radius ... mm'");
    }
  }
  // run.json declares these positions, and close-loop refuses a sensor more than
  // friction_ring_margin_mm off the friction ring (check_radii_against_friction_ring): synth
  // wrote such a run without a word (eighth probe: 400 mm from a sidecar, on a 66-120 mm ring).
  // The same ring and margin as Measured run/Run-out radii (synth_command.cc).
  {
    const double ri = judder_.brake.pad_inner_radius_mm, ro = judder_.brake.pad_outer_radius_mm;
    for (const auto& [h, pos] : sensor_positions_) {
      const double r = pos.radius_mm;
      common::require(
          r >= ri - friction_ring_margin_mm && r <= ro + friction_ring_margin_mm,
          cat("synth --sensors '", common::printable(sensors.file), "': ", position_source[h],
              " places ", common::printable(h), " at radius ", r, " mm, more than ",
              friction_ring_margin_mm, " mm ", r < ri ? "inside" : "outside",
              " the friction ring [", ri, ", ", ro,
              "] mm (Brake/Pad inner radius, Brake/Pad outer radius): a sensor off the friction "
              "face, which the run's reader and close-loop refuse; expected the radius the "
              "thermal stage placed it at (its Sensors/Thermocouple radius, Displacement sensor "
              "radii), in mm"));
    }
  }
  for (const auto& h : sensors.header) {
    const bool sensor = (h.rfind("temp_", 0) == 0 || h.rfind("disp_", 0) == 0);
    if (sensor && !sensor_position(h))
      throw common::InputError(sensors.file + ": column '" + h +
                               "' is not a sensor of the paper rig's layout (temp_inner_C, "
                               "temp_outer_C, disp_<inner|outer>_<1..3>_um) and neither the "
                               "sidecar " +
                               common::csv_sidecar_path(sensors.file).string() +
                               " (properties.sensor_positions) nor the file's comments give "
                               "its position");
  }
  sensors_ = std::move(sensors);
}

std::vector<std::string>
SyntheticRun::check_sensor_coverage(double t_first, double t_last, double t_stop) const {
  // The virtual sensors are interpolated in time and held outside their table: held over the
  // braking, the temperatures would stop rising while the disc still heats (a silently wrong
  // run): an error. Held over the tail after standstill (no heat input; the models may ignore
  // it): a warning. One interval of the table's own sampling is no hold to speak of.
  std::vector<std::string> warnings;
  const std::string& f = sensors_->file;
  {
    // A column whose position neither the sidecar nor the comments give is placed where the
    // paper rig has it, and run.json declares that: right for the thermal stage's own
    // sensors.csv at its defaults, wrong for a table of sensors set elsewhere whose sidecar
    // was not copied with it (a sixth probe: 75 mm declared as 95.7 mm without a word).
    std::string defaulted;
    for (const auto& h : sensors_->header)
      if (!sensor_positions_.count(h))
        if (const auto pos = default_sensor_position(h))
          defaulted += cat(defaulted.empty() ? "" : ", ", h, " at ", pos->radius_mm, " mm");
    if (!defaulted.empty())
      warnings.push_back(cat(
          "synth --sensors '", common::printable(f), "': neither its sidecar ",
          common::csv_sidecar_path(f).string(),
          " (properties.sensor_positions) nor its comments give the position of ", defaulted,
          ": run.json declares the paper rig's positions for them; if the table's sensors "
          "were elsewhere (Sensors/Thermocouple radius, Displacement sensor radii of the thermal "
          "stage), copy the sidecar with the table"));
  }
  const std::vector<double> ts = sensors_->column_values("time_s");
  const std::size_t n = ts.size();
  if (n == 0)
    return warnings;
  const auto line = [&](std::size_t i) {
    return i < sensors_->line_of_row.size() ? sensors_->line_of_row[i] : i;
  };
  const double first_step = n >= 2 ? ts[1] - ts[0] : 0.0;
  const double last_step = n >= 2 ? ts[n - 1] - ts[n - 2] : 0.0;
  common::require(
      ts.front() <= t_first + first_step,
      cat("synth --sensors '", common::printable(f), "': the table starts at t = ", ts.front(),
          " s (line ", line(0), "), after the stop's start at t = ", t_first,
          " s: its first temperatures and displacements would be held back to the start; "
          "expected a table from t = ",
          t_first, " s (the thermal stage writes its first row at t = 0)"));
  common::require(
      ts.back() + last_step >= t_stop,
      cat("synth --sensors '", common::printable(f), "': the table ends at t = ", ts.back(),
          " s (line ", line(n - 1), "), but the stop lasts ", t_stop,
          " s (to standstill): its last temperatures and displacements would be held over the "
          "remaining ",
          t_stop - ts.back(),
          " s of braking; expected a table covering the stop (the thermal stage's Time "
          "stepping/End time >= ",
          t_stop, " s)"));
  if (ts.back() + last_step < t_last)
    warnings.push_back(
        cat("synth --sensors '", common::printable(f), "': the table ends at t = ", ts.back(),
            " s (line ", line(n - 1),
            ts.back() < t_stop
                ? cat("), within one of its intervals (", last_step, " s) of the standstill at ")
                : std::string("), after the standstill at "),
            t_stop, " s but before the record's end at ", t_last,
            " s (Measured run/Tail after standstill): its last values are held over the last ",
            t_last - ts.back(), " s of the tail"));
  return warnings;
}

std::optional<SensorPosition> SyntheticRun::sensor_position(const std::string& channel) const {
  const auto it = sensor_positions_.find(channel);
  if (it != sensor_positions_.end())
    return it->second;
  return default_sensor_position(channel);
}

namespace {
// The cold run-out of both faces: DTV0 (judder parameters) split evenly between the faces,
// plus the mid-plane run-out m (inner += m, outer -= m), or the judder's DTV0 file as is.
common::FaceRunout cold_runout(const judder::JudderRunParameters& p,
                               const std::vector<common::Harmonic>& midplane) {
  if (p.dtv0_source == "file")
    return common::FaceRunout::read_csv(p.dtv0_file);
  std::vector<common::Harmonic> inner, outer;
  if (p.dtv0_source == "harmonics")
    for (auto h : common::parse_harmonics(p.dtv0_harmonics, "Excitation/DTV0 harmonics")) {
      h.amplitude_um *= 0.5;
      inner.push_back(h);
      outer.push_back(h);
    }
  for (auto h : midplane) {
    inner.push_back(h);
    h.amplitude_um = -h.amplitude_um;
    outer.push_back(h);
  }
  return common::FaceRunout::from_harmonics(inner, outer);
}
} // namespace

std::vector<std::array<double, 4>> SyntheticRun::dtv0_rows() const {
  std::vector<std::array<double, 4>> rows;
  if (judder_.dtv0_source == "file") {
    const common::CsvTable d = common::read_csv(judder_.dtv0_file);
    const std::size_t ca = d.column("angle_deg"), cr = d.column("radius_mm"),
                      ci = d.column("inner_um"), co = d.column("outer_um");
    for (const auto& row : d.rows)
      rows.push_back({{row[ca], row[cr], row[ci], row[co]}});
    return rows;
  }
  const common::FaceRunout cold = cold_runout(judder_, options_.midplane_runout);
  for (const double r : options_.runout_radii_mm)
    for (int i = 0; i < options_.runout_angles; ++i) {
      const double a = 360.0 * i / options_.runout_angles;
      rows.push_back({{a, r, cold.inner_um(a, r), cold.outer_um(a, r)}});
    }
  return rows;
}

SyntheticRun::Result SyntheticRun::generate() const {
  // The true signals come from the close-loop's forward model (the same data path the loop
  // simulates: effects -> judder -> thermal surrogate -> true signals -> effects), with the
  // synth's own sensors: the paper rig's thermocouples through the surrogate, or the FE's
  // virtual sensors as given channels; displacements from the cold run-out.
  ForwardModel::Options fo;
  fo.model_output_rate_Hz = options_.model_output_rate_Hz;
  fo.tail_s = options_.tail_s;
  fo.ambient_temperature_C = options_.ambient_temperature_C;
  fo.cold_runout = cold_runout(judder_, options_.midplane_runout);
  fo.cache_size = 1;
  auto rig = [](const std::string& channel) { return *default_sensor_position(channel); };
  if (sensors_) {
    const auto ts = sensors_->column_values("time_s");
    for (const auto& h : sensors_->header) {
      const auto pos = sensor_position(h);
      if (!pos)
        continue;
      fo.given_channels.push_back(
          {*pos, ts, sensors_->column_values(h), options_.add_cold_runout_to_sensors});
    }
    fo.simulate_temperatures = false;
    // Thermal effects act on the surrogate's temperatures; the FE's are given as they are.
    for (const auto& e : effects_) {
      common::require(!e->is_active() || e->stage() != EffectStage::thermal_inputs,
                      cat("synth: effect '", e->name(),
                          "' changes the disc's thermal inputs, but the temperatures come from "
                          "--sensors (the FE's virtual sensors), which no effect can change; "
                          "drop --sensors to use the thermal surrogate"));
    }
  } else {
    if (options_.surrogate_thermocouples)
      for (const char* c : {"temp_inner_C", "temp_outer_C"})
        fo.thermocouples.push_back(rig(c));
    if (options_.cold_displacement_channels)
      for (const char* face : {"inner", "outer"})
        for (int k = 1; k <= 3; ++k)
          fo.displacement_sensors.push_back(rig(cat("disp_", face, "_", k, "_um")));
  }
  const ForwardModel forward(judder_, fo);
  ForwardModel::Details details;
  const ChannelTable truth = forward.true_signals(effects_, &details);
  Result r;
  r.model = *details.model;
  // A stop cut by Stop/Maximum duration was written as a measured run whose disc fell from
  // the speed reached to 0 in one sample (the data tail at standstill), full pressure held:
  // no rig records that, and close-loop would compare it as an ordinary stop.
  if (!r.model.stopped) {
    const double n0 = judder_.stop.initial_speed_rpm, n_end = r.model.final_speed_rpm;
    const double t_max = judder_.max_duration_s;
    // At the mean deceleration so far, the stop would need about t_max n0 / (n0 - n_end).
    const double t_needed = n_end < n0 ? t_max * n0 / (n0 - n_end) : INFINITY;
    throw common::InputError(cat(
        "synth: the stop did not end within Stop/Maximum duration = ", t_max,
        " s: the disc is still at ", n_end, " rpm (from Stop/Initial speed = ", n0,
        " rpm), above Stop/Standstill speed = ", judder_.standstill_speed_rpm,
        " rpm; a measured run is a stop to standstill (its disc would drop from ", n_end,
        " rpm to 0 in one sample); nothing was written. Expected Stop/Maximum duration above the "
        "stop's length",
        std::isfinite(t_needed) ? cat(" (about ", t_needed, " s at its mean deceleration so far)")
                                : std::string(" (the disc does not slow down: check the brake "
                                              "torque against the rotating inertia)")));
  }
  if (sensors_)
    r.warnings =
        check_sensor_coverage(truth.time_s().front(), truth.time_s().back(), r.model.stop_time_s);
  judder::JudderRunParameters params = judder_;
  for (const auto& e : effects_)
    if (e->stage() == EffectStage::judder_inputs)
      static_cast<const JudderInputEffect&>(*e).modify_model_inputs(params);

  std::mt19937_64 rng(options_.seed);
  std::vector<const Effect*> eff;
  for (const auto& e : effects_)
    eff.push_back(e.get());
  ChannelTable measured = chain_.apply(truth, eff, rng, &r.truth);
  if (options_.angle != AngleChannel::encoder) {
    measured.remove("angle_deg");
    r.truth.remove("angle_deg");
  }

  RunConditions c;
  c.name = options_.name;
  c.description = options_.description;
  c.initial_speed_rpm = params.stop.initial_speed_rpm;
  c.line_pressure_bar = params.stop.line_pressure_bar;
  c.initial_disc_temperature_C = params.stop.initial_temperature_C;
  c.ambient_temperature_C = options_.ambient_temperature_C;
  c.inertia_kgm2 = params.inertia();
  c.inertia_declared = options_.declare_inertia;
  c.sample_rate_Hz = chain_.options().sample_rate_Hz;
  if (options_.angle == AngleChannel::initial_angle)
    c.disc_angle_at_t0_deg = common::wrap_degrees(params.initial_angle_deg);
  for (const auto& name : truth.names()) {
    const auto pos = sensor_position(name);
    if (!pos || (!measured.has(name) && !options_.declare_omitted_channels))
      continue;
    (name.rfind("temp_", 0) == 0 ? c.thermocouples : c.displacement_sensors).push_back(*pos);
  }
  r.run = MeasuredRun(c, std::move(measured), dtv0_rows());

  // Ground truth, recorded beside the run folder (never inside: the close-loop must not see it).
  nlohmann::json rec;
  rec["format"] = "brake-judder-synth-record/1";
  rec["run_name"] = c.name;
  rec["stop_time_s"] = r.model.stop_time_s;
  rec["stopped"] = r.model.stopped;
  rec["excitation"] = details.excitation;
  rec["with_thermo_mechanical_coupling"] = details.with_thermal_dtv;
  rec["temperatures"] = sensors_                         ? "virtual sensors (--sensors)"
                        : details.temperatures_simulated ? "thermal surrogate"
                                                         : "none";
  rec["second_judder_pass"] = details.second_pass;
  rec["virtual_sensors"] = sensors_ ? sensors_->file : "";
  rec["initial_disc_angle_deg"] = params.initial_angle_deg;
  rec["seed"] = options_.seed;
  nlohmann::json noise = nlohmann::json::object();
  for (const auto& name : r.run.channels().names())
    noise[name] = chain_.noise_std(name);
  const auto& co = chain_.options();
  const double dt = 1.0 / co.sample_rate_Hz;
  const double mean_len =
      co.dropout_mean_length_s > 0
          ? dt + co.dropout_mean_length_s * std::exp(-dt / co.dropout_mean_length_s)
          : dt;
  rec["artefacts"] = {
      {"sample_rate_Hz", co.sample_rate_Hz},
      {"jitter_s", co.jitter_s},
      {"encoder_counts", co.encoder_counts},
      {"noise_std", noise},
      {"dropout_rate_per_s", co.dropout_rate_per_s},
      {"dropout_mean_length_s", co.dropout_mean_length_s},
      // Covered fraction of a Poisson process of runs of mean length E[max(L, dt)].
      {"expected_dropout_fraction", 1.0 - std::exp(-co.dropout_rate_per_s * mean_len)},
      {"omitted_channels", co.omitted_channels},
      {"model_output_rate_Hz", options_.model_output_rate_Hz},
      {"tail_after_standstill_s", options_.tail_s}};
  nlohmann::json ej = nlohmann::json::array();
  for (const auto& e : effects_)
    ej.push_back(e->to_json());
  rec["effects"] = ej;
  r.record = rec;
  return r;
}

} // namespace closeloop
