#include "common/thermal_dtv_table.h"

#include "common/csv_table.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>

namespace common {

namespace {
constexpr const char* format_tag = "brake-judder-dtvT/1";
}

ThermalDtvTable::ThermalDtvTable(double radius_mm,
                                 std::vector<double> times_s,
                                 std::vector<double> angles_deg,
                                 std::vector<std::vector<double>> values_um,
                                 const std::string& what)
    : radius_mm_(radius_mm)
    , times_s_(std::move(times_s))
    , angles_deg_(std::move(angles_deg))
    , values_um_(std::move(values_um)) {
  require(std::isfinite(radius_mm_) && radius_mm_ > 0,
          what + ": radius_mm = " + cat(radius_mm_) + " must be > 0");
  require(angles_deg_.size() >= 9, what + ": " + std::to_string(angles_deg_.size()) +
                                       " angle columns, at least 9 expected (8 + closing point)");
  require(!times_s_.empty(), what + ": no time rows");
  require(angles_deg_.front() >= 0 && angles_deg_.front() < 360,
          what + ": first angle " + cat(angles_deg_.front()) + " outside [0, 360)");
  for (std::size_t j = 1; j < angles_deg_.size(); ++j)
    require(angles_deg_[j] > angles_deg_[j - 1],
            what + ": angles not strictly increasing at column " + std::to_string(j + 1) + " (" +
                cat(angles_deg_[j - 1]) + " then " + cat(angles_deg_[j]) + ")");
  require(std::abs(angles_deg_.back() - angles_deg_.front() - 360.0) < 1e-6,
          what + ": last angle " + cat(angles_deg_.back()) +
              " must close the circle (first angle + 360)");
  require(values_um_.size() == times_s_.size(), what + ": " + std::to_string(values_um_.size()) +
                                                    " value rows for " +
                                                    std::to_string(times_s_.size()) + " times");
  for (std::size_t i = 0; i < times_s_.size(); ++i) {
    require(std::isfinite(times_s_[i]) && times_s_[i] >= 0, what + ": time " + cat(times_s_[i]) +
                                                                " at row " + std::to_string(i + 1) +
                                                                " must be >= 0");
    if (i > 0)
      require(times_s_[i] > times_s_[i - 1],
              what + ": times not strictly increasing at row " + std::to_string(i + 1) + " (" +
                  cat(times_s_[i - 1]) + " then " + cat(times_s_[i]) + " s)");
    require(values_um_[i].size() == angles_deg_.size(),
            what + ": row " + std::to_string(i + 1) + " has " +
                std::to_string(values_um_[i].size()) + " values, expected " +
                std::to_string(angles_deg_.size()));
    for (double v : values_um_[i])
      require(std::isfinite(v) && std::abs(v) < 1e5, what + ": row " + std::to_string(i + 1) +
                                                         " has a non-finite or absurd value " +
                                                         cat(v) + " um");
    const double a = values_um_[i].front(), b = values_um_[i].back();
    require(std::abs(a - b) <= 1e-6 * (1.0 + std::abs(a)),
            what + ": row " + std::to_string(i + 1) + ": closing value " + cat(b) +
                " um differs from the first " + cat(a) + " um (the 360 deg column repeats 0 deg)");
  }
}

std::string ThermalDtvTable::angle_column_name(double angle_deg) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "phi_%07.3fdeg", angle_deg);
  std::string s = buf;
  std::replace(s.begin(), s.end(), '.', 'p');
  return s;
}

namespace {
// "phi_006p500deg" -> 6.5; a bare number ("6.5", the older layout) is accepted too.
bool parse_angle_column(const std::string& name, double& angle) {
  std::string text = name;
  if (text.size() > 7 && text.rfind("phi_", 0) == 0 && text.substr(text.size() - 3) == "deg") {
    text = text.substr(4, text.size() - 7);
    const auto p = text.find('p');
    if (p == std::string::npos || text.find('p', p + 1) != std::string::npos)
      return false;
    text[p] = '.';
    if (text.find_first_not_of("0123456789.") != std::string::npos)
      return false;
  }
  char* end = nullptr;
  angle = std::strtod(text.c_str(), &end);
  return end != text.c_str() && end == text.c_str() + text.size() && std::isfinite(angle);
}

double finite_number(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(what + " must be a finite number (found " + v.dump() + ")");
  return v.get<double>();
}
} // namespace

