#pragma once
// The `brake-judder judder` subcommand.
#include <string>
#include <vector>

namespace judder {

/// Runs `brake-judder judder <args>`; returns the process exit status. Throws common::InputError
/// for bad input (main() prints it and exits non-zero).
int judder_command(const std::vector<std::string>& args);

} // namespace judder
