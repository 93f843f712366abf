// Hostile measured runs (docs/hardening.md): what the reader and close-loop used to accept or
// report unclearly is now a clear error naming file, line/key and value, or a warning saying why.
#include "closeloop/measured_run.h"
#include "closeloop/run_requirements.h"
#include "closeloop_test_support.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using closeloop::MeasuredRun;
using closeloop_test::read_error;
using closeloop_test::replace;
using closeloop_test::run_exe;
using closeloop_test::slurp;

namespace {

const char* run_json = R"({
  "format": "brake-dyno-run/1",
  "name": "hostile",
  "initial_speed_rpm": 600.0,
  "line_pressure_bar": 40.0,
  "initial_disc_temperature_C": 50.0,
  "sample_rate_Hz": 500.0,
  "disc_angle_at_t0_deg": 0.0
}
)";

// A complete stop: 600 rpm -> 0 in 2 s at 40 bar, then the pressure released; 500 Hz.
std::string channels(double t_end = 2.4, double pressure = 40.0) {
  std::ostringstream os;
  os.precision(10);
  os << "time_s,speed_rpm,pressure_bar,torque_Nm\n";
  for (int k = 0; k * 0.002 <= t_end + 1e-12; ++k) {
    const double t = k * 0.002;
    const double n = std::max(0.0, 600.0 - 300.0 * t);
    os << t << "," << n << "," << (n > 0 ? pressure : 0.0) << "," << (n > 0 ? 500.0 : 0.0) << "\n";
  }
  return os.str();
}

fs::path make_run(const std::string& name,
                  const std::string& json = run_json,
                  const std::string& ch = channels()) {
  return closeloop_test::write_run_folder(fs::path(BRAKE_TEST_TMP) / "hostile_runs" / name, json,
                                          ch);
}

} // namespace

TEST(HostileRuns, ACompleteStopReadsWithoutWarnings) {
  const MeasuredRun run = MeasuredRun::read(make_run("complete"));
  EXPECT_TRUE(run.warnings().empty()) << run.warnings().front();
  EXPECT_NO_THROW(closeloop::require_usable_for_close_loop(run, make_run("complete"), 3));
}

TEST(HostileRuns, DuplicateKeyInRunJsonIsAnErrorNamingTheKey) {
  const auto m = read_error(
      make_run("duplicate", replace(run_json, "\"name\": \"hostile\",",
                                    "\"name\": \"hostile\",\n  \"line_pressure_bar\": 45.0,")));
  EXPECT_HAS(m, "run.json");
  EXPECT_HAS(m, "key 'line_pressure_bar' appears twice");
}

TEST(HostileRuns, NumberBeyondADoubleInRunJsonNamesFileLineAndColumn) {
  const auto m = read_error(make_run("overflow", replace(run_json, "600.0", "1e999")));
  EXPECT_HAS(m, "run.json: line 4, column");
  EXPECT_HAS(m, "'1e999' does not fit a double");
}

TEST(HostileRuns, DeeplyNestedRunJsonIsRefusedNamingTheDepth) {
  const std::string deep =
      "\"x\": " + std::string(5000, '[') + std::string(5000, ']') + ",\n  \"name\"";
  const auto m = read_error(make_run("nested", replace(run_json, "\"name\"", deep)));
  EXPECT_HAS(m, "run.json");
  EXPECT_HAS(m, "nested more than 64 deep at 'x");
}

TEST(HostileRuns, AnAbsurdSampleIsAnErrorNamingLineColumnAndRange) {
  std::string ch = channels();
  ch = replace(ch, "\n0.01,597,40,", "\n0.01,597,1e308,");
  const auto m = read_error(make_run("huge_pressure", run_json, ch));
  EXPECT_HAS(m, "channels.csv:7, column 'pressure_bar'");
  EXPECT_HAS(m, "value 1e+308 bar outside the plausible range [0, 2000]");
}

TEST(HostileRuns, ARunCutHalfWayThroughTheStopWarns) {
  const MeasuredRun run = MeasuredRun::read(make_run("cut", run_json, channels(1.0)));
  ASSERT_EQ(run.warnings().size(), 1u);
  EXPECT_HAS(run.warnings().front(), "ends at t = 1 s with the disc at 300 rpm (50 %");
  EXPECT_HAS(run.warnings().front(), "the stop is incomplete");
}

TEST(HostileRuns, TwoDataRowsAreTooFewForCloseLoop) {
  const std::string two =
      "time_s,speed_rpm,pressure_bar,torque_Nm\n0,600,40,500\n0.002,599,40,500\n";
  const fs::path d = make_run("two_rows", run_json, two);
  const MeasuredRun run = MeasuredRun::read(d);
  try {
    closeloop::require_usable_for_close_loop(run, d, 3);
    FAIL() << "no InputError";
  } catch (const common::InputError& e) {
    EXPECT_HAS(std::string(e.what()), "channels.csv: 2 samples");
    EXPECT_HAS(std::string(e.what()), "needs at least 2");
  }
}

TEST(HostileRuns, TooCoarseSamplingIsTooFewSamplesPerRevolution) {
  const fs::path d = make_run("coarse", replace(run_json, "500.0", "100.0"));
  const MeasuredRun run = MeasuredRun::read(d);
  try {
    closeloop::require_usable_for_close_loop(run, d, 5);
    FAIL() << "no InputError";
  } catch (const common::InputError& e) {
    EXPECT_HAS(std::string(e.what()), "10 samples per revolution");
    EXPECT_HAS(std::string(e.what()), "needs at least 22");
  }
}

