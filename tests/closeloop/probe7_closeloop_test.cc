// The seventh hostile-input probe's findings on close-loop and synth (docs/hardening.md):
// Stop/Maximum duration or Stop/Standstill speed cut the simulated stop short of the measured
// one (a false "missing effect", exit 0); Stop/Initial disc angle recorded but never used; a
// synth stop cut by Stop/Maximum duration written as a run whose disc drops to 0 in one
// sample; a thermal table spanning many times the stop without a word in close-loop; and
// synth --sensors given a DTV_T table written as a run without sensors.
#include "closeloop/measured_run.h"
#include "closeloop/run_requirements.h"
#include "closeloop_test_support.h"
#include "common/errors.h"
#include "common/thermal_dtv_table.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using closeloop::MeasuredRun;
using closeloop_test::run_exe;

namespace {

fs::path tmp(const std::string& name) {
  return fs::path(BRAKE_TEST_TMP) / "probe7_closeloop" / name;
}

// The synthetic 300 rpm stop of the command tests (1.53 s to standstill), made once per test:
// CTest runs each test as its own process, two at a time, so the folder is the test's own.
const fs::path& small_run() {
  static const fs::path run = [] {
    const fs::path r =
        tmp(std::string("run-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(r);
    fs::remove_all(r.string() + ".synth");
    const auto s = closeloop_test::synth_small_run(r, "probe7-synth-run");
    EXPECT_EQ(s.status, 0) << s.output;
    return r;
  }();
  return run;
}

// A DTV_T table at R_e: 2nd order growing linearly to 0.5 um at its last time, rows every
// (t1 - t0) / 20 s from t0.
fs::path write_dtvT(const std::string& name, double t0, double t1) {
  std::vector<double> times, angles = {0, 45, 90, 135, 180, 225, 270, 315, 360};
  std::vector<std::vector<double>> values;
  for (int i = 0; i <= 20; ++i) {
    times.push_back(t0 + (t1 - t0) * i / 20.0);
    std::vector<double> row;
    for (const double a : angles)
      row.push_back(0.5 * i / 20.0 * std::cos(2.0 * a * M_PI / 180.0));
    values.push_back(row);
  }
  const fs::path file = tmp(name + ".csv");
  fs::create_directories(file.parent_path());
  common::ThermalDtvTable(95.7, times, angles, values).write(file);
  return file;
}

template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const common::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

std::size_t count(const std::string& text, const std::string& fragment) {
  std::size_t n = 0;
  for (auto at = text.find(fragment); at != std::string::npos; at = text.find(fragment, at + 1))
    ++n;
  return n;
}

} // namespace

// ------------------------------------------------------------------ close-loop: a cut stop
// --set 'Stop/Maximum duration=0.5' on a 1.53 s stop, and 'Stop/Standstill speed=200' on a
// 300 rpm one, ended the simulated stop early: "residual not explained by any candidate",
// exit 0. Each is refused now, naming the entry, its value, the run and its stop.
TEST(Probe7Commands, CloseLoopRefusesAStopCutByMaximumDurationOrStandstillSpeed) {
  const fs::path run = small_run();
  const fs::path out = tmp("cut_out");
  fs::remove_all(out);
  auto r = closeloop_test::close_loop_fast(run, out, "probe7-max-duration",
                                           "--set 'Stop/Maximum duration=0.5'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Maximum duration = 0.5 s ends the model's stop of the measured run "
                       "'synthetic-stop' (" +
                           run.string() + ") before its standstill at t = 1.5");
  EXPECT_HAS(r.output, "Expected at least 1.5");
  EXPECT_FALSE(fs::exists(out));

  r = closeloop_test::close_loop_fast(run, out, "probe7-standstill",
                                      "--set 'Stop/Standstill speed=200'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Standstill speed = 200 rpm ends the model's stop of the measured "
                       "run 'synthetic-stop' (" +
                           run.string() +
                           ") while its disc still turns: the run starts at 300 rpm");
  EXPECT_HAS(r.output, "Expected at most 6 rpm (2 % of the run's initial speed");
  EXPECT_FALSE(fs::exists(out));
}

// The limits themselves, on the reader tests' stop (600 rpm -> 0 in 2 s at 300 rpm/s, 500 Hz).
TEST(Probe7RunRequirements, StandstillSpeedAndMaximumDurationLimitsFollowTheMeasuredStop) {
  const fs::path d = closeloop_test::write_run_folder(
      tmp("limits"), closeloop_test::small_stop_json("limits", "16.3"),
      closeloop_test::small_stop_channels());
  const MeasuredRun run = MeasuredRun::read(d);
  EXPECT_EQ(closeloop::max_standstill_speed_rpm(600.0), 12.0);
  EXPECT_EQ(closeloop::max_standstill_speed_rpm(30.0), 1.0); // the default is always accepted
  EXPECT_NO_THROW(closeloop::require_standstill_speed_fits_run(run, d, 12.0));
  const std::string m =
      input_error([&] { closeloop::require_standstill_speed_fits_run(run, d, 12.5); });
  // 600 - 300 t = 12.5 at t = 1.958 s (the first sample at or below it), 1 rpm at 1.998 s.
  EXPECT_HAS(m, "Stop/Standstill speed = 12.5 rpm ends the model's stop of the measured run "
                "'limits'");
  EXPECT_HAS(m, "falls to 12.5 rpm at t = 1.96 s, but to standstill only at t = 1.998 s");
  EXPECT_HAS(m, "Expected at most 12 rpm");

  // With the measured kinematics, their stop bounds the duration exactly.
  EXPECT_NO_THROW(closeloop::require_duration_covers_stop(run, d, 2.0, 1.0, 2.0));
  EXPECT_HAS(input_error([&] { closeloop::require_duration_covers_stop(run, d, 1.9, 1.0, 2.0); }),
             "Stop/Maximum duration = 1.9 s ends the model's stop of the measured run 'limits' (" +
                 d.string() + ") before its standstill at t = 2 s (the measured kinematics' stop)");
  // Free-running: twice the measured stop (1.998 s at 1 rpm).
  EXPECT_DOUBLE_EQ(closeloop::measured_stop_time_s(run, 1.0), 1.998);
  EXPECT_NO_THROW(closeloop::require_duration_covers_stop(run, d, 3.996, 1.0, NAN));
  EXPECT_HAS(input_error([&] { closeloop::require_duration_covers_stop(run, d, 3.9, 1.0, NAN); }),
             "Expected at least 3.996 s (2 times the measured stop");
}

// --set 'Stop/Initial disc angle=90' was recorded in parameters.prm and never used (the run's
// angle governs), as Stop/Initial speed was before: refused by --set and from the file.
TEST(Probe7Commands, CloseLoopRefusesTheInitialDiscAngleTheRunsGovern) {
  const fs::path run = small_run();
  const fs::path out = tmp("angle_out");
  fs::remove_all(out);
  auto r = closeloop_test::close_loop_fast(run, out, "probe7-angle-set",
                                           "--set 'Stop/Initial disc angle=90'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "--set 'Stop/Initial disc angle=90': close-loop takes Stop/Initial disc "
                       "angle from each measured run's disc angle (channels.csv's angle_deg, or "
                       "run.json's disc_angle_at_t0_deg");
  EXPECT_HAS(r.output, "so the --set would not be used; drop it, or change the run");
  const fs::path prm = tmp("angle.prm");
  std::ofstream(prm) << "subsection Stop\n  set Initial disc angle = 90\nend\n";
  r = run_exe("close-loop " + run.string() + " " + prm.string() + " --fast --quiet --output " +
                  out.string(),
              "probe7-angle-file");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "parameter file '" + prm.string() + "' sets Stop/Initial disc angle = 90");
  EXPECT_HAS(r.output, "(its default, 0, is accepted), or change the run");
  EXPECT_FALSE(fs::exists(out));
}

// ---------------------------------------------------- close-loop: the thermal table's span
// A table spanning 1000 times the stop (time_s in ms) got no word in close-loop, while judder
// warns of it. Now once per run (not per search evaluation), on stderr and in input_warnings.
TEST(Probe7Commands, CloseLoopWarnsOnceOfAThermalTableThatDoesNotSpanTheStop) {
  const fs::path run = small_run();
  const fs::path table = write_dtvT("dtvT_ms", 0.0, 1530.0);
  const fs::path out = tmp("span_out");
  fs::remove_all(out);
  const auto r = closeloop_test::close_loop_fast(
      run, out, "probe7-span", "--set 'Excitation/Thermal table=" + table.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string warning = "[close-loop] warning: Excitation/Thermal table = '" +
                              table.string() +
                              "' spans t = 0 - 1530 s, but the stop of 'synthetic-stop' lasts 1.5";
  EXPECT_HAS(r.output, warning);
  EXPECT_EQ(count(r.output, "spans t = 0 - 1530 s"), 1u) << r.output;
  std::ifstream in(out / "summary.json");
  nlohmann::json j;
  in >> j;
  ASSERT_EQ(j["runs"].size(), 1u);
  const std::string w = j["runs"][0]["input_warnings"].dump();
  EXPECT_HAS(w, "spans t = 0 - 1530 s");
  EXPECT_HAS(w, "the stop sees only its first 0.09"); // 1.53 s of 1530
}

// The span check: the judder stage's thresholds (ends before 90 % of the stop, spans more than
// 10 times it), and a table starting after 10 % of the stop, which the judder stage misses.
TEST(Probe7RunRequirements, ThermalTableSpanWarningsNameTheTableTheRunAndTheStop) {
  using closeloop::check_thermal_table_span;
  const std::string T = "Excitation/Thermal table = 'T.csv'";
  EXPECT_TRUE(check_thermal_table_span({0.0, 0.8, 1.5}, T, "r", 1.53).empty());
  EXPECT_TRUE(check_thermal_table_span({0.1, 1.0, 15.0}, T, "r", 1.53).empty());
  auto w = check_thermal_table_span({0.0, 8.0, 16.85}, T, "r", 1.53);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_HAS(w[0], T + " spans t = 0 - 16.85 s, but the stop of 'r' lasts 1.53 s: the stop sees "
                       "only its first 9.08");
  w = check_thermal_table_span({0.0, 0.5}, T, "r", 1.53);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_HAS(w[0], T + " ends at t = 0.5 s, but the stop of 'r' lasts 1.53 s: its last row is "
                       "held over the remaining 67 % of the stop");
  w = check_thermal_table_span({1.0, 1.2, 1.53}, T, "r", 1.53);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_HAS(w[0], T + " starts at t = 1 s, but the stop of 'r' lasts 1.53 s: its first row is "
                       "held over the first 65 % of the stop");
  w = check_thermal_table_span({2.0, 3.0}, T, "r", 1.53);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_HAS(w[0], "its first row is held over the whole stop");
}

// ------------------------------------------------------------------------------------ synth
// A stop cut by Stop/Maximum duration was written as a measured run whose disc dropped from
// 177 rpm to 0 in one sample, with full pressure held: refused now, writing nothing; so is a
// Stop/Standstill speed that would end the stop while the disc turns.
TEST(Probe7Commands, SynthRefusesAStopThatDidNotEndAndWritesNothing) {
  const fs::path out = tmp("synth_cut");
  fs::remove_all(out);
  fs::remove_all(out.string() + ".synth");
  auto r = run_exe("synth --quiet --set 'Stop/Initial speed=300' --set 'Stop/Maximum "
                   "duration=0.5' --output " +
                       out.string(),
                   "probe7-synth-cut");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "the stop did not end within Stop/Maximum duration = 0.5 s: the disc is "
                       "still at 1");
  EXPECT_HAS(r.output, "rpm (from Stop/Initial speed = 300 rpm), above Stop/Standstill speed = 1 "
                       "rpm");
  EXPECT_HAS(r.output, "nothing was written");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".synth"));

  r = run_exe("synth --quiet --set 'Stop/Initial speed=300' --set 'Stop/Standstill speed=50' "
              "--output " +
                  out.string(),
              "probe7-synth-standstill");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Standstill speed = 50 rpm would end the synthetic stop while the "
                       "disc turns");
  EXPECT_HAS(r.output, "expected at most 6 rpm");
  EXPECT_FALSE(fs::exists(out));
}

