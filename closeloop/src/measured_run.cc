#include "closeloop/measured_run.h"

#include "common/disc_kinematics.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/dtv0_checks.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/json_file.h"
#include "common/text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace closeloop {

using common::cat;
using common::InputError;
using nlohmann::json;

const std::array<const char*, 4> MeasuredRun::required_channels = {
    {"time_s", "speed_rpm", "pressure_bar", "torque_Nm"}};

std::string to_string(AngleSource s) {
  switch (s) {
  case AngleSource::encoder:
    return "angle_deg channel (encoder), unwrapped";
  case AngleSource::initial_angle:
    return "disc_angle_at_t0_deg + integral of speed_rpm";
  case AngleSource::unknown:
    break;
  }
  return "unknown (no angle_deg channel, no disc_angle_at_t0_deg): a(0) = 0 assumed, the phase "
         "between dtv0.csv and the time series must be estimated";
}

std::optional<SensorPosition> default_sensor_position(const std::string& channel) {
  // The spec's example layout, which is the paper's rig (NOTES 4: thermocouples and the middle
  // displacement sensor at R_e).
  static const std::map<std::string, SensorPosition> layout = {
      {"temp_inner_C", {"temp_inner_C", "inner", 95.7, 0.0}},
      {"temp_outer_C", {"temp_outer_C", "outer", 95.7, 0.0}},
      {"disp_inner_1_um", {"disp_inner_1_um", "inner", 80.0, 90.0}},
      {"disp_inner_2_um", {"disp_inner_2_um", "inner", 95.7, 90.0}},
      {"disp_inner_3_um", {"disp_inner_3_um", "inner", 115.0, 90.0}},
      {"disp_outer_1_um", {"disp_outer_1_um", "outer", 80.0, 90.0}},
      {"disp_outer_2_um", {"disp_outer_2_um", "outer", 95.7, 90.0}},
      {"disp_outer_3_um", {"disp_outer_3_um", "outer", 115.0, 90.0}}};
  const auto it = layout.find(channel);
  if (it == layout.end())
    return std::nullopt;
  return it->second;
}

namespace {

constexpr std::size_t max_name_length = 200; // run.json "name" [characters]

std::string type_name(const json& v) {
  return v.type_name();
}

// --------------------------------------------------------------------------- run.json helpers
class JsonReader {
public:
  JsonReader(std::string file, std::vector<std::string>& warnings, std::vector<std::string>& filled)
      : file_(std::move(file))
      , warnings_(warnings)
      , filled_(filled) {}

  std::string where(const std::string& key) const { return file_ + ": key '" + key + "'"; }

  double number(const json& obj,
                const std::string& key,
                const std::string& path,
                std::optional<double> fallback,
                double lo,
                double hi,
                bool lo_open,
                const std::string& expected) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (!fallback)
        throw InputError(file_ + ": required key '" + path + "' is missing");
      filled_.push_back(cat(path, " = ", *fallback, " (paper-rig default)"));
      return *fallback;
    }
    if (!it->is_number())
      throw InputError(where(path) + ": expected a number (" + expected + "), got " +
                       type_name(*it) + " " + it->dump());
    const double v = it->get<double>();
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (!ok)
      throw InputError(where(path) + ": value " + cat(v) + " outside the expected range " +
                       expected);
    return v;
  }

  std::string string(const json& obj,
                     const std::string& key,
                     const std::string& path,
                     const std::optional<std::string>& fallback,
                     bool record_fill = true) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (!fallback)
        throw InputError(file_ + ": required key '" + path + "' is missing");
      if (record_fill)
        filled_.push_back(path + " = \"" + *fallback + "\" (default)");
      return *fallback;
    }
    if (!it->is_string())
      throw InputError(where(path) + ": expected a string, got " + type_name(*it) + " " +
                       it->dump());
    return it->get<std::string>();
  }

  void
  unknown_keys(const json& obj, const std::set<std::string>& known, const std::string& prefix) {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!known.count(it.key()))
        warnings_.push_back(file_ + ": unknown key '" + prefix + it.key() + "' ignored");
  }

  const std::string& file() const { return file_; }
  std::vector<std::string>& filled() { return filled_; }

private:
  std::string file_;
  std::vector<std::string>& warnings_;
  std::vector<std::string>& filled_;
};

std::vector<SensorPosition>
read_sensors(JsonReader& r, const json& root, const std::string& key, double default_angle_deg) {
  std::vector<SensorPosition> out;
  const auto it = root.find(key);
  if (it == root.end())
    return out; // filled later from the channels present (reconcile_sensors)
  if (!it->is_array())
    throw InputError(r.where(key) + ": expected an array of sensor objects, got " + type_name(*it));
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& e = (*it)[i];
    const std::string path = cat(key, "[", i, "]");
    if (!e.is_object())
      throw InputError(r.where(path) +
                       ": expected an object {\"channel\": ..., \"face\": ..., "
                       "\"radius_mm\": ..., \"angle_deg\": ...}, got " +
                       type_name(e));
    r.unknown_keys(e, {"channel", "face", "radius_mm", "angle_deg"}, path + ".");
    SensorPosition s;
    s.channel = r.string(e, "channel", path + ".channel", std::nullopt);
    if (s.channel.empty())
      throw InputError(r.where(path + ".channel") + ": empty channel name");
    // A sensor's channel is named by its quantity and unit (measured-run format, channels.csv):
    // a thermocouple temp_<name>_C, a displacement sensor disp_<name>_um. Another name (a
    // required channel above all) would be read as that sensor's signal.
    const bool thermocouple = key == "thermocouples";
    const bool name_ok =
        thermocouple ? is_temperature_channel(s.channel) : is_displacement_channel(s.channel);
    if (!name_ok) {
      const bool required = std::find_if(MeasuredRun::required_channels.begin(),
                                         MeasuredRun::required_channels.end(), [&](const char* c) {
                                           return s.channel == c;
                                         }) != MeasuredRun::required_channels.end();
      throw InputError(
          r.where(path + ".channel") + ": \"" + common::printable(s.channel) + "\" is " +
          (required ? "a required channel of the format, not a sensor's"
           : (is_temperature_channel(s.channel) || is_displacement_channel(s.channel))
               ? "the channel of the other kind of sensor"
               : "not a " + std::string(thermocouple ? "temperature" : "displacement") +
                     " channel") +
          "; a " + (thermocouple ? "thermocouple's" : "displacement sensor's") +
          " channel is a column of channels.csv named " +
          (thermocouple ? "temp_<name>_C (in C, e.g. temp_inner_C)"
                        : "disp_<name>_um (in um, e.g. disp_inner_1_um)") +
          " (measured-run format)");
    }
    const auto def = default_sensor_position(s.channel);
    // The face is usually evident from the name (temp_inner_C): liberal, infer it if absent.
    std::optional<std::string> face_fallback;
    if (s.channel.find("inner") != std::string::npos)
      face_fallback = "inner";
    else if (s.channel.find("outer") != std::string::npos)
      face_fallback = "outer";
    s.face = r.string(e, "face", path + ".face", face_fallback);
    if (s.face != "inner" && s.face != "outer")
      throw InputError(r.where(path + ".face") + ": \"" + s.face +
                       "\" is not a face; expected \"inner\" (piston side) or \"outer\" "
                       "(finger side)");
    s.radius_mm =
        r.number(e, "radius_mm", path + ".radius_mm",
                 def ? std::optional<double>(def->radius_mm) : std::optional<double>(95.7), 0.0,
                 10000.0, true, "(0, 10000] mm");
    s.angle_deg = r.number(e, "angle_deg", path + ".angle_deg",
                           def ? std::optional<double>(def->angle_deg)
                               : std::optional<double>(default_angle_deg),
                           -360.0, 360.0, false, "[-360, 360] deg (rig angle)");
    for (const auto& o : out)
      if (o.channel == s.channel)
        throw InputError(r.where(path + ".channel") + ": channel '" + s.channel +
                         "' is listed twice in '" + key + "'");
    out.push_back(s);
  }
  return out;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in)
    throw InputError(p.string() + ": cannot open (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void require_file(const std::filesystem::path& folder, const char* name) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw InputError("measured run '" + common::printable(folder.string()) +
                     "': not a folder (it is " + common::describe_file_type(folder) +
                     "; a run is a folder with run.json, channels.csv and dtv0.csv)");
  if (!std::filesystem::exists(std::filesystem::symlink_status(folder / name, ec)))
    throw InputError((folder / name).string() + ": required file is missing (a " +
                     MeasuredRun::format_id + " run holds run.json, channels.csv, dtv0.csv)");
  common::require_regular_file(folder / name, "measured run file");
}

} // namespace

