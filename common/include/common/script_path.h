#pragma once
// Where a command finds the python script it runs (figures): the installed tree first,
// <prefix>/bin/brake-judder -> <prefix>/share/brake-judder/<name> (CMake's install rules), then
// the checkout the build tree was configured from (source_tree(), set by CMake on
// common/src/script_path.cc alone). Empty if neither holds the script.
//
// Not __FILE__: a compiler launcher (ccache with CCACHE_BASEDIR) or -fmacro-prefix-map makes it
// a relative path, from which no script is found.
#include <filesystem>
#include <string>

namespace common {

/// The script `name`: <prefix>/share/brake-judder/<name> next to the running executable, else
/// source_tree() / `path_in_source` (e.g. "judder/scripts/plot_judder.py"); empty if neither
/// exists.
std::filesystem::path find_script(const std::string& name,
                                  const std::filesystem::path& path_in_source);

/// The absolute path of the source tree the build was configured from.
std::filesystem::path source_tree();

/// The folder of the running executable (empty if /proc/self/exe cannot be read).
std::filesystem::path executable_folder();

} // namespace common
