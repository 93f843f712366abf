#pragma once
// The `brake-judder mesh` subcommand.
#include <string>
#include <vector>

namespace mesher {

/// Runs `brake-judder mesh <args>`; returns the process exit status. Throws common::InputError
/// for bad input (main() prints it and exits non-zero).
int mesh_command(const std::vector<std::string>& args);

} // namespace mesher