MeasuredRun::MeasuredRun(RunConditions conditions,
                         ChannelTable channels,
                         std::vector<std::array<double, 4>> dtv0_rows)
    : conditions_(std::move(conditions))
    , channels_(std::move(channels))
    , dtv0_rows_(std::move(dtv0_rows)) {
  for (const char* c : required_channels)
    if (std::string(c) != "time_s")
      common::require(channels_.has(c), cat("measured run '", conditions_.name,
                                            "': required channel '", c, "' is missing"));
  compute_disc_angle("channels");
}

MeasuredRun MeasuredRun::read(const std::filesystem::path& folder) {
  MeasuredRun run;
  require_file(folder, "run.json");
  require_file(folder, "channels.csv");
  require_file(folder, "dtv0.csv");

  // ---- run.json
  const std::string jfile = (folder / "run.json").string();
  // Strict: syntax errors and numbers beyond a double with line and column, duplicate keys and
  // absurd nesting by key path (common/json_file.h).
  const json root = common::parse_json_strict(read_text(folder / "run.json"), jfile);
  if (!root.is_object())
    throw InputError(jfile + ": expected a JSON object at the top level, got " + type_name(root));
  JsonReader r(jfile, run.warnings_, run.filled_);
  r.unknown_keys(root,
                 {"format", "name", "description", "initial_speed_rpm", "line_pressure_bar",
                  "initial_disc_temperature_C", "ambient_temperature_C", "inertia_kgm2",
                  "sample_rate_Hz", "disc_angle_at_t0_deg", "thermocouples",
                  "displacement_sensors"},
                 "");
  RunConditions& c = run.conditions_;
  c.format = r.string(root, "format", "format", std::nullopt);
  if (c.format != format_id)
    throw InputError(r.where("format") + ": \"" + c.format + "\" is not supported; expected \"" +
                     format_id + "\"");
  c.name = r.string(root, "name", "name", folder.filename().string());
  if (c.name.empty())
    c.name = folder.filename().string();
  c.description = r.string(root, "description", "description", std::string(), false);
  // The name titles the report and its figures: a label, not a text (100 000 characters made
  // the figure script fail on a raster overflow after the whole fit).
  // Characters, not bytes (a byte that is not UTF-8 counts one, as its escape shows).
  const std::size_t characters = common::utf8_length(c.name);
  if (characters > max_name_length)
    throw InputError(cat(r.where("name"), ": ", characters,
                         " characters; expected a run's label of at most ", max_name_length,
                         " (a longer text belongs in \"description\")"));
  // Name and description reach the terminal and report.md: control characters (a terminal
  // escape; a Unicode bidirectional control, which reorders what is displayed after it) and
  // bytes that are not UTF-8 are shown escaped, \xNN (common::printable), with a warning.
  for (auto [key, text] :
       {std::pair<const char*, std::string*>{"name", &c.name}, {"description", &c.description}}) {
    const std::string shown = common::printable(*text);
    if (shown != *text) {
      run.warnings_.push_back(cat(r.where(key),
                                  ": control characters or bytes that are not UTF-8, shown "
                                  "escaped (raw, a terminal escape or a bidirectional control "
                                  "such as U+202E would change what the terminal and report.md "
                                  "display): '",
                                  shown, "'"));
      *text = shown;
    }
  }
  c.initial_speed_rpm = r.number(root, "initial_speed_rpm", "initial_speed_rpm", std::nullopt, 0.0,
                                 30000.0, true, "(0, 30000] rpm");
  c.line_pressure_bar =
      r.number(root, "line_pressure_bar", "line_pressure_bar", std::nullopt, 0.0, 1000.0, true,
               "(0, 1000] bar (a negative pressure is "
               "not a brake application)");
  c.initial_disc_temperature_C =
      r.number(root, "initial_disc_temperature_C", "initial_disc_temperature_C", std::nullopt,
               -273.15, 1500.0, false, "[-273.15, 1500] C");
  c.ambient_temperature_C = r.number(root, "ambient_temperature_C", "ambient_temperature_C", 25.0,
                                     -273.15, 200.0, false, "[-273.15, 200] C");
  c.inertia_declared = root.contains("inertia_kgm2");
  c.inertia_kgm2 =
      r.number(root, "inertia_kgm2", "inertia_kgm2", 34.0, 0.0, 1e6, true, "(0, 1e6] kg m^2");
  // sample_rate_Hz is informative (time_s is the truth); if absent it is estimated from time_s
  // below rather than assumed.
  const bool rate_given = root.contains("sample_rate_Hz");
  if (rate_given)
    c.sample_rate_Hz =
        r.number(root, "sample_rate_Hz", "sample_rate_Hz", 0.0, 0.0, 1e9, true, "(0, 1e9] Hz");
  if (root.contains("disc_angle_at_t0_deg")) {
    const double a0 = r.number(root, "disc_angle_at_t0_deg", "disc_angle_at_t0_deg", 0.0, -1e9, 1e9,
                               false, "a finite angle in deg");
    if (!(a0 >= 0.0 && a0 < 360.0))
      run.warnings_.push_back(jfile + ": key 'disc_angle_at_t0_deg' = " + cat(a0) +
                              " is outside [0, 360); taken modulo 360");
    c.disc_angle_at_t0_deg = common::wrap_degrees(a0);
  }
  c.thermocouples = read_sensors(r, root, "thermocouples", 0.0);
  c.displacement_sensors = read_sensors(r, root, "displacement_sensors", 90.0);
  for (const char* key : {"thermocouples", "displacement_sensors"}) {
    const auto& list =
        std::string(key) == "thermocouples" ? c.thermocouples : c.displacement_sensors;
    for (std::size_t i = 0; i < list.size(); ++i)
      run.sensor_keys_[list[i].channel] = cat(key, "[", i, "]");
  }
  const bool thermocouples_given = root.contains("thermocouples");
  const bool displacements_given = root.contains("displacement_sensors");

  // ---- channels.csv
  const auto cpath = folder / "channels.csv";
  const common::CsvTable t = common::read_csv(cpath, common::CsvReadOptions{true, 2});
  for (const char* req : required_channels)
    (void)t.column(req); // InputError naming file and column if absent
  {
    ChannelTable ch(t.column_values("time_s"));
    for (const auto& h : t.header)
      if (h != "time_s")
        ch.add(h, t.column_values(h));
    run.channels_ = std::move(ch);
  }
  run.validate_channels(t.file, t.line_of_row);
  run.place_time_origin(t.file);
  std::vector<std::size_t> line_of_row = t.line_of_row; // of the rows kept
  run.drop_pre_trigger(t.file, line_of_row);

  if (rate_given)
    run.check_sample_rate(jfile, t.file, line_of_row);
  else {
    // Median sampling interval: robust to jitter and to gaps.
    c.sample_rate_Hz = 1.0 / common::median_spacing(run.channels_.time_s());
    run.filled_.push_back(cat("sample_rate_Hz = ", c.sample_rate_Hz,
                              " (estimated from the median interval of time_s)"));
  }
  if (!thermocouples_given)
    run.filled_.push_back("thermocouples: not in run.json; temperature channels placed at the "
                          "paper rig's positions");
  if (!displacements_given)
    run.filled_.push_back("displacement_sensors: not in run.json; displacement channels placed "
                          "at the paper rig's positions");
  run.reconcile_sensors(t.file);
  run.compute_disc_angle(t.file);
  run.check_complete_stop(t.file);
  run.check_declared_conditions(jfile, t.file);
  run.check_declared_temperature(jfile, t.file);
  run.check_stop_mechanics(jfile, t.file, line_of_row);
  run.check_encoder_angle(t.file, line_of_row);

  // ---- dtv0.csv: common::FaceRunout implements the spec's rules; the rows are kept verbatim so
  // that a run can be written back unchanged.
  const auto dpath = folder / "dtv0.csv";
  run.dtv0_ = common::FaceRunout::read_csv(dpath);
  {
    const common::CsvTable d = common::read_csv(dpath);
    const std::size_t ca = d.column("angle_deg"), cr = d.column("radius_mm"),
                      ci = d.column("inner_um"), co = d.column("outer_um");
    for (const auto& row : d.rows)
      run.dtv0_rows_.push_back({{row[ca], row[cr], row[ci], row[co]}});
  }
  run.check_dtv0_magnitude(dpath.string());
  return run;
}

