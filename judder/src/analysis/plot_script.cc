// Locating and running judder/scripts/plot_judder.py. The numbers are computed in C++; the script
// only draws the CSVs. A missing script or matplotlib is a warning; a script that fails or is
// interrupted is an error (common::run_plot_script): figures asked for are part of the results.
#include "common/child_process.h"
#include "judder/analysis/run_analysis.h"

#include <cstdlib>
#include <iostream>
#include <system_error>

#include <unistd.h>

namespace judder::analysis {

namespace {
// This file lives in <source>/judder/src/analysis/; CMake compiles it with its absolute path, so
// a build tree finds the script of the checkout it was built from without any configuration.
std::filesystem::path script_in_source_tree() {
  const std::filesystem::path here(__FILE__);
  if (!here.is_absolute())
    return {};
  return here.parent_path().parent_path().parent_path() / "scripts" / "plot_judder.py";
}

std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

} // namespace

std::filesystem::path plot_script_path() {
  std::error_code ec;
  if (const char* env = std::getenv("BRAKE_JUDDER_PLOT_SCRIPT"); env && *env)
    return std::filesystem::exists(env, ec) ? std::filesystem::path(env) : std::filesystem::path();
  for (const auto& p : {script_in_source_tree(),
                        executable_dir() / ".." / "share" / "brake-judder" / "plot_judder.py"})
    if (!p.empty() && std::filesystem::exists(p, ec))
      return p;
  return {};
}

bool run_plot_script(const std::string& mode, const std::filesystem::path& dir) {
  const std::filesystem::path script = plot_script_path();
  if (script.empty()) {
    std::cerr << "warning: plot_judder.py not found (set BRAKE_JUDDER_PLOT_SCRIPT); PNGs of "
              << dir.string() << " not drawn, the CSVs are complete\n";
    return false;
  }
  // Exit status 3 = matplotlib missing (the script says so itself): a warning. Any other failure
  // (or an interruption) is an error: figures that were asked for are part of the results.
  if (!common::run_plot_script(script, {mode, dir.string()})) {
    std::cerr << "warning: python3-matplotlib missing; PNGs of " << dir.string()
              << " not drawn, the CSVs are complete\n";
    return false;
  }
  return true;
}

} // namespace judder::analysis
