#pragma once
// Shared by the closeloop command-line tests: run the built executable with a log, read files,
// and the synth -> close-loop round of the acceptance tests.
#include "closeloop/measured_run.h"
#include "common/errors.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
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

/// A measured-run folder d (emptied first) of run.json, channels.csv and a dtv0.csv at 95.7 mm,
/// for the reader's tests: inner 11, 9, 11, 9, ... um and outer 1 um at 30 deg steps, a DTV of
/// 2 um peak-to-peak (a thickness that does not vary is a zero DTV0, which the reader warns of).
inline std::string uniform_dtv0() {
  std::string s = "angle_deg,radius_mm,inner_um,outer_um\n";
  for (int a = 0; a < 360; a += 30)
    s += std::to_string(a) + ",95.7," + (a % 60 == 0 ? "11" : "9") + ",1\n";
  return s;
}
inline fs::path
write_run_folder(const fs::path& d, const std::string& json, const std::string& channels) {
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "run.json") << json;
  std::ofstream(d / "channels.csv") << channels;
  std::ofstream(d / "dtv0.csv") << uniform_dtv0();
  return d;
}

/// The small stop of the reader tests, run.json: 600 rpm -> 0 at 40 bar and 50 °C, 500 Hz, one
/// thermocouple temp_inner_C on the inner face at 95.7 mm; inertia_kgm2 declared when given (its
/// text, e.g. "16.3"), disc_angle_at_t0_deg 0 unless angle_at_t0 is false. The tests edit the
/// text with replace(), so its layout is part of the interface.
inline std::string small_stop_json(const std::string& name,
                                   const std::string& inertia_kgm2 = "",
                                   bool angle_at_t0 = true) {
  std::string s = "{\n  \"format\": \"brake-dyno-run/1\",\n  \"name\": \"" + name +
                  "\",\n  \"initial_speed_rpm\": 600.0,\n  \"line_pressure_bar\": 40.0,\n"
                  "  \"initial_disc_temperature_C\": 50.0,\n";
  if (!inertia_kgm2.empty())
    s += "  \"inertia_kgm2\": " + inertia_kgm2 + ",\n";
  s += "  \"sample_rate_Hz\": 500.0,\n";
  if (angle_at_t0)
    s += "  \"disc_angle_at_t0_deg\": 0.0,\n";
  return s + "  \"thermocouples\": [{\"channel\": \"temp_inner_C\", \"face\": \"inner\", "
             "\"radius_mm\": 95.7,\n                     \"angle_deg\": 0.0}]\n}\n";
}

/// Its channels.csv: 600 rpm -> 0 in 2 s (300 rpm/s) at 40 bar and 500 N m while the disc turns,
/// sampled at 500 Hz to 2.4 s; temp_inner_C reads temp_start_C + 20 K/s t to 2 s (a soaked disc
/// warming up); the pressure, and nothing else, is 0 before t_pressure.
inline std::string small_stop_channels(double temp_start_C = 50.0, double t_pressure = 0.0) {
  std::ostringstream os;
  os.precision(12);
  os << "time_s,speed_rpm,pressure_bar,torque_Nm,temp_inner_C\n";
  for (int k = 0; k * 0.002 <= 2.4 + 1e-12; ++k) {
    const double t = k * 0.002;
    const double n = std::max(0.0, 600.0 - 300.0 * t);
    os << t << "," << n << "," << (n > 0 && t >= t_pressure - 1e-12 ? 40.0 : 0.0) << ","
       << (n > 0 ? 500.0 : 0.0) << "," << temp_start_C + 20.0 * std::min(t, 2.0) << "\n";
  }
  return os.str();
}

/// The cheap measured run of the command tests: `synth` of a 300 rpm stop at 1 kHz into `run`.
inline ExeResult synth_small_run(const fs::path& run, const std::string& log_name) {
  return run_exe("synth --quiet --set 'Stop/Initial speed=300' --set 'Measured run/Model output "
                 "rate=4000' --set 'Measured run/Sample rate=1000' --output " +
                     run.string(),
                 log_name);
}

/// run.json of the run folder `run`, edited in place by `edit`.
inline void edit_run_json(const fs::path& run, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j;
  {
    std::ifstream in(run / "run.json");
    in >> j;
  }
  edit(j);
  std::ofstream(run / "run.json") << j.dump(2);
}

/// `close-loop <run> --output <out> --fast --quiet` with effect (a) only, no plots, and `extra`.
inline ExeResult close_loop_fast(const fs::path& run,
                                 const fs::path& out,
                                 const std::string& log_name,
                                 const std::string& extra = "") {
  return run_exe("close-loop " + run.string() + " --output " + out.string() +
                     " --fast --quiet --effects a --set 'Close loop/Plots=false' " + extra,
                 log_name);
}

/// The messages, one a line (a failure's context).
inline std::string all(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += x + "\n";
  return s;
}

/// The InputError MeasuredRun::read(d) throws (a test failure if it reads).
inline std::string read_error(const fs::path& d) {
  try {
    (void)closeloop::MeasuredRun::read(d);
  } catch (const common::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "reading " << d << " did not fail";
  return "";
}

/// s with the first `from` replaced by `to` (a test failure if there is none).
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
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

/// A message that must contain a fragment.
#define EXPECT_HAS(msg, fragment)                                                                  \
  EXPECT_NE(std::string(msg).find(fragment), std::string::npos)                                    \
      << "message '" << (msg) << "' lacks '" << (fragment) << "'"
