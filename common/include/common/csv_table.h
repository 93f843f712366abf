#pragma once
// A small, strict reader and writer for numeric CSV tables with a header line.
//
// Written tables (docs/formats.md, "CSV tables and their .meta.json sidecar"): the header is the
// first line, so that pandas.read_csv(path) and numpy.genfromtxt(path, delimiter=",",
// names=True) load every table without arguments; column names use only [A-Za-z0-9_] (numpy
// deletes other characters from names). The metadata (what the table is, the units and values
// that are not columns) go to a JSON sidecar beside the table, <stem>.meta.json, format
// "brake-judder-csv-meta/1".
//
// Read tables (the rules of ../shared/spec/measured-run-format.md, and the project's files before
// the sidecar): lines starting with '#' are comments wherever they are, blank lines are skipped,
// separator ',', decimal point '.', exponent notation allowed; an empty field, "nan" or "NaN" is a
// missing sample, returned as quiet NaN only where the caller allows missing values. Any other
// non-numeric field, a wrong field count or a duplicate column name is an InputError naming file,
// line and column. read_csv also reads the sidecar if there is one (CsvTable::meta).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace common {

struct CsvTable {
  std::string file;                      ///< where it came from (for messages)
  std::vector<std::string> header;       ///< column names, trimmed
  std::vector<std::vector<double>> rows; ///< rows[i][j]: row i, column j
  std::vector<std::size_t> line_of_row;  ///< 1-based file line of each row (for messages)
  std::vector<std::string> comments;     ///< comment lines without the leading '#', trimmed
  /// The sidecar <stem>.meta.json as read (an object), or null if the table has none.
  nlohmann::json meta;

  std::size_t n_rows() const { return rows.size(); }
  std::size_t n_columns() const { return header.size(); }
  /// Index of a column, or npos if absent.
  std::size_t find_column(const std::string& name) const;
  /// Index of a required column; InputError naming the file and the column if absent.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const { return find_column(name) != npos; }
  /// All values of one column.
  std::vector<double> column_values(const std::string& name) const;

  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
};

struct CsvReadOptions {
  bool allow_missing = false; ///< empty/nan fields become NaN (else an error)
  std::size_t min_rows = 1;   ///< fewer data rows is an error
};

/// Reads a CSV file. Throws InputError (file missing, unreadable, malformed) naming the culprit.
CsvTable read_csv(const std::filesystem::path& path, const CsvReadOptions& options = {});
/// Same, from text already in memory (name is used in messages).
CsvTable
parse_csv(const std::string& text, const std::string& name, const CsvReadOptions& options = {});

/// What a written table is, stored in its sidecar (docs/formats.md).
struct CsvMetadata {
  CsvMetadata() = default;
  explicit CsvMetadata(std::vector<std::string> description_,
                       nlohmann::json properties_ = nlohmann::json::object(),
                       std::string table_format_ = {})
      : table_format(std::move(table_format_))
      , description(std::move(description_))
      , properties(std::move(properties_)) {}

  std::string table_format;             ///< e.g. "brake-judder-dtvT/1"; empty: none
  std::vector<std::string> description; ///< sentences: what the rows, columns and values are
  /// Values that are not columns, by name with the unit suffix ("line_pressure_bar": 45).
  nlohmann::json properties = nlohmann::json::object();
};

/// The format tag of the sidecar files.
inline constexpr const char* csv_meta_format = "brake-judder-csv-meta/1";

/// The sidecar of a table: "dir/timeseries.csv" -> "dir/timeseries.meta.json".
std::filesystem::path csv_sidecar_path(const std::filesystem::path& csv);

/// Writes a table atomically: the header line, then the rows with `digits` significant digits
/// (NaN as "nan"), and its sidecar (csv_sidecar_path) with `meta`, the columns and the row count.
/// A column name that is not is_portable_column_name() is a programming error (std::logic_error).
void write_csv(const std::filesystem::path& path,
               const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows,
               const CsvMetadata& meta,
               int digits = 10);
/// Only the table, no sidecar: for files of an external format whose folder holds only the
/// files it specifies (the measured run's channels.csv and dtv0.csv).
void write_csv_table_only(const std::filesystem::path& path,
                          const std::vector<std::string>& header,
                          const std::vector<std::vector<double>>& rows,
                          int digits = 10);
/// Writes the sidecar of a table written otherwise (ThermalDtvTable, tei.csv), atomically.
void write_csv_sidecar(const std::filesystem::path& csv,
                       const std::vector<std::string>& header,
                       std::size_t n_rows,
                       const CsvMetadata& meta);
/// Reads the sidecar of `csv` if it exists (null json if not). InputError if it is not strict
/// JSON, not an object or not of format csv_meta_format.
nlohmann::json read_csv_sidecar(const std::filesystem::path& csv);
/// True if `name` is a column name every loader keeps as it is: [A-Za-z0-9_]+, not starting
/// with a digit, not one of numpy's excluded words (return, file, print).
bool is_portable_column_name(const std::string& name);
/// `name` made portable: every character outside [A-Za-z0-9_] becomes '_', a leading digit or an
/// excluded word gets the prefix "c_" ("temp-inner C" -> "temp_inner_C").
std::string portable_column_name(const std::string& name);

/// Splits a line at ',' and trims blanks (no quoting: the project's CSVs are numeric).
std::vector<std::string> split_csv_line(const std::string& line);
std::string trim(const std::string& s);

} // namespace common
