#include "common/csv_table.h"

#include "common/atomic_file.h"
#include "common/errors.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace common {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
    return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream is(line);
  while (std::getline(is, field, ','))
    out.push_back(trim(field));
  if (!line.empty() && line.back() == ',')
    out.emplace_back();
  return out;
}

std::size_t CsvTable::find_column(const std::string& name) const {
  for (std::size_t j = 0; j < header.size(); ++j)
    if (header[j] == name)
      return j;
  return npos;
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto j = find_column(name);
  if (j == npos) {
    std::string have;
    for (const auto& h : header)
      have += (have.empty() ? "" : ", ") + h;
    throw InputError(file + ": required column '" + name + "' is missing (columns: " + have + ")");
  }
  return j;
}

std::vector<double> CsvTable::column_values(const std::string& name) const {
  const auto j = column(name);
  std::vector<double> v(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    v[i] = rows[i][j];
  return v;
}

namespace {
bool is_missing(const std::string& f) {
  return f.empty() || f == "nan" || f == "NaN" || f == "NAN";
}
} // namespace

CsvTable
parse_csv(const std::string& text, const std::string& name, const CsvReadOptions& options) {
  CsvTable t;
  t.file = name;
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto s = trim(line);
    if (s.empty())
      continue;
    if (s[0] == '#') {
      t.comments.push_back(trim(s.substr(1)));
      continue;
    }
    auto fields = split_csv_line(s);
    if (!have_header) {
      std::set<std::string> seen;
      for (const auto& f : fields) {
        if (f.empty())
          throw InputError(location(name, line_no) + ": empty column name in the header");
        if (!seen.insert(f).second)
          throw InputError(location(name, line_no) + ": duplicate column '" + f +
                           "' in the header");
      }
      t.header = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != t.header.size())
      throw InputError(location(name, line_no) + ": " + std::to_string(fields.size()) +
                       " fields, expected " + std::to_string(t.header.size()) +
                       " (one per header column)");
    std::vector<double> row(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const auto& f = fields[j];
      if (is_missing(f)) {
        if (!options.allow_missing)
          throw InputError(location(name, line_no, t.header[j]) +
                           ": missing value (empty or NaN) where a number is required");
        row[j] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (end == f.c_str() || end != f.c_str() + f.size())
        throw InputError(location(name, line_no, t.header[j]) + ": '" + printable(f) +
                         "' is not a number");
      // ERANGE is also set for an underflow (1e-400 -> 0 or a subnormal): a legal tiny number.
      if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0))
        throw InputError(location(name, line_no, t.header[j]) + ": '" + printable(f) +
                         "' is not a finite number (the magnitude limit of a double is 1.8e308)");
      row[j] = v;
    }
    t.rows.push_back(std::move(row));
    t.line_of_row.push_back(line_no);
  }
  if (!have_header)
    throw InputError(name + ": no header line (file empty or only comments)");
  if (t.rows.size() < options.min_rows)
    throw InputError(name + ": " + std::to_string(t.rows.size()) + " data rows, at least " +
                     std::to_string(options.min_rows) + " expected");
  return t;
}

CsvTable read_csv(const std::filesystem::path& path, const CsvReadOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError("'" + path.string() + "' is not a regular file (a folder or a device)");
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open '" + path.string() + "' (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_csv(ss.str(), path.string(), options);
}

void write_csv(const std::filesystem::path& path,
               const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows,
               const std::vector<std::string>& comments,
               int digits) {
  write_file_atomically(path, [&](std::ostream& out) {
    for (const auto& c : comments)
      out << "# " << c << '\n';
    for (std::size_t j = 0; j < header.size(); ++j)
      out << (j ? "," : "") << header[j];
    out << '\n';
    out << std::setprecision(digits);
    for (const auto& r : rows) {
      for (std::size_t j = 0; j < r.size(); ++j) {
        if (j)
          out << ',';
        if (std::isnan(r[j]))
          out << "nan";
        else
          out << r[j];
      }
      out << '\n';
    }
  });
}

} // namespace common
