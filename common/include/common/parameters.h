#pragma once
// Helpers around common::ParameterHandler (common/parameter_handler.h), the one way parameters
// enter the program.
//
// Each stage declares its entries once (declare_entry with a Patterns:: range and a help text
// that starts with the unit in brackets, e.g. "[bar] Applied line pressure ..."), parses them
// from a .prm or .json file (chosen by extension) and writes what it actually used next to its
// results. Typos and out-of-range values are errors naming file, line and entry.
#include "common/parameter_handler.h"

#include <filesystem>
#include <string>
#include <vector>

namespace common {

/// Parses a .prm or .json parameter file into prm. Throws InputError naming the file, the line
/// (for .prm) and the offending entry or value.
/// A .json file must be strict JSON (common/json_file.h: no duplicate key, no number beyond a
/// double, nesting <= 32) with an object at the top; a .prm file may not use 'include' nor set
/// one entry twice. A file that sets no entry at all is legal but suspicious: a
/// warning on stderr says the defaults are used.
void parse_parameter_file(ParameterHandler& prm, const std::filesystem::path& file);
/// The same on text already in memory; `name` (its extension chooses .prm or .json) is used in
/// messages.
void parse_parameter_text(ParameterHandler& prm,
                          const std::string& text,
                          const std::string& name);

/// Applies "Subsection/Sub/Entry=value" overrides (command line --set). Throws InputError if the
/// entry does not exist, the value does not match its pattern, or one entry is set twice in the
/// list (as a .prm file may not set one entry twice).
void apply_overrides(ParameterHandler& prm, const std::vector<std::string>& overrides);

/// The entry an override sets, "Subsection/Sub/Entry" with blanks around each part trimmed (so
/// that "Stop / Line pressure=1" and "Stop/Line pressure=2" name one entry).
std::string override_key(const std::string& override_text);

/// A stage's own parameters as its user gave them: a parameter file (may be empty: the stage's
/// defaults) and "Section/Entry=value" overrides applied after it (--set, or a case file's
/// <Stage>/Overrides). The typed inputs a program sets (common::StopConditions, files) are not
/// in here: they are fields of the stage's Inputs.
struct ParameterSource {
  std::filesystem::path file;
  std::vector<std::string> overrides;
  /// How messages name it when not "parameter file 'x' or --set" (under `run`: the case's
  /// "Judder/Parameter file 'x.prm' or Judder/Overrides", whose file the stage reads as a copy).
  std::string name;

  /// Parses the file (if any) and applies the overrides.
  void apply(ParameterHandler& prm) const;
  /// How messages name it: `name` if set, else "parameter file 'x.prm' or --set", "--set",
  /// "the defaults".
  std::string describe() const;
};

/// The parameters as short .prm text (deal.II's ShortPRM layout) (no help): the echo a fingerprint is taken of.
std::string parameters_as_text(const ParameterHandler& prm);

/// Writes prm as <stem>.prm and <stem>.json into folder (atomically): the parameters a run
/// actually used, so that the run can be reproduced from its output folder.
void write_used_parameters(const ParameterHandler& prm,
                           const std::filesystem::path& folder,
                           const std::string& stem);

/// Prints the documented default parameter file (every entry with help text) to out.
void print_default_parameters(const ParameterHandler& prm, std::ostream& out);

/// Splits "a, b, c" into doubles (blank text: the empty list); InputError naming `what` if an
/// element is not a number or is empty ("45,,35", a trailing comma), naming its position.
std::vector<double> parse_double_list(const std::string& text, const std::string& what);

} // namespace common
