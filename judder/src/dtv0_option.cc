#include "judder/dtv0_option.h"

#include "judder/judder_parameters.h"

#include "common/csv_table.h"
#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/text.h"

namespace judder {

void require_dtv0_entries_agree(common::ParameterHandler& prm,
                                const common::Dtv0Input& d,
                                const std::string& given_by,
                                const std::string& parameters,
                                const std::string& remedy_prefix) {
  using S = common::Dtv0Input::Source;
  prm.enter_subsection("Excitation");
  const std::string source = prm.get("DTV0 source"), harmonics = prm.get("DTV0 harmonics"),
                    given_file = prm.get("DTV0 file");
  prm.leave_subsection();
  const std::string d_source = d.source == S::file        ? "file"
                               : d.source == S::harmonics ? "harmonics"
                                                          : "none";
  std::string conflict;
  // "harmonics" is the source's default: only another value is the parameters' own choice.
  if (source != "harmonics" && source != d_source)
    conflict = "Excitation/DTV0 source = " + source;
  else if (source != "file" && harmonics != calibrated_dtv0_harmonics &&
           !(d.source == S::harmonics && harmonics == d.harmonics))
    conflict = "Excitation/DTV0 harmonics = '" + common::printable(harmonics) + "'";
  // Both paths are relative to the working directory; the same file named twice (another
  // spelling, a symbolic link) is no conflict.
  else if (!given_file.empty() && !(d.source == S::file && common::same_file(given_file, d.file)))
    conflict = "Excitation/DTV0 file = '" + common::printable(given_file) + "'";
  if (conflict.empty())
    return;
  const std::string what = d.source == S::file        ? "the file's"
                           : d.source == S::harmonics ? common::shown_value(d.harmonics)
                                                      : std::string("zero");
  throw common::InputError(given_by + " makes the DTV0 " + what +
                           " (Excitation/DTV0 source = " + d_source + "), but " + parameters +
                           " sets " + conflict + ", which it would drop: give the DTV0 once (" +
                           remedy_prefix + " that entry)");
}

void require_thermal_table_entry_agrees(common::ParameterHandler& prm,
                                        const std::filesystem::path& table,
                                        const std::string& given_by,
                                        const std::string& parameters,
                                        const std::string& remedy_prefix) {
  prm.enter_subsection("Excitation");
  const std::string given = common::trim(prm.get("Thermal table"));
  prm.leave_subsection();
  common::require(
      given.empty() || (!table.empty() && common::same_file(given, table)),
      given_by +
          (table.empty() ? " takes no thermal table (DTV_T)" : " gives the thermal table (DTV_T)") +
          ", but " + parameters + " sets Excitation/Thermal table = '" + common::printable(given) +
          "', which it would drop: " +
          (table.empty() ? remedy_prefix + " that entry"
                         : "give the table once (" + remedy_prefix + " that entry)"));
}

void require_dtv_option_agrees(common::ParameterHandler& prm,
                               const std::string& file,
                               const std::string& parameters) {
  require_dtv0_entries_agree(prm, common::Dtv0Input::from_file(file),
                             "--dtv '" + common::printable(file) + "'", parameters,
                             "drop --dtv, or");
}

} // namespace judder
