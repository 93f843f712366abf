#include "common/errors.h"

namespace common {

std::string location(const std::string& file, std::size_t line, const std::string& column) {
  std::string s = file + ":" + std::to_string(line);
  if (!column.empty())
    s += ", column '" + column + "'";
  return s;
}

} // namespace common
