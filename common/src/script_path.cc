#include "common/script_path.h"

#include <system_error>

#ifndef BRAKE_SOURCE_TREE
#error "BRAKE_SOURCE_TREE (the absolute source folder) is set by common/CMakeLists.txt"
#endif

namespace common {

namespace fs = std::filesystem;

fs::path executable_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

fs::path source_tree() { return fs::path(BRAKE_SOURCE_TREE); }

fs::path find_script(const std::string& name, const fs::path& path_in_source) {
  std::error_code ec;
  const fs::path bin = executable_folder();
  if (!bin.empty()) {
    const fs::path installed = bin.parent_path() / "share" / "brake-judder" / name;
    if (fs::exists(installed, ec))
      return installed;
  }
  const fs::path in_source = source_tree() / path_in_source;
  if (fs::exists(in_source, ec))
    return in_source;
  return {};
}

} // namespace common