void MeasuredRun::validate_channels(const std::string& file,
                                    const std::vector<std::size_t>& line_of_row) {
  const auto& time = channels_.time_s();
  const std::size_t n = time.size();
  const auto loc = [&](std::size_t k, const std::string& col) {
    return k < line_of_row.size() ? common::location(file, line_of_row[k], col)
                                  : cat(file, ": sample ", k, ", column '", col, "'");
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isnan(time[k]))
      throw InputError(loc(k, "time_s") + ": time is missing (time_s may not be empty or NaN)");
    if (k > 0 && !(time[k] > time[k - 1]))
      throw InputError(loc(k, "time_s") + ": time " + cat(time[k]) +
                       " s is not greater than the previous " + cat(time[k - 1]) +
                       " s (time_s must be strictly increasing)");
  }
  for (const char* name : {"speed_rpm", "pressure_bar"}) {
    const auto& v = channels_.values(name);
    for (std::size_t k = 0; k < n; ++k)
      if (v[k] < 0.0)
        throw InputError(loc(k, name) + ": negative value " + cat(v[k]) + " (" + name +
                         " must be >= 0)");
  }
  // Physical plausibility: a sample beyond any brake dynamometer's range is a corrupt file, and
  // it would turn every derived number (gains, noise levels) into inf or NaN. The limits are
  // generous on purpose (docs/closeloop.md, "Reader"): they reject only the impossible.
  const auto check_range = [&](const std::string& name, double lo, double hi, const char* unit) {
    const auto& v = channels_.values(name);
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isnan(v[k]) && !(v[k] >= lo && v[k] <= hi))
        throw InputError(loc(k, name) + ": value " + cat(v[k]) + " " + unit +
                         " outside the plausible range [" + cat(lo) + ", " + cat(hi) + "] " + unit +
                         " (a corrupt sample?)");
  };
  for (std::size_t k = 0; k < n; ++k)
    if (!(std::abs(time[k]) <= max_abs_time_s))
      throw InputError(loc(k, "time_s") + ": time " + cat(time[k]) + " s outside [-" +
                       cat(max_abs_time_s) + ", " + cat(max_abs_time_s) + "] s");
  check_range("speed_rpm", 0.0, 1e5, "rpm");
  check_range("pressure_bar", 0.0, 2000.0, "bar");
  check_range("torque_Nm", -1e6, 1e6, "N m");
  for (const auto& name : channels_.names()) {
    if (is_temperature_channel(name))
      check_range(name, -273.15, 3000.0, "C");
    else if (is_displacement_channel(name))
      check_range(name, -1e5, 1e5, "um");
    else if (name == "caliper_accel_ms2")
      check_range(name, -1e6, 1e6, "m/s^2");
  }
  for (const char* name : {"speed_rpm", "pressure_bar", "torque_Nm"})
    if (channels_.missing_fraction(name) == 1.0)
      throw InputError(file + ": column '" + name + "' has no valid sample (all missing)");
  if (channels_.has("angle_deg")) {
    const auto& v = channels_.values("angle_deg");
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isnan(v[k]) && !(v[k] >= 0.0 && v[k] < 360.0))
        throw InputError(loc(k, "angle_deg") + ": angle " + cat(v[k]) + " deg outside [0, 360)");
  }
  for (const auto& name : channels_.names())
    if (is_temperature_channel(name)) {
      const auto& v = channels_.values(name);
      for (std::size_t k = 0; k < n; ++k)
        if (v[k] < -273.15)
          throw InputError(loc(k, name) + ": temperature " + cat(v[k]) +
                           " C is below absolute zero");
    }
}

void MeasuredRun::check_complete_stop(const std::string& file) {
  // A record that ends while the disc still turns fast under the full line pressure is a stop
  // cut short (a truncated file, or the logger stopped): legal data, but everything after the
  // cut is missing from the comparison. A snub (pressure released before standstill) is not
  // flagged: its pressure has dropped at the end.
  const auto& t = channels_.time_s();
  const auto& speed = channels_.values("speed_rpm");
  const auto& pressure = channels_.values("pressure_bar");
  double last_speed = std::nan(""), last_pressure = std::nan("");
  for (std::size_t k = t.size();
       k-- > 0 && (std::isnan(last_speed) || std::isnan(last_pressure));) {
    if (std::isnan(last_speed) && !std::isnan(speed[k]))
      last_speed = speed[k];
    if (std::isnan(last_pressure) && !std::isnan(pressure[k]))
      last_pressure = pressure[k];
  }
  const double n0 = conditions_.initial_speed_rpm, p0 = conditions_.line_pressure_bar;
  if (last_speed > cut_stop_speed_fraction * n0 && last_pressure > 0.5 * p0)
    warnings_.push_back(cat(file, ": the record ends at t = ", t.back(), " s with the disc at ",
                            last_speed, " rpm (", 100.0 * last_speed / n0,
                            " % of initial_speed_rpm) and the brake still applied (", last_pressure,
                            " bar): the stop is incomplete (file cut short?); "
                            "only the recorded part can be compared"));
}

