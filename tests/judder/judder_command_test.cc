// `brake-judder judder` through the executable: outputs of a short run, and bad input -> clear
// message naming the culprit, non-zero exit, nothing written.
#include "../support/python_csv_check.h"
#include "common/atomic_file.h"
#include "common/csv_table.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status;
  std::string err;
};

Result judder(const std::string& args, const std::string& name) {
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "command";
  fs::create_directories(dir);
  const fs::path err = dir / (name + ".stderr");
  const std::string cmd =
      std::string(BRAKE_JUDDER_EXE) + " judder " + args + " > /dev/null 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / "command" / name;
  fs::remove_all(d);
  return d;
}

void write(const fs::path& f, const std::string& text) {
  common::write_file_atomically(f, [&](std::ostream& os) { os << text; });
}

void expect_fails_naming(const std::string& args,
                         const std::string& name,
                         const std::vector<std::string>& culprits) {
  const fs::path out = fresh_dir(name);
  const auto r = judder(args + " --quiet --output " + out.string(), name);
  EXPECT_NE(r.status, 0) << args;
  for (const auto& c : culprits)
    EXPECT_NE(r.err.find(c), std::string::npos) << "message does not name '" << c << "': " << r.err;
  EXPECT_FALSE(fs::exists(out / "timeseries.csv")) << "output left behind for " << args;
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "output left behind for " << args;
}

TEST(JudderCommand, ShortRunWritesSeriesParametersSummaryAndAnalysis) {
  const fs::path out = fresh_dir("short");
  const auto r = judder("--quiet --set \"Stop/Maximum duration=0.5\" --set "
                        "\"Analysis/End time=0.5\" --set \"Analysis/Write PNG=false\" --output " +
                            out.string(),
                        "short");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"timeseries.csv", "parameters.prm", "parameters.json", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_TRUE(fs::is_directory(out / "analysis"));
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["inputs"]["line_pressure_bar"].get<double>(), 45.0, 0);
  EXPECT_TRUE(j["calibrated_inputs"][0]["used_in_this_run"].get<bool>());
  EXPECT_GT(j["figures"]["max_bpv_bar"].get<double>(), 1.0);
  // The header is the first line; P0 and the stop time are in the sidecar.
  std::ifstream ts(out / "timeseries.csv");
  std::string line;
  std::getline(ts, line);
  EXPECT_EQ(line.rfind("time_s,speed_rpm,angle_deg,revolutions,pressure_bar,bpv_bar,torque_Nm,"
                       "btv_Nm,caliper_accel_ms2,mu",
                       0),
            0u)
      << line;
  const auto meta = common::read_csv(out / "timeseries.csv").meta;
  EXPECT_EQ(meta["properties"]["line_pressure_bar"], 45.0);
  EXPECT_EQ(meta["table_format"], "brake-judder-timeseries/1");
  const auto csv = test_support::python_csv_check(
      out, "timeseries.csv analysis/signals.csv analysis/revolutions.csv "
           "analysis/order_map_bpv.csv analysis/waterfall_bpv.csv");
  if (csv.available) {
    EXPECT_EQ(csv.status, 0) << csv.log;
  }
}

TEST(JudderCommand, PrintParametersDocumentsUnitsAndDefaults) {
  const fs::path f = fs::path(BRAKE_TEST_TMP) / "command" / "defaults.prm";
  fs::create_directories(f.parent_path());
  const int rc = std::system(
      (std::string(BRAKE_JUDDER_EXE) + " judder --print-parameters > " + f.string()).c_str());
  ASSERT_EQ(rc, 0);
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  for (const char* s : {"Line pressure", "[bar]", "45", "Inner pad inertia", "9e-7",
                        "DTV0 harmonics", "CALIBRATED", "Velocity variable"})
    EXPECT_NE(ss.str().find(s), std::string::npos) << s;
}