ThermalDtvTable ThermalDtvTable::read(const std::filesystem::path& file) {
  const CsvTable t = read_csv(file);
  bool format_ok = false;
  double radius = std::nan("");
  std::vector<double> exact_angles;
  const std::string side = csv_sidecar_path(file).string();
  if (!t.meta.is_null()) {
    // The sidecar (written since the table's header became its first line).
    const auto& m = t.meta;
    if (!m.contains("table_format") || m["table_format"] != format_tag)
      throw InputError(side + ": \"table_format\" must be \"" + format_tag + "\"" +
                       (m.contains("table_format") ? " (found " + m["table_format"].dump() + ")"
                                                   : " (missing)"));
    format_ok = true;
    const auto& props = m.contains("properties") ? m["properties"] : nlohmann::json::object();
    if (!props.contains("radius_mm"))
      throw InputError(side + ": properties.radius_mm (the radius of the table [mm]) is missing");
    radius = finite_number(props["radius_mm"], side + ": properties.radius_mm");
    if (props.contains("angles_deg")) {
      const auto& a = props["angles_deg"];
      if (!a.is_array() || a.size() + 1 != t.header.size())
        throw InputError(side + ": properties.angles_deg must be an array of " +
                         std::to_string(t.header.size() - 1) + " angles (one per angle column of " +
                         file.string() + ")");
      for (std::size_t k = 0; k < a.size(); ++k)
        exact_angles.push_back(
            finite_number(a[k], side + ": properties.angles_deg[" + std::to_string(k) + "]"));
    }
  } else {
    // The older layout: "# key = value" comment lines above the header.
    for (const auto& c : t.comments) {
      const auto eq = c.find('=');
      if (eq == std::string::npos)
        continue;
      const auto key = trim(c.substr(0, eq));
      const auto val = trim(c.substr(eq + 1));
      if (key == "format") {
        if (val != format_tag)
          throw InputError(file.string() + ": format '" + val + "', expected '" + format_tag + "'");
        format_ok = true;
      } else if (key == "radius_mm") {
        char* end = nullptr;
        radius = std::strtod(val.c_str(), &end);
        if (end == val.c_str() || end != val.c_str() + val.size() || !std::isfinite(radius))
          throw InputError(file.string() + ": radius_mm '" + printable(val) +
                           "' is not a finite number");
      }
    }
    require(format_ok || !t.comments.empty(),
            file.string() + ": no metadata: the sidecar " + side +
                " (format, radius_mm; written beside the table by brake-judder thermal) is "
                "missing, and the file has no '# format = " +
                format_tag + "' comment lines of the older layout either");
    require(format_ok, file.string() + ": missing comment line '# format = " + format_tag + "'");
    require(std::isfinite(radius),
            file.string() + ": missing comment line '# radius_mm = <value>'");
  }
  require(!t.header.empty() && t.header.front() == "time_s",
          file.string() + ": first column must be 'time_s'");
  std::vector<double> angles;
  for (std::size_t j = 1; j < t.header.size(); ++j) {
    double a = 0;
    if (!parse_angle_column(t.header[j], a))
      throw InputError(file.string() + ": header column " + std::to_string(j + 1) + " '" +
                       printable(t.header[j]) +
                       "' is not a disc angle (phi_<deg>p<decimals>deg, e.g. phi_006p500deg)");
    if (!exact_angles.empty()) {
      const double e = exact_angles[j - 1];
      if (std::abs(e - a) > 5.001e-4)
        throw InputError(file.string() + ": header column " + std::to_string(j + 1) + " '" +
                         t.header[j] + "' disagrees with properties.angles_deg[" +
                         std::to_string(j - 1) + "] = " + cat(e) + " of " + side);
      a = e;
    }
    angles.push_back(a);
  }
  std::vector<double> times;
  std::vector<std::vector<double>> values;
  for (const auto& row : t.rows) {
    times.push_back(row.front());
    values.emplace_back(row.begin() + 1, row.end());
  }
  return ThermalDtvTable(radius, std::move(times), std::move(angles), std::move(values),
                         file.string());
}

