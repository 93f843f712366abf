// The seventh hostile-input probe's findings on close-loop (docs/hardening.md):
// Stop/Maximum duration or Stop/Standstill speed cut the simulated stop short of the measured
// one (a false "missing effect", exit 0), and Stop/Initial disc angle was recorded but never
// used.
#include "closeloop/measured_run.h"
#include "closeloop/run_requirements.h"
#include "closeloop_test_support.h"
#include "common/errors.h"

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

// The synthetic 300 rpm stop of the command tests (1.53 s to standstill), made once.
const fs::path& small_run() {
  static const fs::path run = [] {
    const fs::path r = tmp("run");
    fs::remove_all(r);
    fs::remove_all(r.string() + ".synth");
    const auto s = closeloop_test::synth_small_run(r, "probe7-synth-run");
    EXPECT_EQ(s.status, 0) << s.output;
    return r;
  }();
  return run;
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
