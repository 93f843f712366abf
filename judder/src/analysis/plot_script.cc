// Locating and running judder/scripts/plot_judder.py. The numbers are computed in C++; the script
// only draws the CSVs. A missing script or matplotlib is a warning; a script that fails or is
// interrupted is an error (common::run_plot_script): figures asked for are part of the results.
#include "common/child_process.h"
#include "common/script_path.h"
#include "judder/analysis/run_analysis.h"

#include <cstdlib>
#include <iostream>
#include <system_error>

namespace judder::analysis {

std::filesystem::path plot_script_path() {
  std::error_code ec;
  if (const char* env = std::getenv("BRAKE_JUDDER_PLOT_SCRIPT"); env && *env)
    return std::filesystem::exists(env, ec) ? std::filesystem::path(env) : std::filesystem::path();
  return common::find_script("plot_judder.py", "judder/scripts/plot_judder.py");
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
  // The script's output goes to a log beside the figures (it names the staging folder, which
  // is not where the results end up): removed when it worked, kept when it failed.
  const std::filesystem::path log = dir / "plot.log";
  const bool drawn = common::run_plot_script(script, {mode, dir.string()}, log);
  std::error_code ec;
  std::filesystem::remove(log, ec);
  if (!drawn) {
    std::cerr << "warning: python3-matplotlib missing; PNGs of " << dir.string()
              << " not drawn, the CSVs are complete\n";
    return false;
  }
  return true;
}

} // namespace judder::analysis
