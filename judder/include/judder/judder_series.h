#pragma once
// The sampled output of one judder run: the plain type that the model fills, the analysis reads
// and timeseries.csv stores (docs/formats.md, "Judder time series").
#include "common/csv_table.h"

#include <filesystem>
#include <string>
#include <vector>

namespace judder {

struct JudderSeries {
  // One entry per output sample, uniformly spaced in time (1 / output rate).
  std::vector<double> time_s;            ///< from brake application [s]
  std::vector<double> speed_rpm;         ///< disc speed [rpm]
  std::vector<double> angle_deg;         ///< disc-frame angle at the pad centre line, [0, 360)
  std::vector<double> revolutions;       ///< cumulative disc turns since t = 0 [-]
  std::vector<double> pressure_bar;      ///< brake pressure P_b [bar]
  std::vector<double> bpv_bar;           ///< P_b - P0 [bar]
  std::vector<double> torque_Nm;         ///< brake torque M_b [N m]
  std::vector<double> btv_Nm;            ///< M_b - 2 mu P0 s R_e [N m]
  std::vector<double> caliper_accel_ms2; ///< caliper axial acceleration [m/s^2]
  std::vector<double> mu;                ///< disc-pad friction coefficient [-]

  /// Further named columns (model states, contact forces, ...) written after the standard ones.
  std::vector<std::string> extra_names;
  std::vector<std::vector<double>> extra_columns;

  std::size_t size() const { return time_s.size(); }
  /// Appends one sample of the standard columns (extra columns are filled separately).
  void reserve(std::size_t n);

  /// Writes timeseries.csv and its sidecar timeseries.meta.json atomically (standard columns,
  /// then extras; `meta` carries what is not a column, e.g. the applied pressure P0).
  void write_csv(const std::filesystem::path& file, const common::CsvMetadata& meta = {}) const;
  /// Reads a timeseries.csv written by write_csv, or of the older layout with '#' comment lines
  /// (extras are kept; the sidecar is not needed: every reader takes what it needs from the
  /// columns). InputError if a standard column is missing, times are not strictly increasing or
  /// a value is missing.
  static JudderSeries read_csv(const std::filesystem::path& file);
};

} // namespace judder
