#pragma once
// The `brake-judder thermal` subcommand.
#include <string>
#include <vector>

namespace fe_thermal {

/// Runs `brake-judder thermal <args>`; returns the process exit status. Throws common::InputError
/// for bad input (main() prints it and exits non-zero).
int thermal_command(const std::vector<std::string>& args);

} // namespace fe_thermal
