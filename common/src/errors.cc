#include "common/errors.h"

namespace common {

std::string location(const std::string& file, std::size_t line, const std::string& column) {
  std::string s = file + ":" + std::to_string(line);
  if (!column.empty())
    s += ", column '" + column + "'";
  return s;
}

std::string printable(const std::string& text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    else
      out += c;
  }
  return out;
}

} // namespace common
