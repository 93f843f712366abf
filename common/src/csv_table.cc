#include "common/csv_table.h"

#include "common/atomic_file.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/json_file.h"
#include "common/text.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>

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
  // A UTF-8 byte-order mark (spreadsheet exports write one) is not part of the header.
  std::istringstream in(text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text);
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto s = trim(line);
    if (s.empty())
      continue;
    // A carriage return inside a line: the file's lines end in CR alone (classic Mac OS, some
    // loggers), so the whole file reads as one line (it was reported as a duplicate column).
    if (s.find('\r') != std::string::npos)
      throw InputError(location(name, line_no) +
                       ": carriage returns (CR) without line feeds inside the line: the file's "
                       "lines end in CR alone; expected LF or CR LF line ends (convert the file, "
                       "e.g. tr '\\r' '\\n')");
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
      // strtod also reads C's hexadecimal forms ("0x12C" = 300, "0x1p3"): not a decimal number
      // any logger writes, so refused as the parameter files refuse them.
      const bool hexadecimal = f.find_first_of("xX") != std::string::npos;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (hexadecimal || end == f.c_str() || end != f.c_str() + f.size())
        throw InputError(location(name, line_no, t.header[j]) + ": " + shown_value(f) +
                         " is not a number");
      // ERANGE is also set for an underflow (1e-400 -> 0 or a subnormal): a legal tiny number.
      if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0))
        throw InputError(location(name, line_no, t.header[j]) + ": " + shown_value(f) +
                         " is not a finite number (the magnitude limit of a double is 1.8e308)");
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
  require_regular_file(path, "file");
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open '" + path.string() + "' (missing or unreadable)");
  std::ostringstream ss;
  ss << in.rdbuf();
  CsvTable t = parse_csv(ss.str(), path.string(), options);
  t.meta = read_csv_sidecar(path);
  return t;
}

std::filesystem::path csv_sidecar_path(const std::filesystem::path& csv) {
  std::filesystem::path p = csv;
  p.replace_extension(".meta.json");
  return p;
}

bool is_portable_column_name(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])))
    return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return name != "return" && name != "file" && name != "print";
}

std::string portable_column_name(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      c = '_';
  if (!is_portable_column_name(s))
    s = "c_" + s;
  return s;
}

namespace {
// The rows are formatted with std::to_chars(general, digits), which is specified to give the
// same characters as printf("%.{digits}g") and as an ostream with setprecision(digits) -- the
// writer's format before -- at a fraction of their cost (the judder stage writes ~0.4 million
// numbers per stop). Each row is built in one buffer and written with one call.
void write_rows(std::ostream& out,
                const std::vector<std::string>& header,
                const std::vector<std::vector<double>>& rows,
                int digits) {
  for (std::size_t j = 0; j < header.size(); ++j)
    out << (j ? "," : "") << header[j];
  out << '\n';
  std::string line;
  char buf[64];
  for (const auto& r : rows) {
    line.clear();
    for (std::size_t j = 0; j < r.size(); ++j) {
      if (j)
        line += ',';
      if (std::isnan(r[j])) {
        line += "nan";
        continue;
      }
      const auto res = std::to_chars(buf, buf + sizeof buf, r[j], std::chars_format::general, digits);
      line.append(buf, res.ptr);
    }
    line += '\n';
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}
} // namespace

void write_csv_sidecar(const std::filesystem::path& csv,
                       const std::vector<std::string>& header,
                       std::size_t n_rows,
                       const CsvMetadata& meta) {
  nlohmann::json j;
  j["format"] = csv_meta_format;
  j["table"] = csv.filename().string();
  if (!meta.table_format.empty())
    j["table_format"] = meta.table_format;
  j["description"] = meta.description;
  j["columns"] = header;
  j["n_rows"] = n_rows;
  j["properties"] = meta.properties.is_null() ? nlohmann::json::object() : meta.properties;
  write_file_atomically(csv_sidecar_path(csv), [&](std::ostream& os) {
    os << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  });
}

nlohmann::json read_csv_sidecar(const std::filesystem::path& csv) {
  const auto side = csv_sidecar_path(csv);
  std::error_code ec;
  if (!std::filesystem::exists(side, ec))
    return nullptr;
  nlohmann::json j = read_json_file(side);
  if (!j.is_object())
    throw InputError(side.string() + ": a table's sidecar must be a JSON object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"] != csv_meta_format)
    throw InputError(side.string() + ": \"format\" must be \"" + csv_meta_format + "\"" +
                     (j.contains("format") ? " (found " + j["format"].dump() + ")" : ""));
  if (j.contains("properties") && !j["properties"].is_object())
    throw InputError(side.string() + ": \"properties\" must be an object");
  return j;
}

void write_csv(const std::filesystem::path& path,
               const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows,
               const CsvMetadata& meta,
               int digits) {
  for (const auto& name : header)
    if (!is_portable_column_name(name))
      throw std::logic_error("write_csv(" + path.filename().string() + "): column name '" + name +
                             "' is not [A-Za-z0-9_] (numpy.genfromtxt would rename it)");
  write_csv_table_only(path, header, rows, digits);
  write_csv_sidecar(path, header, rows.size(), meta);
}

void write_csv_table_only(const std::filesystem::path& path,
                          const std::vector<std::string>& header,
                          const std::vector<std::vector<double>>& rows,
                          int digits) {
  write_file_atomically(path, [&](std::ostream& out) { write_rows(out, header, rows, digits); });
}

} // namespace common