void MeasuredRun::check_declared_conditions(const std::string& json_file, const std::string& file) {
  // run.json's stop conditions drive the model (the line pressure P0 above all); the channels
  // show what the rig did. A declaration the data contradict, or a channel in another unit or
  // sign, would otherwise be fitted as a rig effect. Far apart: an error; beyond what a
  // transducer's gain error explains (+-15 %): a warning.
  const auto& t = channels_.time_s();
  const auto& speed = channels_.values("speed_rpm");
  const auto& pressure = channels_.values("pressure_bar");
  const auto& torque = channels_.values("torque_Nm");
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double n_start = start_speed_rpm();
  const auto compare = [&](const char* key, double declared, double measured, const char* what,
                           const char* unit, const char* hint) {
    const double r = measured / declared;
    const std::string msg =
        cat(json_file, ": ", key, " = ", declared, " ", unit, ", but ", file, " shows ", what, " ",
            measured, " ", unit, " (", r, " times the declared value)");
    if (!(r >= 2.0 / 3.0 && r <= 1.5))
      throw InputError(msg + ": check the declaration and the channel's unit (" + hint + ")");
    if (!(r >= 0.85 && r <= 1.0 / 0.85))
      warnings_.push_back(msg + ": more than a transducer's gain error explains; the model uses "
                                "the declared value");
  };
  // The encoder's revolutions against the speed channel's (its integral over the record).
  if (angle_source_ == AngleSource::encoder && disc_angle_deg_.size() == t.size()) {
    // Dropouts bridged linearly (as for the unwrapping): a channel sampled at a lower rate than
    // the table (every other row empty, a multi-rate logger's export) is a speed all the same.
    const double revs_speed =
        common::integrate_speed_deg(t, common::fill_gaps(t, speed)).back() / 360.0;
    const double revs_angle = (disc_angle_deg_.back() - disc_angle_deg_.front()) / 360.0;
    if (common::speed_contradicts_angle(revs_speed, revs_angle))
      throw InputError(cat(file, ": column 'speed_rpm' integrates to ", revs_speed,
                           " revolutions over the record, the angle_deg channel to ", revs_angle,
                           ": speed_rpm must be the disc speed in rpm (rad/s reads 9.55 times "
                           "less) and angle_deg the disc angle in degrees"));
  }
  if (std::isfinite(n_start) && conditions_.initial_speed_rpm > 0)
    compare("initial_speed_rpm", conditions_.initial_speed_rpm, n_start,
            "speed_rpm at the start (median of its first 0.1 s):", "rpm",
            "speed_rpm in rpm; a channel in rad/s reads 9.55 times less");
  // The braked part: pressure above half its 99th percentile, the disc turning.
  std::vector<double> p_valid;
  for (const double p : pressure)
    if (std::isfinite(p))
      p_valid.push_back(p);
  if (p_valid.empty())
    return;
  std::sort(p_valid.begin(), p_valid.end());
  const double p99 =
      p_valid[static_cast<std::size_t>(0.99 * static_cast<double>(p_valid.size() - 1))];
  const double n_ref = std::isfinite(n_start) ? n_start : 0.0;
  std::vector<double> p_braked;
  double torque_sum = 0;
  std::size_t torque_n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(pressure[k]) && pressure[k] >= 0.5 * p99 && std::isfinite(speed[k]) &&
        speed[k] > 0.05 * n_ref) {
      p_braked.push_back(pressure[k]);
      if (std::isfinite(torque[k])) {
        torque_sum += torque[k];
        ++torque_n;
      }
    }
  // No brake application in the pressure channel although the run declares one (all zeros: a
  // transducer not connected, a channel from another test) ran to a verdict without a word.
  if (!(p99 > 0.01 * conditions_.line_pressure_bar) && conditions_.line_pressure_bar > 0)
    throw InputError(cat(file, ": column 'pressure_bar' reads at most ", p99,
                         " bar (its 99th percentile) while ", json_file,
                         " declares line_pressure_bar = ", conditions_.line_pressure_bar,
                         " bar: the record shows no brake application; check the channel "
                         "(transducer connected, pressure_bar in bar)"));
  if (p_braked.size() < 5 || !(p99 > 0))
    return;
  if (conditions_.line_pressure_bar > 0)
    compare("line_pressure_bar", conditions_.line_pressure_bar, median(p_braked),
            "pressure_bar while braking (median):", "bar",
            "pressure_bar in bar, gauge; 1 MPa = 10 bar");
  if (torque_n >= 5 && torque_sum / static_cast<double>(torque_n) < 0)
    throw InputError(cat(file, ": column 'torque_Nm' is negative while braking (mean ",
                         torque_sum / static_cast<double>(torque_n), " N m over ", torque_n,
                         " samples with the brake applied): the brake torque is positive while "
                         "braking (measured-run format)"));
}

void MeasuredRun::check_declared_temperature(const std::string& json_file,
                                             const std::string& file) {
  // initial_disc_temperature_C is the disc's uniform (soaked) temperature at the application;
  // the thermocouples read it at the start of the record. The declaration sets the thermal
  // model's start, so a declaration the thermocouples contradict (or a channel or declaration
  // in K or F) would be fitted as a thermal effect. Compared per thermocouple: the median of its
  // first start_temperature_window_s (at least 5 samples) against the declaration. Shorter than
  // the start speed's 0.1 s: the surface heats as sqrt(t) from the application (the synth's
  // 1200 rpm stop: +18.5 K median over 0.1 s, +6.4 K over 0.01 s), the speed barely changes.
  const double declared = conditions_.initial_disc_temperature_C;
  for (const auto& tc : conditions_.thermocouples) {
    if (!channels_.has(tc.channel))
      continue;
    const double measured = start_median(tc.channel, start_temperature_window_s);
    if (!std::isfinite(measured))
      continue;
    const double d = std::abs(measured - declared);
    if (!(d > max_start_temperature_warning_K))
      continue;
    // A unit the numbers fit: the converted value within unit_fit_K.
    const double tol = start_temperature_unit_fit_K;
    std::string hint;
    if (std::abs(declared - 273.15 - measured) <= tol)
      hint = cat("initial_disc_temperature_C in kelvin? (", declared, " K = ", declared - 273.15,
                 " C)");
    else if (std::abs((declared - 32.0) / 1.8 - measured) <= tol)
      hint = cat("initial_disc_temperature_C in degrees Fahrenheit? (", declared,
                 " F = ", (declared - 32.0) / 1.8, " C)");
    else if (std::abs(measured - 273.15 - declared) <= tol)
      hint = cat("column '", tc.channel, "' in kelvin? (", measured, " K = ", measured - 273.15,
                 " C)");
    else if (std::abs((measured - 32.0) / 1.8 - declared) <= tol)
      hint = cat("column '", tc.channel, "' in degrees Fahrenheit? (", measured,
                 " F = ", (measured - 32.0) / 1.8, " C)");
    const std::string msg = cat(json_file, ": initial_disc_temperature_C = ", declared, " C, but ",
                                file, " shows column '", tc.channel, "' at ", measured,
                                " C at the start (median of its first ", start_temperature_window_s,
                                " s), ", d, " K apart");
    if (!hint.empty() || d > max_start_temperature_error_K)
      throw InputError(msg +
                       ": the thermocouples read the soaked disc at the brake "
                       "application; check the declaration and the channel's unit (" +
                       (hint.empty() ? std::string("both in C") : hint) + ")");
    warnings_.push_back(cat(msg,
                            ": more than the surface's heating in that time and a soak's "
                            "spread explain (",
                            max_start_temperature_warning_K,
                            " K); the thermal model starts from the declared value"));
  }
}

