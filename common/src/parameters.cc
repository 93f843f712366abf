#include "common/parameters.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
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

void parse_parameter_file(dealii::ParameterHandler& prm, const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw InputError("parameter file '" + file.string() + "' does not exist");
  const auto ext = file.extension().string();
  if (ext != ".prm" && ext != ".json")
    throw InputError("parameter file '" + file.string() +
                     "': unknown extension, expected .prm or .json");
  try {
    prm.parse_input(file.string(), "", /*skip_undefined=*/false);
  } catch (const dealii::ExceptionBase& e) {
    throw InputError("parameter file '" + file.string() + "': " + short_message(e));
  } catch (const std::exception& e) {
    throw InputError("parameter file '" + file.string() + "': " + e.what());
  }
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
                           const std::filesystem::path& folder, const std::string& stem) {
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
    if (end == f.c_str() || *end != '\0' || !std::isfinite(v))
      throw InputError(what + ": '" + f + "' is not a number (in list '" + text + "')");
    out.push_back(v);
  }
  return out;
}

} // namespace common