// synth --sensors given the FE's dtvT.csv wrote a run with no thermocouples or displacement
// sensors, its 109 phi_* columns ignored. Its sidecar's format names it; a table without a
// sidecar must still hold a temp_* or disp_* column.
TEST(Probe7Commands, SynthSensorsRefusesATableThatIsNotAVirtualSensorTable) {
  const fs::path dtvT = write_dtvT("dtvT_as_sensors", 0.0, 1.6);
  const fs::path out = tmp("synth_sensors");
  fs::remove_all(out);
  auto r = run_exe("synth --quiet --set 'Stop/Initial speed=300' --sensors " + dtvT.string() +
                       " --output " + out.string(),
                   "probe7-synth-dtvT");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "synth --sensors '" + dtvT.string() + "': its sidecar " +
                           tmp("dtvT_as_sensors.meta.json").string() +
                           " declares table_format 'brake-judder-dtvT/1', not a virtual-sensor "
                           "table; expected 'brake-judder-virtual-sensors/1'");
  EXPECT_HAS(r.output, "a DTV_T table is given with --dtvT");
  EXPECT_FALSE(fs::exists(out));

  const fs::path bare = tmp("bare_phi.csv");
  std::ofstream(bare) << "time_s,phi_000p000deg,phi_180p000deg,phi_360p000deg\n0,0,0,0\n"
                         "2,1,-1,1\n";
  r = run_exe("synth --quiet --set 'Stop/Initial speed=300' --sensors " + bare.string() +
                  " --output " + out.string(),
              "probe7-synth-bare");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "synth --sensors '" + bare.string() +
                           "': no temp_*_C or disp_*_um column (its 4 columns: time_s, "
                           "phi_000p000deg, phi_180p000deg, phi_360p000deg): not a "
                           "virtual-sensor table");
  EXPECT_FALSE(fs::exists(out));
}