void MeasuredRun::check_dtv0_magnitude(const std::string& file) {
  // The judder model is excited by the thickness variation DTV0 = inner + outer minus its mean
  // (common::FaceRunout::dtv_um, sampled at 0.05 deg as judder's excitation samples it). A file
  // without one (all zeros, a pure axial run-out inner = -outer) excites nothing; a run-out
  // below max_implausible_runout_um everywhere is below what a dial gauge or a displacement
  // sensor reads on a machined disc (tens of um of run-out, DTV of a few um): mm in the *_um
  // columns? Both legal (close-loop fits the run all the same): warnings.
  double peak_dtv = 0, max_runout = 0, max_pp = 0;
  for (const auto& row : dtv0_rows_)
    max_runout = std::max({max_runout, std::abs(row[2]), std::abs(row[3])});
  const auto radii = dtv0_.radii_mm();
  for (const double r : radii) {
    const auto [lo, hi] = dtv0_.dtv_range_um(r);
    peak_dtv = std::max({peak_dtv, -lo, hi});
    max_pp = std::max(max_pp, hi - lo);
  }
  // 1e-9 um: the rounding of the circumferential mean, not a measurable thickness.
  if (peak_dtv < 1e-9) {
    warnings_.push_back(cat(
        file,
        ": zero DTV0: the thickness inner_um + outer_um is the same at every angle of each "
        "of its ",
        radii.size(), " radii (",
        max_runout == 0 ? std::string("every value 0")
                        : cat("largest run-out ", max_runout, " um, inner = -outer"),
        "): nothing excites the judder in the model (its pressure and torque have no DTV-driven "
        "orders); a placeholder file?"));
    return;
  }
  // A thickness variation of a millimetre is no brake disc's (a disc is reworked at ~15-20 um,
  // judder studies use up to ~100 um): nm in the *_um columns, or a scaled file. The model
  // would be far outside its validity (pad lift-off; 10 mm gave simulated pressures from -0.3
  // to 200 bar at 45 bar without a word): an error.
  common::require_plausible_dtv0(max_pp, file, " (inner_um + outer_um over the angles of a ring)",
                                 "inner_um and outer_um must be in um (nm? a scaled file?)");
  if (max_runout < max_implausible_runout_um)
    warnings_.push_back(cat(file, ": the largest run-out is ", max_runout, " um (DTV0 peak ",
                            peak_dtv,
                            " um): below any measurement of a machined disc (run-out of tens "
                            "of um); inner_um and outer_um must be in um: millimetres? (x 1000: ",
                            1000 * max_runout, " um)"));
}

double MeasuredRun::start_median(const std::string& channel, double window_s) const {
  const auto& t = channels_.time_s();
  const auto& v = channels_.values(channel);
  std::vector<double> start;
  for (std::size_t k = 0; k < t.size() && (t[k] < t.front() + window_s || start.size() < 5); ++k)
    if (std::isfinite(v[k]))
      start.push_back(v[k]);
  if (start.empty())
    return std::nan("");
  std::nth_element(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(start.size() / 2),
                   start.end());
  return start[start.size() / 2];
}

double MeasuredRun::start_speed_rpm() const {
  const auto& t = channels_.time_s();
  const auto& speed = channels_.values("speed_rpm");
  std::vector<double> start;
  for (std::size_t k = 0; k < t.size() && (t[k] < t.front() + 0.1 || start.size() < 5); ++k)
    if (std::isfinite(speed[k]))
      start.push_back(speed[k]);
  if (start.empty())
    return std::nan("");
  std::nth_element(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(start.size() / 2),
                   start.end());
  return start[start.size() / 2];
}

namespace {
// The speed integral I (integrate_speed_deg of rpm over t) at time tq: interpolated inside the
// record, extrapolated linearly with the end speeds outside it.
double speed_integral_at(const std::vector<double>& t,
                         const std::vector<double>& rpm,
                         const std::vector<double>& I,
                         double tq) {
  if (tq <= t.front())
    return -6.0 * rpm.front() * (t.front() - tq);
  if (tq >= t.back())
    return I.back() + 6.0 * rpm.back() * (tq - t.back());
  return interpolate_linear(t, I, tq);
}

// A hint at the unit of time_s when a ratio of time spans (found / expected) is that of a
// common wrong unit.
std::string time_unit_hint(double ratio) {
  if (ratio >= 300 && ratio <= 3000)
    return "; time_s must be in seconds: milliseconds?";
  if (ratio >= 3e5 && ratio <= 3e6)
    return "; time_s must be in seconds: microseconds?";
  if (ratio >= 1.0 / 180 && ratio <= 1.0 / 20)
    return "; time_s must be in seconds: minutes?";
  return "";
}
} // namespace

void MeasuredRun::place_time_origin(const std::string& file) {
  // The format fixes no time origin ("time_s is strictly increasing"); the models start the stop
  // at t = 0 with initial_speed_rpm, and the reader compares that declaration with the record's
  // first 0.1 s. A record whose clock did not start at the brake application (a logger's
  // absolute time) is legal: its times are taken from its first sample, with a warning. Small
  // offsets (a first sample just after the application) and records holding t = 0 (a
  // pre-trigger part at negative times) are kept as they are.
  auto& t = channels_.time_s();
  const double t0 = t.front();
  if (t0 <= max_start_time_s && t.back() >= 0.0)
    return;
  for (auto& x : t)
    x -= t0;
  warnings_.push_back(cat(file, ": column 'time_s' starts at ", t0,
                          " s, not at the brake "
                          "application (t = 0, within ",
                          max_start_time_s,
                          " s): the times are taken relative to the first sample (time_s - ", t0,
                          " s), the stop beginning there",
                          conditions_.disc_angle_at_t0_deg ? " (and disc_angle_at_t0_deg is the "
                                                             "angle at that sample)"
                                                           : ""));
}

