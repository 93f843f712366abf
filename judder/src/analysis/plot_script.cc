// Locating and running judder/scripts/plot_judder.py. The numbers are computed in C++; the script
// only draws the CSVs, so any failure here is a warning, never an error.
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

// Debian's interpreter first: that is where python3-matplotlib installs (a python3 earlier in
// PATH, e.g. pyenv's, usually lacks it).
std::string python_interpreter() {
  if (const char* env = std::getenv("BRAKE_JUDDER_PYTHON"); env && *env)
    return env;
  std::error_code ec;
  return std::filesystem::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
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
  // Exit status 3 = matplotlib missing (the script says so itself).
  const std::string cmd = shell_quote(python_interpreter()) + " " + shell_quote(script.string()) +
                          " " + shell_quote(mode) + " " + shell_quote(dir.string());
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::cerr << "warning: '" << cmd << "' failed (status " << rc
              << "); PNGs not drawn, the CSVs are complete\n";
    return false;
  }
  return true;
}

} // namespace judder::analysis