TEST(JudderCommand, OutOfRangeParametersFailNamingTheEntry) {
  expect_fails_naming("--set \"Stop/Line pressure=-5\"", "neg_pressure", {"Line pressure"});
  expect_fails_naming("--set \"Caliper/Inner pad inertia=0\"", "zero_J", {"Inner pad inertia"});
  expect_fails_naming("--set \"Friction/Table alpha=72.746, 72.078, 71.653, 91.169\"", "alpha",
                      {"alpha", "91.169"});
  expect_fails_naming("--set \"Friction/Table D=0.5, 0.4\"", "table_len", {"Table D"});
  expect_fails_naming("--set \"Excitation/DTV0 harmonics=2:abc:0\"", "harm",
                      {"DTV0 harmonics", "2:abc:0"});
  expect_fails_naming("--set \"Stop/Standstill speed=100\" --set \"Stop/Initial speed=50\"",
                      "standstill", {"Standstill speed", "Initial speed"});
  expect_fails_naming("--set \"Integrator/No such entry=1\"", "typo", {"No such entry"});
}

TEST(JudderCommand, MalformedOrShortDtvFileFailsNamingTheFile) {
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "command";
  const fs::path bad = dir / "bad_dtv0.csv", shrt = dir / "short_dtv0.csv";
  std::string text = "angle_deg,radius_mm,inner_um,outer_um\n";
  for (int k = 0; k < 36; ++k)
    text += std::to_string(10 * k) + ",95.7," + (k == 7 ? "x1" : "1.0") + ",1.0\n";
  write(bad, text);
  write(shrt, "angle_deg,radius_mm,inner_um,outer_um\n0,95.7,1,1\n90,95.7,2,2\n180,95.7,1,1\n");
  expect_fails_naming("--dtv " + bad.string(), "bad_dtv", {"bad_dtv0.csv", "inner_um"});
  expect_fails_naming("--dtv " + shrt.string(), "short_dtv", {"short_dtv0.csv"});
  expect_fails_naming("--dtv " + (dir / "missing.csv").string(), "missing_dtv", {"missing.csv"});
}

TEST(JudderCommand, DtvTTableWithWrongShapeOrTimesFailsNamingTheFile) {
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "command";
  const std::string head = "# format = brake-judder-dtvT/1\n# radius_mm = 95.7\n";
  std::string angles = "time_s";
  for (int k = 0; k <= 12; ++k)
    angles += "," + std::to_string(30 * k);
  auto row = [](const std::string& t, int n) {
    std::string r = t;
    for (int k = 0; k < n; ++k)
      r += ",0.5";
    return r + "\n";
  };
  write(dir / "dtvT_short_row.csv", head + angles + "\n" + row("0", 13) + row("0.01", 12));
  write(dir / "dtvT_times.csv",
        head + angles + "\n" + row("0", 13) + row("0.02", 13) + row("0.01", 13));
  expect_fails_naming("--dtvT " + (dir / "dtvT_short_row.csv").string(), "dtvT_shape",
                      {"dtvT_short_row.csv"});
  expect_fails_naming("--dtvT " + (dir / "dtvT_times.csv").string(), "dtvT_times",
                      {"dtvT_times.csv", "time"});
}

TEST(JudderCommand, ThermalTableEntersTheRun) {
  // A 2nd-order DTV_T of 20 um p-p on top of DTV0 raises BPV (Eq. 16), through the executable.
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "command";
  std::string text = "# format = brake-judder-dtvT/1\n# radius_mm = 95.7\ntime_s";
  for (int k = 0; k <= 36; ++k)
    text += "," + std::to_string(10 * k);
  text += "\n";
  for (double t : {0.0, 10.0}) {
    text += std::to_string(t);
    for (int k = 0; k <= 36; ++k)
      text += "," + std::to_string(5 + 10 * std::cos(2 * 10 * k * M_PI / 180));
    text += "\n";
  }
  write(dir / "dtvT_ok.csv", text);
  const fs::path out = fresh_dir("thermal");
  const auto r = judder("--quiet --dtvT " + (dir / "dtvT_ok.csv").string() +
                            " --set \"Stop/Maximum duration=0.4\" --set \"Analysis/End time=0.4\""
                            " --set \"Analysis/Write PNG=false\" --output " +
                            out.string(),
                        "thermal");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["inputs"]["with_thermo_mechanical_coupling"].get<bool>());
  // (46 + 10) / 46 of the cold BPV, within the spline and 3-point averaging effects
  const double bpv = j["figures"]["max_bpv_bar"].get<double>();
  EXPECT_GT(bpv, 6.5 * 1.15);
  EXPECT_LT(bpv, 6.5 * 1.30);
}

} // namespace