void MeasuredRun::drop_pre_trigger(const std::string& file, std::vector<std::size_t>& line_of_row) {
  // A logger triggered before the brake is applied records the disc turning without pressure
  // first. The models apply the line pressure at t = 0, so that part would be fitted as a stop
  // that does not slow down: it is left out, and the times (and a declared a(0)) are taken
  // from the application. A pressure's rise shorter than max_start_time_s stays as it is.
  auto& t = channels_.time_s();
  const auto& pressure = channels_.values("pressure_bar");
  std::vector<double> p_valid;
  for (const double p : pressure)
    if (std::isfinite(p))
      p_valid.push_back(p);
  if (p_valid.size() < 2)
    return;
  std::sort(p_valid.begin(), p_valid.end());
  const double p99 =
      p_valid[static_cast<std::size_t>(0.99 * static_cast<double>(p_valid.size() - 1))];
  if (!(p99 > 0))
    return;
  const double threshold = application_pressure_fraction * p99;
  std::size_t k_app = 0;
  while (k_app < t.size() && !(pressure[k_app] >= threshold))
    ++k_app;
  if (k_app == t.size() || !(t[k_app] - t.front() > max_start_time_s))
    return;
  const double t_app = t[k_app];
  const std::vector<double> rpm = common::fill_gaps(t, channels_.values("speed_rpm"));
  const std::size_t line_app = k_app < line_of_row.size() ? line_of_row[k_app] : k_app;
  {
    // In a pre-trigger part the brake is released: the disc turns at its speed (driven, or
    // coasting on the rig's drag and windage, a few per cent of a brake torque). A disc that
    // loses more than pre_trigger_max_speed_loss of its speed there with more than
    // pre_trigger_max_impulse_share of the record's torque impulse is braked: the pressure
    // channel rises late (delayed, shifted, another test's), not the logger early. Before:
    // the part was left out and the start speed, read after it, blamed on a unit ("rad/s?").
    const std::vector<double> impulse =
        common::cumulative_trapezoid(t, common::fill_gaps(t, channels_.values("torque_Nm")));
    const double before = impulse[k_app], total = impulse.back();
    const double n_first = start_speed_rpm();
    if (n_first > 0 && rpm[k_app] < (1.0 - pre_trigger_max_speed_loss) * n_first && total > 0 &&
        before > pre_trigger_max_impulse_share * total)
      throw InputError(
          cat(file, ", column 'pressure_bar': it first reaches ",
              application_pressure_fraction * 100, " % of its 99th percentile (", p99,
              " bar) at time_s = ", t_app, " s (line ", line_app, "), ", t_app - t.front(),
              " s after the first sample, but before that the disc already "
              "slows from ",
              n_first, " to ", rpm[k_app], " rpm under a brake torque (mean ",
              before / (t_app - t.front()), " N m, ", 100.0 * before / total,
              " % of the record's torque impulse): the brake acts before the pressure channel "
              "shows it (a pre-trigger part has the brake released); check pressure_bar (a channel "
              "delayed, shifted or from another test?)"));
  }
  double advance_deg = 0;
  if (conditions_.disc_angle_at_t0_deg) {
    // a(0) was declared at time_s = 0 of the record as read: carried to the application.
    const std::vector<double> I = common::integrate_speed_deg(t, rpm);
    advance_deg = I[k_app] - speed_integral_at(t, rpm, I, 0.0);
    conditions_.disc_angle_at_t0_deg =
        common::wrap_degrees(*conditions_.disc_angle_at_t0_deg + advance_deg);
  }
  warnings_.push_back(
      cat(file, ": the brake is applied at time_s = ", t_app, " s (line ", line_app,
          ": pressure_bar first reaches ", application_pressure_fraction * 100,
          " % of its 99th percentile ", p99, " bar, at ", rpm[k_app], " rpm), ", t_app - t.front(),
          " s after the first sample: the ", k_app,
          " samples before it (a pre-trigger part) are left out and the times taken from the "
          "application (time_s - ",
          t_app, " s)",
          conditions_.disc_angle_at_t0_deg
              ? cat(", disc_angle_at_t0_deg carried to it (", advance_deg,
                    " deg later: ", *conditions_.disc_angle_at_t0_deg, " deg)")
              : std::string()));
  channels_.drop_front(k_app);
  for (auto& x : t)
    x -= t_app;
  line_of_row.erase(line_of_row.begin(), line_of_row.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                                   k_app, line_of_row.size())));
}

void MeasuredRun::check_sample_rate(const std::string& json_file,
                                    const std::string& file,
                                    const std::vector<std::size_t>& line_of_row) {
  // sample_rate_Hz is a declaration, time_s the truth; close-loop uses the rate (its fast
  // model's output rate; the samples per revolution it requires, at the lower of the two), so
  // the two should agree. The median interval is robust to jitter and to gaps (dropped rows). A
  // factor that is a unit's (time_s in ms, us or min) is an error; any other disagreement beyond
  // +-15 % a warning.
  const auto& t = channels_.time_s();
  const double found = common::median_spacing(t), declared = 1.0 / conditions_.sample_rate_Hz;
  {
    // Rows missing from the table (a logger's buffer overrun, rows deleted): a time step of
    // more than 10 median intervals. Legal (the comparison bridges it) but said, with where.
    std::size_t widest = 0;
    for (std::size_t k = 1; k < t.size(); ++k)
      if (t[k] - t[k - 1] > t[widest + 1] - t[widest])
        widest = k - 1;
    const double gap = t.size() > 1 ? t[widest + 1] - t[widest] : 0.0;
    if (gap > 10 * found) {
      const auto line = [&](std::size_t k) { return k < line_of_row.size() ? line_of_row[k] : 0; };
      warnings_.push_back(cat(file, ", column 'time_s': a gap of ", gap, " s between line ",
                              line(widest), " (t = ", t[widest], " s) and line ", line(widest + 1),
                              " (t = ", t[widest + 1], " s), about ", std::round(gap / found) - 1,
                              " samples missing at the record's ", found,
                              " s interval: rows lost from the table; the comparison bridges "
                              "the gap linearly"));
    }
  }
  const double r = found / declared;
  if (r >= 0.85 && r <= 1.0 / 0.85)
    return;
  const std::string msg =
      cat(file, ", column 'time_s': the samples are ", found, " s apart (the median interval; ",
          t.size(), " samples from line ", line_of_row.empty() ? 0 : line_of_row.front(), " over ",
          t.back() - t.front(), " s), but ", json_file,
          " declares sample_rate_Hz = ", conditions_.sample_rate_Hz, " Hz, an interval of ",
          declared, " s (", r, " times that)");
  const std::string hint = time_unit_hint(r);
  if (!hint.empty())
    throw InputError(msg + hint);
  warnings_.push_back(msg + ": more than sampling jitter explains (close-loop requires its "
                            "samples per revolution at the lower of the two rates)");
}

