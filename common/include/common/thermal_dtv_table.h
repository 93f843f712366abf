#pragma once
// The table DTV_T(t, phi): the thermal change of the disc thickness at one radius (R_e), written
// by the FE stage and read by the judder stage (paper Section 4.3, the 615 x 109 table; Eq. 16).
// File format "brake-judder-dtvT/1", specified in docs/formats.md: the table
//
//   time_s,phi_000p000deg,phi_003p000deg,phi_006p500deg,...,phi_360p000deg
//   0,0,0,0,...,0
//   0.01,0.02,...
//
// and its sidecar dtvT.meta.json (common/csv_table.h) with "table_format":
// "brake-judder-dtvT/1" and the properties radius_mm and angles_deg (the exact angles; the column
// names carry them to 1e-3 deg). Files of the older layout, with "# format = ...", "# radius_mm =
// ..." comment lines above a header of bare angles (time_s,0,3,6.5,...,360), are read too.
//
// Angles strictly increasing, first >= 0 and last = first + 360 (the closing point, whose values
// must repeat the first column's); times strictly increasing, >= 0. No missing values.
#include "common/csv_table.h"

#include <filesystem>
#include <string>
#include <vector>

namespace common {

class ThermalDtvTable {
public:
  ThermalDtvTable() = default;
  /// Builds and validates a table (same rules as read()); values_um[i][j] at times_s[i],
  /// angles_deg[j]. Throws InputError naming `what` if inconsistent.
  ThermalDtvTable(double radius_mm,
                  std::vector<double> times_s,
                  std::vector<double> angles_deg,
                  std::vector<std::vector<double>> values_um,
                  const std::string& what = "table");

  /// Reads and validates a table file; InputError naming file, line and column.
  static ThermalDtvTable read(const std::filesystem::path& file);
  /// Writes the table and its sidecar atomically (values with 9 significant digits); `extra`
  /// adds description sentences and properties (e.g. how the table was computed).
  void write(const std::filesystem::path& file, const CsvMetadata& extra = {}) const;
  /// The column name of a disc-frame angle: 6.5 -> "phi_006p500deg" (p for the decimal point,
  /// which numpy.genfromtxt would delete from a name).
  static std::string angle_column_name(double angle_deg);

  /// Bilinear: linear in t (held constant before the first and after the last time) and
  /// periodic-linear in phi [deg, any real]. [um]
  double value_um(double t_s, double phi_deg) const;
  /// Circumferential mean at time t (exact for the interpolant) [um].
  double mean_um(double t_s) const;

  double radius_mm() const { return radius_mm_; }
  const std::vector<double>& times_s() const { return times_s_; }
  const std::vector<double>& angles_deg() const { return angles_deg_; }
  const std::vector<std::vector<double>>& values_um() const { return values_um_; }
  std::size_t n_times() const { return times_s_.size(); }
  std::size_t n_angles() const { return angles_deg_.size(); }

private:
  double row_value(std::size_t i, double phi_deg) const;
  double row_mean(std::size_t i) const;
  void time_bracket(double t_s, std::size_t& i0, std::size_t& i1, double& w) const;

  double radius_mm_ = 0.0;
  std::vector<double> times_s_;
  std::vector<double> angles_deg_;
  std::vector<std::vector<double>> values_um_;
};

} // namespace common
