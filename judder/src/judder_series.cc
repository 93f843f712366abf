#include "judder/judder_series.h"

#include "common/csv_table.h"
#include "common/errors.h"

namespace judder {

namespace {
// The standard columns, in file order, with the member they map to.
struct Column {
  const char* name;
  std::vector<double> JudderSeries::*member;
};
const Column standard_columns[] = {
    {"time_s", &JudderSeries::time_s},
    {"speed_rpm", &JudderSeries::speed_rpm},
    {"angle_deg", &JudderSeries::angle_deg},
    {"revolutions", &JudderSeries::revolutions},
    {"pressure_bar", &JudderSeries::pressure_bar},
    {"bpv_bar", &JudderSeries::bpv_bar},
    {"torque_Nm", &JudderSeries::torque_Nm},
    {"btv_Nm", &JudderSeries::btv_Nm},
    {"caliper_accel_ms2", &JudderSeries::caliper_accel_ms2},
    {"mu", &JudderSeries::mu},
};
} // namespace

void JudderSeries::reserve(std::size_t n) {
  for (const auto& c : standard_columns)
    (this->*(c.member)).reserve(n);
}

void JudderSeries::write_csv(const std::filesystem::path& file,
                             const common::CsvMetadata& meta) const {
  std::vector<std::string> header;
  for (const auto& c : standard_columns) {
    header.push_back(c.name);
    common::require((this->*(c.member)).size() == size(),
                    common::cat("JudderSeries: column ", c.name, " has ",
                                (this->*(c.member)).size(), " samples, time_s has ", size()));
  }
  for (std::size_t k = 0; k < extra_names.size(); ++k) {
    header.push_back(extra_names[k]);
    common::require(extra_columns.at(k).size() == size(),
                    "JudderSeries: extra column " + extra_names[k] + " has the wrong length");
  }
  std::vector<std::vector<double>> rows(size());
  for (std::size_t i = 0; i < size(); ++i) {
    rows[i].reserve(header.size());
    for (const auto& c : standard_columns)
      rows[i].push_back((this->*(c.member))[i]);
    for (const auto& col : extra_columns)
      rows[i].push_back(col[i]);
  }
  common::write_csv(file, header, rows, meta, 10);
}

JudderSeries JudderSeries::read_csv(const std::filesystem::path& file) {
  const auto t = common::read_csv(file, {false, 2});
  JudderSeries s;
  for (const auto& c : standard_columns)
    s.*(c.member) = t.column_values(c.name);
  for (std::size_t j = 0; j < t.n_columns(); ++j) {
    bool standard = false;
    for (const auto& c : standard_columns)
      standard = standard || t.header[j] == c.name;
    if (!standard) {
      s.extra_names.push_back(t.header[j]);
      s.extra_columns.push_back(t.column_values(t.header[j]));
    }
  }
  for (std::size_t i = 1; i < s.size(); ++i)
    common::require(s.time_s[i] > s.time_s[i - 1],
                    common::location(t.file, t.line_of_row[i], "time_s") +
                        ": time not strictly increasing");
  return s;
}

} // namespace judder