// ------------------------------------------------------------------------------ the commands
TEST(HostileRuns, CloseLoopOnTwoRowsIsAnErrorNotAVerdict) {
  const fs::path d =
      make_run("two_rows_cmd", run_json,
               "time_s,speed_rpm,pressure_bar,torque_Nm\n0,600,40,500\n0.002,599,40,500\n");
  const auto r = run_exe("close-loop " + d.string() + " --output " + (d.string() + "-loop") +
                             " --fast --quiet",
                         "hostile-two-rows");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "disc revolutions");
  EXPECT_EQ(r.output.find("Verdict"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d.string() + "-loop"));
}

TEST(HostileRuns, CloseLoopOutputInsideTheRunFolderIsRefusedAndTheRunUntouched) {
  const fs::path d = make_run("output_is_run");
  for (const fs::path& out : {d, d / "loop"}) {
    const auto r = run_exe("close-loop " + d.string() + " --output " + out.string() + " --fast",
                           "hostile-output-in-run");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_HAS(r.output, "close-loop --output");
    EXPECT_HAS(r.output, "the run");
  }
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(d))
    files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"channels.csv", "dtv0.csv", "run.json"}));
}

TEST(HostileRuns, SynthRecordEqualToTheRunFolderIsRefused) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / "hostile_runs" / "synth_record";
  fs::remove_all(d);
  const auto r = run_exe("synth --quiet --set 'Stop/Initial speed=200' --output " +
                             (d / "run").string() + " --record " + (d / "run").string(),
                         "hostile-synth-record");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "synth --record");
  EXPECT_FALSE(fs::exists(d / "run" / "truth.json"));
}

// run.json's conditions drive the model; the channels show what the rig did. A declaration the
// data contradict, or a channel in another unit or sign, is an error naming both (not a rig
// effect to fit); a difference beyond a transducer's gain error is a warning.
TEST(HostileRuns, ALinePressureTheChannelContradictsIsAnErrorNamingBoth) {
  const auto m = read_error(make_run(
      "pressure15", replace(run_json, "\"line_pressure_bar\": 40.0", "\"line_pressure_bar\": 15")));
  EXPECT_HAS(m, "run.json: line_pressure_bar = 15 bar");
  EXPECT_HAS(m, "channels.csv shows pressure_bar while braking (median): 40 bar");
}

TEST(HostileRuns, ALinePressureTwentyPercentOffWarns) {
  const MeasuredRun run = MeasuredRun::read(make_run("pressure48", run_json, channels(2.4, 48.0)));
  std::string w;
  for (const auto& s : run.warnings())
    w += s + "\n";
  EXPECT_HAS(w, "line_pressure_bar = 40 bar");
  EXPECT_HAS(w, "more than a transducer's gain error explains");
}

TEST(HostileRuns, AnInitialSpeedTheChannelContradictsIsAnError) {
  const auto m = read_error(make_run("speed1200", replace(run_json, "\"initial_speed_rpm\": 600.0",
                                                          "\"initial_speed_rpm\": 1200")));
  EXPECT_HAS(m, "initial_speed_rpm = 1200 rpm");
  EXPECT_HAS(m, "speed_rpm at the start");
}

TEST(HostileRuns, ASpeedChannelInRadiansPerSecondIsAnErrorNamingTheUnit) {
  // The speed channel in rad/s, the encoder's angle right: caught against the declaration...
  std::string ch = "time_s,speed_rpm,pressure_bar,torque_Nm,angle_deg\n";
  double a = 0;
  for (int k = 0; k * 0.002 <= 2.4 + 1e-12; ++k) {
    const double t = k * 0.002, n = std::max(0.0, 600.0 - 300.0 * t);
    ch += std::to_string(t) + "," + std::to_string(n * M_PI / 30.0) + "," + (n > 0 ? "40" : "0") +
          "," + (n > 0 ? "500" : "0") + "," + std::to_string(std::fmod(a, 360.0)) + "\n";
    a += n * 6.0 * 0.002; // rpm -> deg/s
  }
  EXPECT_HAS(read_error(make_run("radps", run_json, ch)), "rad/s reads 9.55 times less");
  // ... and against the encoder when the declaration was written in the same unit.
  const auto m = read_error(make_run(
      "radps-declared",
      replace(replace(run_json, "\"initial_speed_rpm\": 600.0", "\"initial_speed_rpm\": 62.83"),
              "  \"disc_angle_at_t0_deg\": 0.0\n", "  \"name2\": 0\n"),
      ch));
  EXPECT_HAS(m, "column 'speed_rpm' integrates to");
  EXPECT_HAS(m, "the angle_deg channel to");
}

TEST(HostileRuns, ANegatedTorqueIsAnErrorNamingTheSignConvention) {
  std::string ch = channels();
  std::string out;
  std::istringstream is(ch);
  for (std::string l; std::getline(is, l);)
    out += (l.size() > 4 && l.substr(l.size() - 4) == ",500" ? l.substr(0, l.size() - 3) + "-500"
                                                             : l) +
           "\n";
  const auto m = read_error(make_run("torqueneg", run_json, out));
  EXPECT_HAS(m, "column 'torque_Nm' is negative while braking");
}

TEST(HostileRuns, CloseLoopGivenTheSameRunTwiceIsAnError) {
  const fs::path d = make_run("twice");
  const auto r = run_exe("close-loop " + d.string() + " " + (d / ".").string() + " --output " +
                             (d.string() + "-loop") + " --fast",
                         "hostile-twice");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "are the same folder");
  EXPECT_FALSE(fs::exists(d.string() + "-loop"));
}
