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
/// NUL, an escape, C1 controls, ...), the Unicode bidirectional controls (U+061C, U+200E,
/// U+200F, U+202A..U+202E, U+2066..U+2069: they reorder the text shown after them) and bytes
/// that are not well-formed UTF-8 (Latin-1 text, a cut multi-byte sequence, binary) written as
/// \xNN (each byte), so that what the reader saw is visible in the message and the terminal gets
/// no raw bytes; other well-formed UTF-8 ("°C", a file name with umlauts) is kept as it is.
std::string printable(const std::string& text);

/// Free text (a run's name, a file name, a warning) as a Markdown document shows it literally:
/// printable(text), with each ASCII character Markdown (GitHub's, with tables and math) gives a
/// meaning backslash-escaped: \ ` * _ [ ] < > | ~ # & $. In a table cell the escaped '|' does
/// not start a new cell; '<' cannot open an HTML tag, '`' a code span, '$' inline math. Not for
/// text inside a code span (where a backslash is shown as it is).
std::string markdown_text(const std::string& text);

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