void ThermalDtvTable::write(const std::filesystem::path& file, const CsvMetadata& extra) const {
  std::vector<std::string> header = {"time_s"};
  for (double a : angles_deg_)
    header.push_back(angle_column_name(a));
  std::vector<std::vector<double>> rows(times_s_.size());
  for (std::size_t i = 0; i < times_s_.size(); ++i) {
    rows[i].reserve(header.size());
    rows[i].push_back(times_s_[i]);
    rows[i].insert(rows[i].end(), values_um_[i].begin(), values_um_[i].end());
  }
  CsvMetadata m;
  m.table_format = format_tag;
  m.description = {"thermal change of the disc thickness at radius_mm [um]: inner-face plus "
                   "outer-face axial displacement away from the mid-plane",
                   "rows: time [s]; columns: disc-frame angle phi [deg] (phi_006p500deg = 6.5 "
                   "deg; exact values in properties.angles_deg), the last column closes the "
                   "circle (first angle + 360, same values)"};
  m.description.insert(m.description.end(), extra.description.begin(), extra.description.end());
  m.properties = extra.properties.is_object() ? extra.properties : nlohmann::json::object();
  m.properties["radius_mm"] = radius_mm_;
  m.properties["angles_deg"] = angles_deg_;
  write_csv(file, header, rows, m, 9);
}

double ThermalDtvTable::row_value(std::size_t i, double phi_deg) const {
  const double a0 = angles_deg_.front();
  double p = std::fmod(phi_deg - a0, 360.0);
  if (p < 0)
    p += 360.0;
  p += a0;
  const auto it = std::upper_bound(angles_deg_.begin(), angles_deg_.end(), p);
  std::size_t k = static_cast<std::size_t>(it - angles_deg_.begin());
  k = std::clamp<std::size_t>(k, 1, angles_deg_.size() - 1);
  const double w = (p - angles_deg_[k - 1]) / (angles_deg_[k] - angles_deg_[k - 1]);
  return (1 - w) * values_um_[i][k - 1] + w * values_um_[i][k];
}

double ThermalDtvTable::row_mean(std::size_t i) const {
  double s = 0;
  for (std::size_t j = 1; j < angles_deg_.size(); ++j)
    s += 0.5 * (values_um_[i][j] + values_um_[i][j - 1]) * (angles_deg_[j] - angles_deg_[j - 1]);
  return s / 360.0;
}

void ThermalDtvTable::time_bracket(double t_s, std::size_t& i0, std::size_t& i1, double& w) const {
  if (times_s_.size() == 1 || t_s <= times_s_.front()) {
    i0 = i1 = 0, w = 0;
    return;
  }
  if (t_s >= times_s_.back()) {
    i0 = i1 = times_s_.size() - 1, w = 0;
    return;
  }
  const auto it = std::upper_bound(times_s_.begin(), times_s_.end(), t_s);
  i1 = static_cast<std::size_t>(it - times_s_.begin());
  i0 = i1 - 1;
  w = (t_s - times_s_[i0]) / (times_s_[i1] - times_s_[i0]);
}

double ThermalDtvTable::value_um(double t_s, double phi_deg) const {
  std::size_t i0, i1;
  double w;
  time_bracket(t_s, i0, i1, w);
  return (1 - w) * row_value(i0, phi_deg) + w * row_value(i1, phi_deg);
}

double ThermalDtvTable::mean_um(double t_s) const {
  std::size_t i0, i1;
  double w;
  time_bracket(t_s, i0, i1, w);
  return (1 - w) * row_mean(i0) + w * row_mean(i1);
}

} // namespace common
