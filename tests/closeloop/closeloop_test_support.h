#pragma once
// Shared by the closeloop command-line tests: run the built executable with a log, read files,
// and the synth -> close-loop round of the acceptance tests.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

/// The fitted value of an added effect's parameter (summary.json "added"[i]); a per-run
/// parameter ("name[run]") is found by its name (the first run's).
inline double fitted(const nlohmann::json& added, const std::string& parameter) {
  for (auto it = added["parameters"].begin(); it != added["parameters"].end(); ++it)
    if (it.key() == parameter || it.key().rfind(parameter + "[", 0) == 0)
      return it.value()["value"].get<double>();
  ADD_FAILURE() << "no parameter " << parameter << " in " << added.dump();
  return NAN;
}
inline double fitted_sigma(const nlohmann::json& added, const std::string& parameter) {
  for (auto it = added["parameters"].begin(); it != added["parameters"].end(); ++it)
    if (it.key() == parameter || it.key().rfind(parameter + "[", 0) == 0)
      return it.value()["sigma"].is_null() ? INFINITY : it.value()["sigma"].get<double>();
  return NAN;
}

/// The added effect named `effect` in summary.json, or null.
inline nlohmann::json added_effect(const nlohmann::json& summary, const std::string& effect) {
  for (const auto& a : summary["added"])
    if (a["effect"] == effect)
      return a;
  return nlohmann::json();
}

/// A campaign: `synth` once per entry of run_args (each with common_args) into
/// <folder>/run<k>, then one `close-loop --fast` over all of them into <folder>/loop.
inline nlohmann::json synth_campaign_and_close(const fs::path& folder,
                                               const std::string& common_args,
                                               const std::vector<std::string>& run_args,
                                               const std::string& loop_args = "") {
  fs::remove_all(folder);
  const std::string tag = folder.filename().string();
  std::string runs;
  for (std::size_t k = 0; k < run_args.size(); ++k) {
    const fs::path run = folder / ("run" + std::to_string(k + 1));
    const ExeResult s = run_exe("synth --output " + run.string() + common_args + run_args[k] +
                                    " --set \"Measured run/Name=run" + std::to_string(k + 1) + "\"",
                                tag + "-synth" + std::to_string(k + 1));
    EXPECT_EQ(s.status, 0) << s.output;
    runs += " " + run.string();
  }
  const fs::path out = folder / "loop";
  const ExeResult c = run_exe("close-loop" + runs + " --output " + out.string() +
                                  " --fast --quiet --set \"Close loop/Plots=false\" " + loop_args,
                              tag + "-loop");
  EXPECT_EQ(c.status, 0) << c.output;
  std::ifstream in(out / "summary.json");
  nlohmann::json j;
  if (in)
    in >> j;
  return j;
}

} // namespace closeloop_test