void MeasuredRun::check_stop_mechanics(const std::string& json_file,
                                       const std::string& file,
                                       const std::vector<std::size_t>& line_of_row) {
  // The time axis against the mechanics of the stop, whatever sample_rate_Hz says: on a
  // dynamometer the brake torque decelerates the disc, so its impulse over the stop equals the
  // angular momentum lost, I (omega_0 - omega_end). Checked on a record that reaches
  // standstill (a drag or a cut stop has no end to measure) with the torque positive (its sign
  // has its own check). time_s in ms makes the impulse 1000 times too large.
  const auto& t = channels_.time_s();
  const auto& speed = channels_.values("speed_rpm");
  const double n0 = start_speed_rpm();
  if (!(n0 > 0))
    return;
  std::size_t k_end = t.size();
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(speed[k]) && speed[k] <= cut_stop_speed_fraction * n0) {
      k_end = k;
      break;
    }
  if (k_end == t.size() || k_end < 2)
    return;
  const double impulse =
      common::cumulative_trapezoid(t, common::fill_gaps(t, channels_.values("torque_Nm")))[k_end];
  const double I = conditions_.inertia_kgm2;
  const double momentum = I * (n0 - speed[k_end]) * 2.0 * M_PI / 60.0;
  // The disc stops but the torque channel holds no braking impulse (all zeros: a transducer
  // not connected): nothing stops the disc in the record, which ran to a verdict unnoticed.
  if (momentum > 0 && !(impulse > 0.01 * momentum))
    throw InputError(cat(file, ", column 'torque_Nm': the disc slows from ", n0, " rpm to ",
                         speed[k_end], " rpm in ", t[k_end] - t.front(),
                         " s, but the torque's impulse over that time is ", impulse,
                         " N m s, against the ", momentum, " N m s of angular momentum lost (",
                         "inertia_kgm2 = ", I,
                         " kg m^2): the record shows no brake torque; check the channel "
                         "(transducer connected, torque_Nm in N m)"));
  if (!(impulse > 0 && momentum > 0))
    return;
  const double r = impulse / momentum;
  const double duration = t[k_end] - t.front();
  implied_inertia_ = ImpliedInertia{r * I, n0, speed[k_end], duration};
  if (r >= 1.0 / max_momentum_ratio && r <= max_momentum_ratio) {
    // A declared inertia is the model's (not calibrated): one the brake torque contradicts by
    // more than the rig's drag and the transducer explain is fitted as a rig effect (a 5 times
    // too large inertia_kgm2 ran to "not explained: speed_balance_Nm trend" without a word).
    if (conditions_.inertia_declared &&
        !(r >= 1.0 / inertia_warning_ratio && r <= inertia_warning_ratio))
      warnings_.push_back(cat(
          json_file, ": inertia_kgm2 = ", I, " kg m^2, but ", file,
          " shows a brake torque whose impulse from ", n0, " to ", speed[k_end], " rpm (", impulse,
          " N m s in ", duration, " s) implies a rotating inertia of ", r * I,
          " kg m^2 (impulse / angular speed lost; ", r,
          " times the declared value): more than the rig's drag and windage (a few per cent) and "
          "a torque transducer's tolerance explain; the model uses the declared value (check "
          "inertia_kgm2 against the rig's flywheels and torque_Nm's calibration)"));
    return;
  }
  const double mean_torque = impulse / duration;
  const std::string hint = time_unit_hint(r);
  throw InputError(cat(
      file, ", column 'time_s': the disc slows from ", n0, " rpm to ", speed[k_end], " rpm in ",
      duration, " s (to line ", k_end < line_of_row.size() ? line_of_row[k_end] : 0,
      "), but its brake torque (mean ", mean_torque, " N m) stops inertia_kgm2 = ", I, " kg m^2",
      conditions_.inertia_declared
          ? ""
          : " (the paper-rig default: " + json_file + " does not declare it)",
      " from that speed in ", momentum / mean_torque, " s: the torque's impulse is ", r,
      " times the angular momentum lost (expected about 1, within a factor ", max_momentum_ratio,
      ")",
      hint.empty() ? "; check the units of time_s (s), speed_rpm (rpm), torque_Nm (N m) and "
                     "inertia_kgm2 (kg m^2)"
                   : hint));
}

void MeasuredRun::check_encoder_angle(const std::string& file,
                                      const std::vector<std::size_t>& line_of_row) {
  // The angle_deg channel is the disc angle at the pad centre line: wrapped to [0, 360) and
  // increasing while the disc turns (Angles, measured-run format), at the speed speed_rpm says.
  // The unwrapping (compute_disc_angle) takes between two valid samples the whole turns that
  // bring the encoder's advance closest to the speed's; what it cannot make right are samples
  // that contradict the speed within one interval, or an angle running backwards.
  if (angle_source_ != AngleSource::encoder)
    return;
  const auto& t = channels_.time_s();
  const auto& a = channels_.values("angle_deg");
  const auto& u = disc_angle_deg_;
  const std::vector<double> I =
      common::integrate_speed_deg(t, common::fill_gaps(t, channels_.values("speed_rpm")));
  const auto line = [&](std::size_t k) { return k < line_of_row.size() ? line_of_row[k] : k; };
  const auto loc = [&](std::size_t k) { return common::location(file, line(k), "angle_deg"); };
  std::size_t prev = t.size(), top = t.size(); // the previous valid sample, the highest so far
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (std::isnan(a[k]))
      continue;
    if (prev < t.size()) {
      const double du = u[k] - u[prev], dI = I[k] - I[prev];
      if (dI <= 180.0 && std::abs(du - dI) > max_encoder_disagreement_deg)
        throw InputError(
            cat(loc(k), ": angle ", a[k], " deg after ", a[prev], " deg at line ", line(prev),
                ": the disc turned ", du, " deg (modulo 360) in ", t[k] - t[prev],
                " s where speed_rpm predicts ", dI,
                " deg: angle_deg must be the disc angle in [0, 360), advancing with the speed "
                "(a corrupt sample? a missing one is written empty or nan)"));
      if (u[k] < u[top] - max_encoder_step_back_deg)
        throw InputError(cat(
            loc(k), ": angle ", a[k], " deg: the disc angle has gone back ", u[top] - u[k],
            " deg since line ", line(top), " (", a[top], " deg) while speed_rpm shows it turning ",
            I[k] - I[top],
            " deg forward: angle_deg must increase with time while the disc turns (measured-run "
            "format, Angles; an encoder counting the other way reads 360 - a)"));
    }
    if (top == t.size() || u[k] > u[top])
      top = k;
    prev = k;
  }
}

void MeasuredRun::reconcile_sensors(const std::string& file) {
  // Sensors named in run.json but absent from channels.csv: warning, sensor ignored (spec).
  for (auto* list : {&conditions_.thermocouples, &conditions_.displacement_sensors}) {
    std::vector<SensorPosition> kept;
    for (const auto& s : *list) {
      if (channels_.has(s.channel))
        kept.push_back(s);
      else
        warnings_.push_back("run.json names channel '" + s.channel + "', which is missing from " +
                            file + ": sensor ignored");
    }
    *list = std::move(kept);
  }
  // Columns run.json does not describe.
  const auto declared = [&](const std::string& c) {
    for (const auto* list : {&conditions_.thermocouples, &conditions_.displacement_sensors})
      for (const auto& s : *list)
        if (s.channel == c)
          return true;
    return false;
  };
  for (const auto& name : channels_.names()) {
    if (name == "speed_rpm" || name == "pressure_bar" || name == "torque_Nm" ||
        name == "angle_deg" || name == "caliper_accel_ms2" || declared(name))
      continue;
    const bool temp = is_temperature_channel(name), disp = is_displacement_channel(name);
    if (temp || disp) {
      if (const auto def = default_sensor_position(name)) {
        (temp ? conditions_.thermocouples : conditions_.displacement_sensors).push_back(*def);
        filled_.push_back(cat(name, ": not described in run.json; placed at the paper rig's ",
                              def->face, " face, radius ", def->radius_mm, " mm, rig angle ",
                              def->angle_deg, " deg"));
      } else {
        warnings_.push_back(file + ": column '" + name +
                            "' is not described in run.json and has no known position: kept as "
                            "a channel, not used as a sensor");
      }
      continue;
    }
    warnings_.push_back(file + ": column '" + name +
                        "' is not a channel of the format: kept, not interpreted");
  }
  for (const auto& name : channels_.names()) {
    const double missing = channels_.missing_fraction(name);
    if (missing == 1.0)
      warnings_.push_back(file + ": column '" + name + "' has no valid sample (all missing)");
    else if (missing > max_missing_fraction_quiet &&
             (name == "speed_rpm" || name == "pressure_bar" || name == "torque_Nm" ||
              name == "angle_deg"))
      warnings_.push_back(cat(file, ": column '", name, "' has ", 100.0 * missing,
                              " % of its samples missing: more than dropouts take (a channel "
                              "logged at a lower rate than the table?); bridged linearly between "
                              "its valid samples"));
  }
}

