#pragma once
// Error types shared by all stages.
//
// Two kinds of checks live in this code base (see docs/architecture.md):
//  - debug-only invariants for the programmer (deal.II's Assert, AssertDimension);
//  - always-on checks for anything a user, a file or the environment can get wrong. Those throw
//    InputError (bad parameter, file or value; the message names the culprit, the value and what
//    was expected) or NumericalError (a solver failed). main() turns them into a message on
//    stderr and a non-zero exit status.
#include <sstream>
#include <stdexcept>
#include <string>

namespace common {

/// Something the user can fix: a parameter out of range, a malformed file, a missing column.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure that the user cannot fix by editing one value (no convergence, ...).
class NumericalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// "file:line" or "file:line, column 'name'" for messages about a location in a text file.
std::string location(const std::string& file, std::size_t line, const std::string& column = "");

/// A value read from a file or the command line as a message can show it: control bytes (a
/// NUL, an escape, C1 controls, ...) and bytes that are not well-formed UTF-8 (Latin-1 text, a
/// cut multi-byte sequence, binary) written as \xNN, so that what the reader saw is visible in
/// the message and the terminal gets no raw bytes; well-formed UTF-8 ("°C", a file name with
/// umlauts) is kept as it is.
std::string printable(const std::string& text);

/// Throws InputError(message) unless cond holds. Always on (also in Release builds).
inline void require(bool cond, const std::string& message) {
  if (!cond)
    throw InputError(message);
}

/// Streams all arguments into one string: common::cat("value ", x, " outside [", a, ", ", b, "]").
template <typename... Args>
std::string cat(const Args&... args) {
  std::ostringstream os;
  os.precision(10);
  (os << ... << args);
  return os.str();
}

} // namespace common
