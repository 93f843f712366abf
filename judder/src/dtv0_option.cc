#include "judder/dtv0_option.h"

#include "judder/judder_parameters.h"

#include "common/errors.h"

#include <filesystem>

namespace judder {

void require_dtv_option_agrees(common::ParameterHandler& prm,
                               const std::string& file,
                               const std::string& parameters) {
  std::string default_harmonics;
  {
    common::ParameterHandler d;
    JudderRunParameters::declare(d);
    d.enter_subsection("Excitation");
    default_harmonics = d.get("DTV0 harmonics");
    d.leave_subsection();
  }
  prm.enter_subsection("Excitation");
  const std::string source = prm.get("DTV0 source"), harmonics = prm.get("DTV0 harmonics"),
                    given_file = prm.get("DTV0 file");
  prm.leave_subsection();
  std::string conflict;
  if (source == "none")
    conflict = "Excitation/DTV0 source = none";
  else if (source != "file" && harmonics != default_harmonics)
    conflict = "Excitation/DTV0 harmonics = '" + common::printable(harmonics) + "'";
  else if (!given_file.empty() && std::filesystem::path(given_file).lexically_normal() !=
                                      std::filesystem::path(file).lexically_normal())
    conflict = "Excitation/DTV0 file = '" + common::printable(given_file) + "'";
  common::require(conflict.empty(),
                  "--dtv '" + common::printable(file) +
                      "' makes the DTV0 the file's (Excitation/DTV0 source = file), but " +
                      parameters + " sets " + conflict +
                      ", which it would drop: give the DTV0 once (drop --dtv, or that entry)");
}

} // namespace judder
