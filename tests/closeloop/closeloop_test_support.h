#pragma once
// Shared by the closeloop command-line tests: run the built executable with a log, read files,
// and the synth -> close-loop round of the acceptance tests.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace closeloop_test {

namespace fs = std::filesystem;

struct ExeResult {
  int status;         ///< exit status (-1: did not exit normally)
  std::string output; ///< stdout and stderr
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `brake-judder <args>`, its output logged to BRAKE_TEST_TMP/<log_name>.log.
inline ExeResult run_exe(const std::string& args, const std::string& log_name) {
  const fs::path log = fs::path(BRAKE_TEST_TMP) / (log_name + ".log");
  fs::create_directories(log.parent_path());
  const std::string cmd =
      std::string(BRAKE_JUDDER_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
}

/// The acceptance round: `synth` with synth_args into <folder>/run, then `close-loop --fast`
/// (no plots) with loop_args into <folder>/loop; returns its summary.json (null if missing).
/// Both commands must exit 0.
inline nlohmann::json synth_and_close(const fs::path& folder,
                                      const std::string& synth_args,
                                      const std::string& loop_args) {
  const fs::path run = folder / "run";
  fs::remove_all(folder);
  const std::string tag = folder.filename().string();
  const ExeResult s = run_exe("synth --output " + run.string() + synth_args, tag + "-synth");
  EXPECT_EQ(s.status, 0) << s.output;
  const fs::path out = folder / "loop";
  const ExeResult c = run_exe("close-loop " + run.string() + " --output " + out.string() +
                                  " --fast --quiet --set \"Close loop/Plots=false\" " + loop_args,
                              tag + "-loop");
  EXPECT_EQ(c.status, 0) << c.output;
  std::ifstream in(out / "summary.json");
  nlohmann::json j;
  if (in)
    in >> j;
  return j;
}

/// The fitted value of an added effect's parameter (summary.json "added"[i]).
inline double fitted(const nlohmann::json& added, const std::string& parameter) {
  return added["parameters"][parameter]["value"].get<double>();
}

} // namespace closeloop_test
