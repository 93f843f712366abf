#include "common/parameters.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/json_file.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace common {

void parse_parameter_text(ParameterHandler& prm, const std::string& text, const std::string& name) {
  const std::string ext = std::filesystem::path(name).extension().string();
  if (ext != ".prm" && ext != ".json")
    throw InputError("parameter file '" + name + "': unknown extension, expected .prm or .json");
  // A UTF-8 byte-order mark (editors on Windows write one) is not part of the text.
  const std::string body = text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
  const std::size_t n_entries =
      ext == ".json" ? prm.parse_json(body, name) : prm.parse_prm(body, name);
  if (n_entries == 0)
    std::cerr << "warning: parameter file '" << name << "' sets no parameter (empty, or only "
              << "comments and subsections): the documented defaults are used\n";
}

void parse_parameter_file(ParameterHandler& prm, const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw InputError("parameter file '" + file.string() + "' does not exist");
  const auto ext = file.extension().string();
  if (ext != ".prm" && ext != ".json")
    throw InputError("parameter file '" + file.string() +
                     "': unknown extension, expected .prm or .json");
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError("parameter file '" + file.string() + "' cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  parse_parameter_text(prm, ss.str(), file.string());
}

void apply_overrides(ParameterHandler& prm, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      throw InputError("--set '" + o + "': expected Subsection/Entry=value");
    const auto path = trim(o.substr(0, eq));
    const auto value = trim(o.substr(eq + 1));
    std::vector<std::string> parts;
    std::istringstream is(path);
    for (std::string p; std::getline(is, p, '/');)
      parts.push_back(trim(p));
    if (parts.empty() || parts.back().empty())
      throw InputError("--set '" + o + "': no entry name");
    std::size_t entered = 0;
    const auto leave = [&] {
      for (; entered > 0; --entered)
        prm.leave_subsection();
    };
    for (std::size_t i = 0; i + 1 < parts.size(); ++i, ++entered)
      if (!prm.has_subsection(parts[i])) {
        const std::string where = prm.current_path();
        leave();
        throw InputError("--set '" + o + "': no subsection '" + parts[i] + "'" +
                         (where.empty() ? "" : " in '" + where + "'") + " is declared");
      } else {
        prm.enter_subsection(parts[i]);
      }
    try {
      prm.set(parts.back(), value);
    } catch (const InputError& e) {
      leave();
      throw InputError("--set '" + o + "': " + e.what());
    }
    leave();
  }
}

void write_used_parameters(const ParameterHandler& prm,
                           const std::filesystem::path& folder,
                           const std::string& stem) {
  write_file_atomically(folder / (stem + ".prm"), [&](std::ostream& out) {
    prm.print_parameters(out, ParameterHandler::ShortPRM);
  });
  write_file_atomically(folder / (stem + ".json"), [&](std::ostream& out) {
    prm.print_parameters(out, ParameterHandler::ShortJSON);
  });
}

void print_default_parameters(const ParameterHandler& prm, std::ostream& out) {
  prm.print_parameters(out, ParameterHandler::PRM);
}

std::vector<double> parse_double_list(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const auto& f : split_csv_line(text)) {
    if (f.empty())
      continue;
    char* end = nullptr;
    const double v = std::strtod(f.c_str(), &end);
    if (end == f.c_str() || end != f.c_str() + f.size() || !std::isfinite(v))
      throw InputError(what + ": '" + f + "' is not a number (in list '" + text + "')");
    out.push_back(v);
  }
  return out;
}

void ParameterSource::apply(ParameterHandler& prm) const {
  if (!file.empty())
    parse_parameter_file(prm, file);
  apply_overrides(prm, overrides);
}

std::string ParameterSource::describe() const {
  if (file.empty())
    return overrides.empty() ? "the defaults" : "--set";
  return "parameter file '" + file.string() + "'" + (overrides.empty() ? "" : " or --set");
}

std::string parameters_as_text(const ParameterHandler& prm) {
  std::ostringstream os;
  prm.print_parameters(os, ParameterHandler::ShortPRM);
  return os.str();
}

} // namespace common
