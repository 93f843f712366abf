#include "common/command_line.h"

#include "common/errors.h"
#include "common/file_input_checks.h"
#include "common/mpi_session.h"
#include "common/output_folder.h"
#include "common/text.h"

#include <cctype>
#include <iostream>

namespace common {

CommandLine::CommandLine(const std::vector<std::string>& args,
                         const std::set<std::string>& value_options,
                         const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    if (a == "-h" && flags.count("--help"))
      a = "--help"; // every subcommand's -h is its --help
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.'))) {
      std::string value;
      bool inline_value = false;
      if (const auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
        value = a.substr(eq + 1);
        a = a.substr(0, eq);
        inline_value = true;
      }
      if (flags.count(a)) {
        if (inline_value)
          throw InputError("option '" + a + "' takes no value");
        flags_.insert(a);
      } else if (value_options.count(a)) {
        if (!inline_value) {
          if (i + 1 >= args.size())
            throw InputError("option '" + a + "' needs a value");
          value = args[++i];
        }
        // An output folder in the one form the folder code works with ("jt/." is "jt").
        if (a == "--output" || a == "--record")
          value = output_folder_argument(value, a).string();
        // Only --set may repeat: a second --output (or --dtv ...) would win without a word.
        if (a != "--set" && values_.count(a))
          throw InputError("option '" + a + "' is given twice ('" + printable(values_[a].front()) +
                           "' and '" + printable(value) + "'): give it once");
        values_[a].push_back(value);
      } else {
        std::string known;
        for (const auto& o : value_options)
          known += " " + o;
        for (const auto& o : flags)
          known += " " + o;
        throw InputError("unknown option " + shown_value(a) + " (this command knows:" + known +
                         ")");
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::string CommandLine::value(const std::string& option, const std::string& fallback) const {
  const auto it = values_.find(option);
  return it == values_.end() ? fallback : it->second.back();
}

std::vector<std::string> CommandLine::values(const std::string& option) const {
  const auto it = values_.find(option);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

void CommandLine::require_at_most_positional(std::size_t n, const std::string& usage) const {
  if (positional_.size() <= n)
    return;
  // The usage texts begin with "usage:" themselves; no second one in front.
  const bool titled = usage.rfind("usage:", 0) == 0;
  throw InputError(cat("too many arguments ('", printable(positional_[n]), "'): at most ", n,
                       n == 1 ? " positional argument" : " positional arguments", "\n\n",
                       titled ? "" : "usage: ", usage));
}

void CommandLine::require_files(const std::vector<std::string>& options) const {
  for (const auto& o : options)
    for (const auto& v : values(o))
      require_regular_file(v, o);
}

ParameterSource parameter_source(const CommandLine& cl) {
  ParameterSource source;
  if (!cl.positional().empty())
    source.file = cl.positional().front();
  source.overrides = cl.values("--set");
  return source;
}

std::optional<int> answer_help_or_print_parameters(const CommandLine& cl,
                                                   const std::string& usage,
                                                   const DeclareParameters& declare,
                                                   bool positional_is_parameter_file) {
  if (cl.flag("--help")) {
    std::cout << usage;
    if (!usage.empty() && usage.back() != '\n')
      std::cout << '\n';
    return 0;
  }
  if (cl.flag("--print-parameters")) {
    // Alone: the documented defaults. With a parameter file or --set: the parameters as they
    // resolve (the file read and checked, then --set), which is what `judder my.prm
    // --print-parameters` asks for; before, the file was ignored and the defaults printed, even
    // for a file that did not exist.
    ParameterSource source;
    if (positional_is_parameter_file && !cl.positional().empty())
      source.file = cl.positional().front();
    source.overrides = cl.values("--set");
    common::ParameterHandler prm;
    declare_and_apply(prm, declare, source);
    // Under mpirun every rank runs the command: one copy of the file, not N interleaved.
    if (mpi::rank() == 0)
      print_default_parameters(prm, std::cout);
    return 0;
  }
  return std::nullopt;
}

void declare_and_apply(common::ParameterHandler& prm,
                       const DeclareParameters& declare,
                       const ParameterSource& source) {
  declare(prm);
  source.apply(prm);
}

} // namespace common
