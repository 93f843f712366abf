#pragma once
// UTF-8 as the project's text inputs use it (names, descriptions, column headers): one decoder
// for the escaping of what is shown (common::printable) and for counting characters.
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

} // namespace common
