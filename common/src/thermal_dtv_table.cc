#include "common/thermal_dtv_table.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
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

ThermalDtvTable ThermalDtvTable::read(const std::filesystem::path& file) {
  const CsvTable t = read_csv(file);
  bool format_ok = false;
  double radius = std::nan("");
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
  require(format_ok, file.string() + ": missing comment line '# format = " + format_tag + "'");
  require(std::isfinite(radius), file.string() + ": missing comment line '# radius_mm = <value>'");
  require(!t.header.empty() && t.header.front() == "time_s",
          file.string() + ": first column must be 'time_s'");
  std::vector<double> angles;
  for (std::size_t j = 1; j < t.header.size(); ++j) {
    char* end = nullptr;
    const double a = std::strtod(t.header[j].c_str(), &end);
    if (end == t.header[j].c_str() || end != t.header[j].c_str() + t.header[j].size() ||
        !std::isfinite(a))
      throw InputError(file.string() + ": header column " + std::to_string(j + 1) + " '" +
                       printable(t.header[j]) + "' is not an angle in degrees");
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

void ThermalDtvTable::write(const std::filesystem::path& file,
                            const std::vector<std::string>& extra_comments) const {
  write_file_atomically(file, [&](std::ostream& out) {
    out << "# format = " << format_tag << '\n';
    out << std::setprecision(10) << "# radius_mm = " << radius_mm_ << '\n';
    out << "# values: thermal change of disc thickness [um]; rows: time [s]; columns: disc-frame "
           "angle [deg]\n";
    for (const auto& c : extra_comments)
      out << "# " << c << '\n';
    out << "time_s";
    for (double a : angles_deg_)
      out << ',' << a;
    out << '\n' << std::setprecision(9);
    for (std::size_t i = 0; i < times_s_.size(); ++i) {
      out << times_s_[i];
      for (double v : values_um_[i])
        out << ',' << v;
      out << '\n';
    }
  });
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