// `synth --set 'Discrepant truth/Declare inertia=false'` at Seed 0 (the baseline rig) declared
// the inertia in run.json anyway: the option was honoured only with a drawn truth. A run of the
// baseline rig whose inertia the close-loop must calibrate is a run like any other.
TEST(Probe7Commands, SynthHonoursDeclareInertiaFalseAtSeedZero) {
  const fs::path out = tmp("synth_undeclared");
  fs::remove_all(out);
  fs::remove_all(out.string() + ".synth");
  const auto r = run_exe("synth --quiet --set 'Stop/Initial speed=300' --set 'Discrepant "
                         "truth/Declare inertia=false' --output " +
                             out.string(),
                         "probe7-synth-undeclared");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(closeloop_test::slurp(out / "run.json"));
  EXPECT_FALSE(j.contains("inertia_kgm2")) << j.dump();
}

// A 100 000-character --effects was echoed whole (100 kB of stderr): quoted cut now, as values.
TEST(Probe7Commands, ALongEffectNameIsQuotedCut) {
  const auto r = run_exe("close-loop " + small_run().string() + " --fast --effects " +
                             std::string(100000, 'x') + " --output " + tmp("long_effect").string(),
                         "probe7-long-effect");
  EXPECT_NE(r.output.find("(100000 characters)"), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_EQ(r.status, 2) << r.output.substr(0, 2000);
  EXPECT_LT(r.output.size(), 2000u) << r.output.substr(0, 2000);
}
