#pragma once
// A minimal command-line parser for the subcommands of `brake-judder`.
//
//   brake-judder judder case.prm --output out/ --set "Stop/Initial speed=1000" --print-parameters
//
// Positional arguments, options that take one value (may repeat: the values are collected) and
// flags. An option the subcommand did not declare is an InputError naming it. "-h" is "--help"
// wherever the subcommand declares --help. The values of --output and --record are output
// folders, normalised by common::output_folder_argument ("jt/." is "jt"; "jt/.." is refused).
#include "common/parameters.h"

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace common {

class CommandLine {
public:
  /// value_options and flags include the leading dashes, e.g. {"--output", "--set"}.
  CommandLine(const std::vector<std::string>& args,
              const std::set<std::string>& value_options,
              const std::set<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool has(const std::string& option) const { return values_.count(option) > 0; }
  /// Last value given for option, or fallback.
  std::string value(const std::string& option, const std::string& fallback = "") const;
  /// All values given for a repeatable option (in order).
  std::vector<std::string> values(const std::string& option) const;
  /// InputError unless at most n positional arguments were given.
  void require_at_most_positional(std::size_t n, const std::string& usage) const;
  /// InputError, before any work, unless every value given for these file options is a
  /// regular file after resolving symbolic links (common::require_regular_file: a FIFO, a
  /// directory, a device or a link loop is named with the option and the path).
  void require_files(const std::vector<std::string>& options) const;

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_;
  std::set<std::string> flags_;
};

/// A stage command's own parameters: its parameter file (the one positional argument, if
/// given) and the --set overrides, as the stage's Inputs take them.
ParameterSource parameter_source(const CommandLine& cl);

/// How a command declares its parameters (e.g. JudderStage::declare_parameters).
using DeclareParameters = std::function<void(common::ParameterHandler&)>;

/// The preamble every subcommand shares, in one order: -h/--help prints `usage`;
/// --print-parameters prints the parameters that `declare` gives, documented (on the first MPI
/// rank only, when MPI runs): the defaults, or, with a parameter file (the first positional
/// argument, unless positional_is_parameter_file is false) or --set, the values they resolve to
/// (an invalid file or --set is an error). Returns the exit status (0) when one of them was
/// given, else nothing: the command goes on with its input.
std::optional<int> answer_help_or_print_parameters(const CommandLine& cl,
                                                   const std::string& usage,
                                                   const DeclareParameters& declare,
                                                   bool positional_is_parameter_file = true);

/// Declares the command's parameters into `prm` and applies `source` (its file, then --set):
/// every value checked against its pattern, an InputError naming the file or the --set.
void declare_and_apply(common::ParameterHandler& prm,
                       const DeclareParameters& declare,
                       const ParameterSource& source);

} // namespace common
