#include "common/parameters.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/json_file.h"

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace common {

namespace {
// deal.II's what() carries a stack trace and source location meant for programmers; users need
// only the part that says what is wrong with their input.
std::string short_message(const dealii::ExceptionBase& e) {
  std::ostringstream os;
  e.print_info(os);
  auto s = trim(os.str());
  if (s.rfind("Additional information:", 0) == 0)
    s = trim(s.substr(23));
  return s.empty() ? std::string(e.get_exc_name()) : s;
}
} // namespace

namespace {
// The logical lines of a .prm file as deal.II's ParameterHandler::parse_input sees them: a
// trailing backslash joins a line with the next, '#' starts a comment, blanks are trimmed.
std::vector<std::pair<std::size_t, std::string>> prm_logical_lines(const std::string& text) {
  std::vector<std::pair<std::size_t, std::string>> out;
  std::istringstream in(text);
  std::string line, joined;
  std::size_t n = 0, first = 0;
  bool continued = false;
  while (std::getline(in, line)) {
    ++n;
    if (!continued)
      first = n;
    line = trim(line);
    continued = !line.empty() && line.back() == '\\';
    if (continued)
      line.pop_back();
    joined += line;
    if (!continued) {
      out.emplace_back(first, trim(joined.substr(0, joined.find('#'))));
      joined.clear();
    }
  }
  if (continued)
    out.emplace_back(first, trim(joined.substr(0, joined.find('#'))));
  return out;
}

bool starts_with_word(const std::string& s, const char* lower, const char* upper) {
  return s.rfind(lower, 0) == 0 || s.rfind(upper, 0) == 0;
}

// deal.II (boost's property tree) takes an object without members for an entry of that name
// ("You can't ask for entry <Stop> ..."): an empty subsection is dropped instead.
void drop_empty_objects(nlohmann::json& j) {
  if (!j.is_object())
    return;
  for (auto it = j.begin(); it != j.end();) {
    drop_empty_objects(*it);
    if (it->is_object() && it->empty())
      it = j.erase(it);
    else
      ++it;
  }
}

// deal.II 9.4 demangles the keys of a JSON parameter file ("_5f" -> "_", "_20" -> " ", any
// "_XX" of two hex digits), so a declared name with an underscore ("Table y_s") came back as
// another name and the parameters.json a run writes was refused by the next run. Escaping every
// '_' as "_5f" gives deal.II the text its demangling turns back into the name as declared.
nlohmann::json escape_underscores_in_keys(const nlohmann::json& j) {
  if (!j.is_object())
    return j;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : j.items()) {
    std::string k;
    for (const char c : key)
      k += c == '_' ? std::string("_5f") : std::string(1, c);
    out[k] = escape_underscores_in_keys(value);
  }
  return out;
}

std::size_t count_json_entries(const nlohmann::json& j) {
  if (!j.is_object())
    return 1;
  std::size_t n = 0;
  for (const auto& [k, v] : j.items())
    n += count_json_entries(v);
  return n;
}
} // namespace

void parse_parameter_text(dealii::ParameterHandler& prm,
                          const std::string& text,
                          const std::string& name) {
  const std::string ext = std::filesystem::path(name).extension().string();
  if (ext != ".prm" && ext != ".json")
    throw InputError("parameter file '" + name + "': unknown extension, expected .prm or .json");
  std::size_t n_entries = 0;
  std::string for_dealii = text;
  if (ext == ".json") {
    // deal.II reads JSON through boost's property tree: that silently keeps duplicate keys and
    // recurses once per nesting level. The strict reader refuses both (and reports syntax
    // errors with line and column) before deal.II sees the text.
    const nlohmann::json j = parse_json_strict(text, "parameter file '" + name + "'", {32});
    if (!j.is_object())
      throw InputError("parameter file '" + name +
                       "': expected a JSON object of subsections "
                       "at the top level, got " +
                       std::string(j.type_name()));
    n_entries = count_json_entries(j);
    nlohmann::json cleaned = j;
    drop_empty_objects(cleaned);
    for_dealii = escape_underscores_in_keys(cleaned).dump();
  } else {
    for (const auto& [line, l] : prm_logical_lines(text)) {
      // deal.II opens an included file by its name relative to the working directory (and
      // recurses without limit on a file that includes itself): a run could not be reproduced
      // from the copies in its results folder.
      if (starts_with_word(l, "include ", "INCLUDE ") || l == "include" || l == "INCLUDE")
        throw InputError(location(name, line) +
                         ": 'include' is not supported; put the entries "
                         "into this file (runs reproduce from the parameter files they copy)");
      n_entries += starts_with_word(l, "set ", "SET ");
    }
  }
  try {
    std::istringstream in(for_dealii);
    if (ext == ".json")
      prm.parse_input_from_json(in, /*skip_undefined=*/false);
    else
      prm.parse_input(in, name, "", /*skip_undefined=*/false);
  } catch (const dealii::ExceptionBase& e) {
    throw InputError("parameter file '" + name + "': " + short_message(e));
  } catch (const std::exception& e) {
    throw InputError("parameter file '" + name + "': " + e.what());
  }
  if (n_entries == 0)
    std::cerr << "warning: parameter file '" << name << "' sets no parameter (empty, or only "
              << "comments and subsections): the documented defaults are used\n";
}

void parse_parameter_file(dealii::ParameterHandler& prm, const std::filesystem::path& file) {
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

void apply_overrides(dealii::ParameterHandler& prm, const std::vector<std::string>& overrides) {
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
    try {
      for (std::size_t i = 0; i + 1 < parts.size(); ++i, ++entered)
        prm.enter_subsection(parts[i]);
      // get() throws if the entry was never declared; set() checks the pattern.
      (void)prm.get(parts.back());
      prm.set(parts.back(), value);
    } catch (const dealii::ExceptionBase& e) {
      for (; entered > 0; --entered)
        prm.leave_subsection();
      throw InputError("--set '" + o + "': no such entry or value not allowed (" +
                       short_message(e) + ")");
    }
    for (; entered > 0; --entered)
      prm.leave_subsection();
  }
}

void write_used_parameters(const dealii::ParameterHandler& prm,
                           const std::filesystem::path& folder,
                           const std::string& stem) {
  write_file_atomically(folder / (stem + ".prm"), [&](std::ostream& out) {
    prm.print_parameters(out, dealii::ParameterHandler::ShortPRM);
  });
  write_file_atomically(folder / (stem + ".json"), [&](std::ostream& out) {
    prm.print_parameters(out, dealii::ParameterHandler::ShortJSON);
  });
}

void print_default_parameters(const dealii::ParameterHandler& prm, std::ostream& out) {
  prm.print_parameters(out, dealii::ParameterHandler::PRM);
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

void ParameterSource::apply(dealii::ParameterHandler& prm) const {
  if (!file.empty())
    parse_parameter_file(prm, file);
  apply_overrides(prm, overrides);
}

std::string ParameterSource::describe() const {
  if (file.empty())
    return overrides.empty() ? "the defaults" : "--set";
  return "parameter file '" + file.string() + "'" + (overrides.empty() ? "" : " or --set");
}

std::string parameters_as_text(const dealii::ParameterHandler& prm) {
  std::ostringstream os;
  prm.print_parameters(os, dealii::ParameterHandler::ShortPRM);
  return os.str();
}

} // namespace common
