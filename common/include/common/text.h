#pragma once
// Text as the project's inputs bring it and its messages show it: UTF-8 (names, descriptions,
// column headers; one decoder for the escaping of what is shown, common::printable, and for
// counting characters), and a value quoted in an error message.
#include <cstddef>
#include <string>

namespace common {

/// The length in bytes of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlong
/// form, no surrogate, nothing above U+10FFFF); 0 if the bytes there are not one (a
/// continuation byte alone, a cut sequence, Latin-1, binary). Pre: i < text.size().
std::size_t utf8_sequence_length(const std::string& text, std::size_t i);

/// The number of characters in text: each well-formed UTF-8 sequence counts one, and so does
/// each byte that is not part of one (printable shows it as one escape, \xNN).
std::size_t utf8_length(const std::string& text);

/// A value as an error message quotes it: 'text' escaped (printable), and one longer than
/// max_bytes cut there, "'abc...' (100000 characters)" (a 100 kB value was echoed whole).
std::string shown_value(const std::string& text, std::size_t max_bytes = 60);

} // namespace common