void MeasuredRun::compute_disc_angle(const std::string& file) {
  const auto& t = channels_.time_s();
  const std::size_t n = t.size();
  if (n == 0)
    return;
  const std::vector<double> rpm = common::fill_gaps(t, channels_.values("speed_rpm"));
  const std::vector<double> I = common::integrate_speed_deg(t, rpm);
  disc_angle_deg_.assign(n, 0.0);

  std::vector<std::size_t> valid;
  if (channels_.has("angle_deg")) {
    const auto& a = channels_.values("angle_deg");
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isnan(a[k]))
        valid.push_back(k);
    if (valid.size() < 2) {
      warnings_.push_back(file + ": column 'angle_deg' has fewer than 2 valid samples: not used");
      valid.clear();
    }
  }
  if (!valid.empty()) {
    // Unwrapped with the speed integral as the guide (common/disc_kinematics.h: right at any
    // sample rate while the speed is known to better than half a turn per interval).
    std::vector<double> u = common::unwrap_encoder_angle(t, channels_.values("angle_deg"), I);
    disc_angle_deg_ = std::move(u);
    angle_source_ = AngleSource::encoder;
    return;
  }
  // a(t) = a(0) + int_0^t 6 n dt; a(0) is at time_s = 0 (I interpolated there, extrapolated
  // linearly with the end speeds if the record does not contain t = 0).
  const double I0 = speed_integral_at(t, rpm, I, 0.0);
  const double a0 = conditions_.disc_angle_at_t0_deg.value_or(0.0);
  for (std::size_t k = 0; k < n; ++k)
    disc_angle_deg_[k] = a0 + I[k] - I0;
  angle_source_ =
      conditions_.disc_angle_at_t0_deg ? AngleSource::initial_angle : AngleSource::unknown;
  if (angle_source_ == AngleSource::unknown)
    warnings_.push_back(file + ": no 'angle_deg' channel and no 'disc_angle_at_t0_deg' in "
                               "run.json: the phase between dtv0.csv and the time series is "
                               "unknown and must be estimated");
}

std::string MeasuredRun::sensor_key(const std::string& channel) const {
  const auto it = sensor_keys_.find(channel);
  return it == sensor_keys_.end() ? std::string() : it->second;
}

std::vector<double> MeasuredRun::disc_angle_seen_by(double rig_angle_deg) const {
  std::vector<double> out = disc_angle_deg_;
  for (auto& a : out)
    a -= rig_angle_deg;
  return out;
}

std::vector<std::string> MeasuredRun::missing_information() const {
  std::vector<std::string> m;
  if (conditions_.thermocouples.empty())
    m.push_back("no thermocouple channels: disc temperatures cannot be compared");
  if (conditions_.displacement_sensors.empty())
    m.push_back("no displacement sensor channels: face displacements (thermal growth, DTV_T) "
                "cannot be compared");
  if (!channels_.has("caliper_accel_ms2"))
    m.push_back("no caliper_accel_ms2 channel: caliper vibration cannot be compared");
  if (angle_source_ == AngleSource::initial_angle)
    m.push_back("no angle_deg channel: a(t) from disc_angle_at_t0_deg and the integral of "
                "speed_rpm");
  if (angle_source_ == AngleSource::unknown)
    m.push_back("phase unknown: no angle_deg channel and no disc_angle_at_t0_deg; the phase "
                "between dtv0.csv and the time series must be estimated");
  for (const auto& name : channels_.names())
    if (channels_.missing_fraction(name) > 0)
      m.push_back(cat(name, ": ", 100.0 * channels_.missing_fraction(name),
                      " % of the samples missing (dropouts)"));
  return m;
}

void MeasuredRun::write(const std::filesystem::path& folder, int digits) const {
  std::filesystem::create_directories(folder);
  const RunConditions& c = conditions_;
  json j;
  j["format"] = format_id;
  j["name"] = c.name;
  j["description"] = c.description;
  j["initial_speed_rpm"] = c.initial_speed_rpm;
  j["line_pressure_bar"] = c.line_pressure_bar;
  j["initial_disc_temperature_C"] = c.initial_disc_temperature_C;
  j["ambient_temperature_C"] = c.ambient_temperature_C;
  if (c.inertia_declared)
    j["inertia_kgm2"] = c.inertia_kgm2;
  j["sample_rate_Hz"] = c.sample_rate_Hz;
  if (c.disc_angle_at_t0_deg)
    j["disc_angle_at_t0_deg"] = *c.disc_angle_at_t0_deg;
  const auto sensors = [](const std::vector<SensorPosition>& list) {
    json a = json::array();
    for (const auto& s : list)
      a.push_back({{"channel", s.channel},
                   {"face", s.face},
                   {"radius_mm", s.radius_mm},
                   {"angle_deg", s.angle_deg}});
    return a;
  };
  j["thermocouples"] = sensors(c.thermocouples);
  j["displacement_sensors"] = sensors(c.displacement_sensors);
  common::write_file_atomically(folder / "run.json", [&](std::ostream& os) {
    os << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  });

  // channels.csv: the required columns first, then the rest in table order.
  std::vector<std::string> header = {"time_s"};
  for (std::size_t i = 1; i < required_channels.size(); ++i)
    header.push_back(required_channels[i]);
  for (const auto& name : channels_.names())
    if (std::find(header.begin(), header.end(), name) == header.end())
      header.push_back(name);
  std::vector<std::vector<double>> rows(channels_.n_samples(), std::vector<double>(header.size()));
  for (std::size_t j2 = 0; j2 < header.size(); ++j2) {
    const auto& v = j2 == 0 ? channels_.time_s() : channels_.values(header[j2]);
    for (std::size_t k = 0; k < v.size(); ++k)
      rows[k][j2] = v[k];
  }
  // The spec's channels.csv: the header is the first line, no comment (so it loads with
  // pandas.read_csv and numpy.genfromtxt as it is; run.json carries the metadata).
  common::write_csv_table_only(folder / "channels.csv", header, rows, digits);

  std::vector<std::vector<double>> drows;
  for (const auto& r : dtv0_rows_)
    drows.push_back({r[0], r[1], r[2], r[3]});
  common::write_csv_table_only(folder / "dtv0.csv",
                               {"angle_deg", "radius_mm", "inner_um", "outer_um"}, drows, 9);
}

} // namespace closeloop
