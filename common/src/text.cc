#include "common/text.h"

#include "common/errors.h"

namespace common {

std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf; // the allowed range of the second byte
  if (b0 >= 0xc2 && b0 <= 0xdf)
    n = 2;
  else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3;
    if (b0 == 0xe0)
      lo = 0xa0; // overlong
    if (b0 == 0xed)
      hi = 0x9f; // surrogates
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4;
    if (b0 == 0xf0)
      lo = 0x90; // overlong
    if (b0 == 0xf4)
      hi = 0x8f; // above U+10FFFF
  } else {
    return 0; // a continuation byte alone, 0xc0/0xc1 (overlong), 0xf5..0xff
  }
  if (i + n > text.size())
    return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi)
    return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf)
      return 0;
  return n;
}

std::size_t utf8_length(const std::string& text) {
  std::size_t characters = 0;
  for (std::size_t i = 0; i < text.size(); ++characters) {
    const std::size_t n = utf8_sequence_length(text, i);
    i += n == 0 ? 1 : n;
  }
  return characters;
}

std::string shown_value(const std::string& text, std::size_t max_bytes) {
  if (text.size() <= max_bytes)
    return "'" + printable(text) + "'";
  return "'" + printable(text.substr(0, max_bytes)) + "...' (" + std::to_string(utf8_length(text)) +
         " characters)";
}

} // namespace common
