#include "common/parameters.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/json_file.h"
#include "common/text.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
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
  // A command may read its parameter file more than once (to learn the stage's settings, then
  // to run): the warning is said once per file and process.
  static std::mutex mutex;
  static std::set<std::string> warned;
  const std::lock_guard<std::mutex> lock(mutex);
  if (n_entries == 0 && warned.insert(name).second)
    std::cerr << "warning: parameter file '" << name << "' sets no parameter (empty, or only "
              << "comments and subsections): the documented defaults are used\n";
}

void parse_parameter_file(ParameterHandler& prm, const std::filesystem::path& file) {
  // A FIFO would block the reader, a directory reads as nothing, a link loop makes
  // std::filesystem throw: all refused here, naming the file and what it is.
  require_regular_file(file, "parameter file");
  const auto ext = file.extension().string();
  if (ext != ".prm" && ext != ".json")
    throw InputError("parameter file '" + file.string() +
                     "': unknown extension, expected .prm or .json");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError("parameter file '" + file.string() + "' cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  parse_parameter_text(prm, ss.str(), file.string());
}

std::string override_key(const std::string& override_text) {
  const auto eq = override_text.find('=');
  std::istringstream is(trim(override_text.substr(0, eq)));
  std::string key;
  for (std::string p; std::getline(is, p, '/');)
    key += (key.empty() ? "" : "/") + trim(p);
  return key;
}

void apply_overrides(ParameterHandler& prm, const std::vector<std::string>& overrides) {
  // One entry set twice is an error, as in a .prm file (parse_prm): "the last wins" would let a
  // forgotten earlier --set pass unnoticed.
  std::map<std::string, std::string> seen; // key -> the --set that set it
  for (const auto& o_raw : overrides) {
    // As messages quote it: escaped, and a long one (a 100 kB value) cut.
    const std::string o = shown_value(o_raw, 120);
    const auto eq = o_raw.find('=');
    if (eq == std::string::npos)
      throw InputError("--set " + o + ": expected Subsection/Entry=value");
    if (const auto [it, fresh] = seen.emplace(override_key(o_raw), o); !fresh)
      throw InputError("--set " + o + ": entry " + shown_value(it->first) +
                       " is already set by --set " + it->second +
                       " (each entry may be set once, as in a parameter file)");
    const auto path = trim(o_raw.substr(0, eq));
    const auto value = trim(o_raw.substr(eq + 1));
    std::vector<std::string> parts;
    std::istringstream is(path);
    for (std::string p; std::getline(is, p, '/');)
      parts.push_back(trim(p));
    if (parts.empty() || parts.back().empty())
      throw InputError("--set " + o + ": no entry name");
    std::size_t entered = 0;
    const auto leave = [&] {
      for (; entered > 0; --entered)
        prm.leave_subsection();
    };
    for (std::size_t i = 0; i + 1 < parts.size(); ++i, ++entered)
      if (!prm.has_subsection(parts[i])) {
        const std::string where = prm.current_path();
        leave();
        throw InputError("--set " + o + ": no subsection " + shown_value(parts[i]) +
                         (where.empty() ? "" : " in '" + where + "'") + " is declared");
      } else {
        prm.enter_subsection(parts[i]);
      }
    try {
      prm.set(parts.back(), value);
    } catch (const InputError& e) {
      leave();
      throw InputError("--set " + o + ": " + e.what());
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
  if (trim(text).empty())
    return out; // the empty list
  const auto fields = split_csv_line(text);
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::string& f = fields[k];
    // "45,,35" or "45, 35,": a value lost in editing, not a shorter list.
    if (f.empty())
      throw InputError(cat(what, ": element ", k + 1, " of ", fields.size(), " is empty (in list ",
                           shown_value(text), "); give one number between each two commas"));
    char* end = nullptr;
    const double v = std::strtod(f.c_str(), &end);
    if (end == f.c_str() || end != f.c_str() + f.size() || !std::isfinite(v))
      throw InputError(what + ": " + shown_value(f) + " is not a number (in list " +
                       shown_value(text) + ")");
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
  if (!name.empty())
    return name;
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
