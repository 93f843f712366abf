#pragma once
// A small, strict reader and writer for numeric CSV tables with a header line.
//
// Rules (those of ../shared/spec/measured-run-format.md, which every CSV of the project follows):
// lines starting with '#' are comments, blank lines are skipped, separator ',', decimal point '.',
// exponent notation allowed; an empty field, "nan" or "NaN" is a missing sample, returned as
// quiet NaN only where the caller allows missing values. Any other non-numeric field, a wrong
// field count or a duplicate column name is an InputError naming file, line and column.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace common {

struct CsvTable {
  std::string file;                      ///< where it came from (for messages)
  std::vector<std::string> header;       ///< column names, trimmed
  std::vector<std::vector<double>> rows; ///< rows[i][j]: row i, column j
  std::vector<std::size_t> line_of_row;  ///< 1-based file line of each row (for messages)
  std::vector<std::string> comments;     ///< comment lines without the leading '#', trimmed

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
CsvTable parse_csv(const std::string& text, const std::string& name,
                   const CsvReadOptions& options = {});

/// Writes a table atomically: optional comment lines ("# ..."), the header, then the rows with
/// `digits` significant digits. NaN is written as "nan".
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows,
               const std::vector<std::string>& comments = {}, int digits = 10);

/// Splits a line at ',' and trims blanks (no quoting: the project's CSVs are numeric).
std::vector<std::string> split_csv_line(const std::string& line);
std::string trim(const std::string& s);

} // namespace common
