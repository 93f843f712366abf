#include "common/errors.h"

#include "common/text.h"

#include <string_view>

namespace common {

std::string location(const std::string& file, std::size_t line, const std::string& column) {
  // The column name comes from the file: escaped here, where it is still a std::string (an
  // exception's what() ends at the first NUL byte, which a UTF-16 header is full of).
  std::string s = printable(file) + ":" + std::to_string(line);
  if (!column.empty())
    s += ", column '" + printable(column) + "'";
  return s;
}

std::string printable(const std::string& text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  const auto escape = [&](unsigned char u) {
    out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u < 0x80) {
      if (u < 0x20 || u == 0x7f)
        escape(u);
      else
        out += text[i];
      ++i;
      continue;
    }
    const std::size_t n = utf8_sequence_length(text, i);
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
    // C1 control characters (U+0080..U+009F, encoded c2 80..c2 9f) are controls too, and so are
    // the Unicode bidirectional controls, which reorder what a terminal or a viewer shows after
    // them (a right-to-left override U+202E displays "abc\u202edcba" as "abcabcd"): U+061C
    // (d8 9c), U+200E/U+200F (e2 80 8e/8f), U+202A..U+202E (e2 80 aa..ae), U+2066..U+2069
    // (e2 81 a6..a9).
    const bool control = (n == 2 && u == 0xc2 && b(1) <= 0x9f) ||
                         (n == 2 && u == 0xd8 && b(1) == 0x9c) ||
                         (n == 3 && u == 0xe2 && b(1) == 0x80 &&
                          (b(2) == 0x8e || b(2) == 0x8f || (b(2) >= 0xaa && b(2) <= 0xae))) ||
                         (n == 3 && u == 0xe2 && b(1) == 0x81 && b(2) >= 0xa6 && b(2) <= 0xa9);
    if (n == 0) {
      escape(u); // not UTF-8 (Latin-1, a cut sequence, binary): the byte as \xNN
      ++i;
    } else if (control) {
      for (std::size_t k = 0; k < n; ++k)
        escape(b(k));
      i += n;
    } else {
      out.append(text, i, n); // a readable character: "°C", "Müller"
      i += n;
    }
  }
  return out;
}

std::string markdown_text(const std::string& text) {
  const std::string shown = printable(text);
  std::string out;
  out.reserve(shown.size());
  for (const char c : shown) {
    if (std::string_view("\\`*_[]<>|~#&$").find(c) != std::string_view::npos)
      out += '\\';
    out += c;
  }
  return out;
}

} // namespace common
