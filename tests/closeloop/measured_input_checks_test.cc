// Measured and compared inputs that used to fail late or unclearly (docs/hardening.md, "Left"):
// a record whose clock does not start at the brake application, times in milliseconds, an
// encoder channel that is random or runs backwards, a speed channel with every other sample
// missing, two runs of different stops given to `compare`, a judder order above the Nyquist
// frequency, and `synth --sensors` with a table shorter than the stop. Each is decided when the
// input is read, before any simulation.
#include "closeloop/forward_model.h"
#include "closeloop/measured_run.h"
#include "closeloop/run_requirements.h"
#include "closeloop_test_support.h"
#include "common/errors.h"
#include "common/parameter_handler.h"
#include "judder/judder_parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using closeloop::MeasuredRun;
using closeloop_test::read_error;
using closeloop_test::replace;
using closeloop_test::run_exe;

namespace {

const char* run_json = R"({
  "format": "brake-dyno-run/1",
  "name": "checks",
  "initial_speed_rpm": 600.0,
  "line_pressure_bar": 40.0,
  "initial_disc_temperature_C": 50.0,
  "sample_rate_Hz": 500.0,
  "disc_angle_at_t0_deg": 0.0
}
)";

// The disc angle [deg] of the stop below: n = 600 - 300 t rpm until standstill at 2 s.
double angle_at(double t) {
  const double s = std::min(t, 2.0);
  return 6.0 * (600.0 * s - 150.0 * s * s);
}

enum class Angle { none, encoder, random, backwards };

// A complete stop: 600 rpm -> 0 in 2 s at 40 bar and 500 N m, then the pressure released; 500 Hz,
// times scaled by `time_scale` and shifted by `t0`. `speed_gap`: every other speed sample empty.
// `pre_trigger_s`: the logger starts that long before the application (at t0), the disc turning
// at 600 rpm without pressure (a gauge zero of 0.3 bar, a drag of 3 N m).
std::string channels(double t0 = 0.0,
                     double time_scale = 1.0,
                     Angle angle = Angle::none,
                     bool speed_gap = false,
                     double pre_trigger_s = 0.0) {
  std::ostringstream os;
  os.precision(12);
  os << "time_s,speed_rpm,pressure_bar,torque_Nm" << (angle != Angle::none ? ",angle_deg" : "")
     << "\n";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 359.9);
  const int n_pre = static_cast<int>(std::lround(pre_trigger_s / 0.002));
  for (int k = -n_pre; k < 0; ++k) {
    const double t = k * 0.002; // before the application at t = 0: a = 3600 t deg
    os << t0 + pre_trigger_s + t << ",600,0.3,3";
    if (angle == Angle::encoder)
      os << "," << std::fmod(std::fmod(3600.0 * t, 360.0) + 360.0, 360.0);
    os << "\n";
  }
  for (int k = 0; k * 0.002 <= 2.4 + 1e-12; ++k) {
    const double t = k * 0.002;
    const double n = std::max(0.0, 600.0 - 300.0 * t);
    os << t0 + pre_trigger_s + time_scale * t << ",";
    if (!(speed_gap && k % 2 == 1))
      os << n;
    os << "," << (n > 0 ? 40.0 : 0.0) << "," << (n > 0 ? 500.0 : 0.0);
    const double a = std::fmod(angle_at(t), 360.0);
    switch (angle) {
    case Angle::none:
      break;
    case Angle::encoder: // and, at standstill, the encoder dithering by one count (0.5 deg)
      os << "," << (n > 0 ? a : std::fmod(a + 0.5 * (k % 2), 360.0));
      break;
    case Angle::random:
      os << "," << uniform(rng);
      break;
    case Angle::backwards:
      os << "," << std::fmod(360.0 - a, 360.0);
      break;
    }
    os << "\n";
  }
  return os.str();
}

fs::path make_run(const std::string& name,
                  const std::string& json = run_json,
                  const std::string& ch = channels()) {
  return closeloop_test::write_run_folder(fs::path(BRAKE_TEST_TMP) / "measured_input_checks" / name,
                                          json, ch);
}

judder::JudderRunParameters default_judder() {
  common::ParameterHandler prm;
  judder::JudderRunParameters::declare(prm);
  return judder::JudderRunParameters::parse(prm);
}

} // namespace

// ------------------------------------------------------------------------------ the time axis
// The format fixes no time origin ("time_s is strictly increasing"); the models start the stop
// at t = 0. A logger's clock that did not start at the brake application is legal: the record is
// read from its first sample, with a warning, and is then the same run.
TEST(MeasuredInputChecks, ARecordStartingAt100SecondsIsReadFromItsFirstSampleWithAWarning) {
  const MeasuredRun plain = MeasuredRun::read(make_run("t0_plain"));
  const MeasuredRun later = MeasuredRun::read(make_run("t0_100", run_json, channels(100.0)));
  ASSERT_EQ(later.warnings().size(), 1u) << closeloop_test::all(later.warnings());
  EXPECT_HAS(later.warnings().front(), "column 'time_s' starts at 100 s");
  EXPECT_HAS(later.warnings().front(), "relative to the first sample");
  ASSERT_EQ(later.channels().n_samples(), plain.channels().n_samples());
  for (std::size_t k = 0; k < plain.channels().n_samples(); ++k) {
    ASSERT_NEAR(later.channels().time_s()[k], plain.channels().time_s()[k], 1e-9) << k;
    ASSERT_NEAR(later.disc_angle_deg()[k], plain.disc_angle_deg()[k], 1e-6) << k;
  }
  // The model the close-loop builds from it starts the stop at the run's initial speed (before:
  // the kinematics extrapolated to t = 0, 100 s before the record, "start at 0 rpm").
  closeloop::ForwardModel::Options o;
  o.measured_kinematics = true;
  const auto fm = closeloop::ForwardModel::for_run(later, default_judder(), o);
  EXPECT_NEAR(fm.judder_parameters().stop.initial_speed_rpm, 600.0, 3.0);
  // A first sample just after the brake application stays where it is, without a word.
  const MeasuredRun soon = MeasuredRun::read(make_run("t0_soon", run_json, channels(0.05)));
  EXPECT_TRUE(soon.warnings().empty()) << closeloop_test::all(soon.warnings());
  EXPECT_DOUBLE_EQ(soon.channels().time_s().front(), 0.05);
}

// A logger triggered before the brake application (0.55 s of the disc at 600 rpm without
// pressure, 3.3 turns): the models apply the pressure at t = 0, so that part would be fitted as a
// stop that does not slow down. It is left out with a warning, and the run is then the same as
// one recorded from the application: the same samples at the same times, and the declared
// disc_angle_at_t0_deg (at time_s = 0 of the file) carried over the 3.3 turns (1980 deg).
TEST(MeasuredInputChecks, APreTriggerPartBeforeTheBrakeApplicationIsLeftOutWithAWarning) {
  const MeasuredRun plain = MeasuredRun::read(make_run("pre_plain"));
  const MeasuredRun pre = MeasuredRun::read(
      make_run("pre_trigger", run_json, channels(0.0, 1.0, Angle::none, false, 0.55)));
  ASSERT_EQ(pre.warnings().size(), 1u) << closeloop_test::all(pre.warnings());
  EXPECT_HAS(pre.warnings().front(), "the brake is applied at time_s = 0.55 s (line 277:");
  EXPECT_HAS(pre.warnings().front(), "the 275 samples before it (a pre-trigger part) are left out");
  EXPECT_HAS(pre.warnings().front(),
             "disc_angle_at_t0_deg carried to it (1980 deg later: 180 deg)");
  ASSERT_EQ(pre.channels().n_samples(), plain.channels().n_samples());
  for (std::size_t k = 0; k < plain.channels().n_samples(); ++k) {
    ASSERT_NEAR(pre.channels().time_s()[k], plain.channels().time_s()[k], 1e-9) << k;
    ASSERT_NEAR(pre.channels().values("pressure_bar")[k],
                plain.channels().values("pressure_bar")[k], 0.0)
        << k;
    ASSERT_NEAR(pre.disc_angle_deg()[k], plain.disc_angle_deg()[k] + 180.0, 1e-6) << k;
  }
  // With an encoder the angle channel carries the phase itself: the rows kept are the plain
  // run's, angles included (the encoder of this stop reads 0 at the application in both).
  const MeasuredRun enc_plain =
      MeasuredRun::read(make_run("pre_enc_plain", run_json, channels(0.0, 1.0, Angle::encoder)));
  const MeasuredRun enc = MeasuredRun::read(
      make_run("pre_enc", run_json, channels(0.0, 1.0, Angle::encoder, false, 0.55)));
  ASSERT_EQ(enc.channels().n_samples(), enc_plain.channels().n_samples());
  for (const std::size_t k : {std::size_t{0}, std::size_t{300}, std::size_t{900}})
    EXPECT_NEAR(std::remainder(enc.disc_angle_deg()[k] - enc_plain.disc_angle_deg()[k], 360.0), 0.0,
                1e-6)
        << k;
  // A pre-trigger part at negative times (the trigger at time_s = 0): left out as well; a(0) is
  // at the application already.
  const MeasuredRun neg = MeasuredRun::read(
      make_run("pre_negative", run_json, channels(-0.55, 1.0, Angle::none, false, 0.55)));
  ASSERT_EQ(neg.warnings().size(), 1u) << closeloop_test::all(neg.warnings());
  EXPECT_HAS(neg.warnings().front(), "(0 deg later: 0 deg)");
  ASSERT_EQ(neg.channels().n_samples(), plain.channels().n_samples());
  EXPECT_NEAR(neg.channels().time_s().front(), 0.0, 1e-9);
  EXPECT_NEAR(neg.disc_angle_deg()[500], plain.disc_angle_deg()[500], 1e-6);
  // A pressure reaching half its level within 0.1 s of the first sample: kept as it is.
  const MeasuredRun soon = MeasuredRun::read(
      make_run("pre_short", run_json, channels(0.0, 1.0, Angle::none, false, 0.06)));
  EXPECT_TRUE(soon.warnings().empty()) << closeloop_test::all(soon.warnings());
  EXPECT_EQ(soon.channels().n_samples(), plain.channels().n_samples() + 30);
}

TEST(MeasuredInputChecks, TimeInMillisecondsIsAnErrorNamingTimeSTheIntervalAndTheHint) {
  const auto m = read_error(make_run("ms", run_json, channels(0.0, 1000.0)));
  EXPECT_HAS(m, "channels.csv, column 'time_s': the samples are 2 s apart");
  EXPECT_HAS(m, "declares sample_rate_Hz = 500 Hz");
  EXPECT_HAS(m, "milliseconds?");
}

TEST(MeasuredInputChecks, TimeInMillisecondsWithoutADeclaredRateIsCaughtByTheStopsMechanics) {
  // No sample_rate_Hz: the brake torque's impulse over the stop against the angular momentum
  // lost (inertia_kgm2, the paper rig's 34 kg m^2 filled in) -- about 0.47 for this stop in
  // seconds, 470 in milliseconds.
  const std::string json = replace(run_json, "  \"sample_rate_Hz\": 500.0,\n", "");
  EXPECT_NO_THROW(MeasuredRun::read(make_run("ms_norate_s", json)));
  const auto m = read_error(make_run("ms_norate", json, channels(0.0, 1000.0)));
  // (The start speed: the median of the first 5 samples, 0.1 s being one sample in ms.)
  EXPECT_HAS(m, "channels.csv, column 'time_s': the disc slows from 598.8 rpm to 29.4 rpm in "
                "1902 s");
  EXPECT_HAS(m, "the torque's impulse is 469.");
  EXPECT_HAS(m, "inertia_kgm2 = 34 kg m^2 (the paper-rig default");
  EXPECT_HAS(m, "milliseconds?");
}

TEST(MeasuredInputChecks, ASampleRateTheTimeAxisContradictsByNoUnitWarns) {
  // 400 Hz declared, 500 Hz recorded: not a unit, a declaration to check (warning).
  const MeasuredRun run = MeasuredRun::read(make_run(
      "rate400", replace(run_json, "\"sample_rate_Hz\": 500.0", "\"sample_rate_Hz\": 400")));
  EXPECT_HAS(closeloop_test::all(run.warnings()), "declares sample_rate_Hz = 400 Hz");
  EXPECT_HAS(closeloop_test::all(run.warnings()), "more than sampling jitter explains");
}

// -------------------------------------------------------------------------- the angle channel
TEST(MeasuredInputChecks, AConsistentEncoderDitheringAtStandstillReadsWithoutWarnings) {
  const MeasuredRun run =
      MeasuredRun::read(make_run("encoder", run_json, channels(0.0, 1.0, Angle::encoder)));
  EXPECT_TRUE(run.warnings().empty()) << closeloop_test::all(run.warnings());
  EXPECT_EQ(run.angle_source(), closeloop::AngleSource::encoder);
  EXPECT_NEAR(run.disc_angle_deg()[500], angle_at(1.0), 1e-6);
}

TEST(MeasuredInputChecks, ARandomAngleChannelIsAnErrorNamingLineValueAndTheSpeed) {
  const auto m = read_error(make_run("random", run_json, channels(0.0, 1.0, Angle::random)));
  EXPECT_HAS(m, "channels.csv:");
  EXPECT_HAS(m, "column 'angle_deg': angle ");
  EXPECT_HAS(m, "speed_rpm");
  EXPECT_HAS(m, "angle_deg must");
}

TEST(MeasuredInputChecks, ABackwardsAngleChannelIsAnErrorNamingLineValueAndTheDirection) {
  // 360 - a: 7.2 deg per sample backwards at the start, past the 5 deg tolerance at line 3
  // (where speed_rpm predicts 7.1964 deg forward).
  const auto m = read_error(make_run("backwards", run_json, channels(0.0, 1.0, Angle::backwards)));
  EXPECT_HAS(m, "channels.csv:3, column 'angle_deg': angle 352.8");
  EXPECT_HAS(m, "has gone back 7.1964 deg");
  EXPECT_HAS(m, "since line 2 (0 deg)");
  EXPECT_HAS(m, "must increase with time while the disc turns");
}

// A speed channel with every other sample empty is legal (the format's dropouts; a channel
// logged at half the table's rate): bridged, with a warning. Before, the encoder check and the
// close-loop's revolution count took only pairs of valid samples: "integrates to 0 revolutions".
TEST(MeasuredInputChecks, ASpeedWithEveryOtherSampleMissingIsBridgedWithAWarning) {
  const fs::path d = make_run("speed_gap", run_json, channels(0.0, 1.0, Angle::encoder, true));
  const MeasuredRun run = MeasuredRun::read(d);
  ASSERT_EQ(run.warnings().size(), 1u) << closeloop_test::all(run.warnings());
  EXPECT_HAS(run.warnings().front(), "column 'speed_rpm' has 49.9"); // 600 of 1201 rows
  EXPECT_HAS(run.warnings().front(), "bridged linearly");
  EXPECT_NO_THROW(closeloop::require_usable_for_close_loop(run, d, 3));
}

// ------------------------------------------------------------------------------- the commands
namespace {
fs::path judder_run(const std::string& name, const std::string& sets) {
  const fs::path d = fs::path(BRAKE_TEST_TMP) / "measured_input_checks" / name;
  fs::remove_all(d);
  const auto r =
      run_exe("judder --quiet --set 'Analysis/Write PNG=false' " + sets + " --output " + d.string(),
              "checks-" + name);
  EXPECT_EQ(r.status, 0) << r.output;
  return d / "timeseries.csv";
}

// compare of the two series at Analysis/Judder order = `order` (each entry may be set once).
closeloop_test::ExeResult compare(const fs::path& without,
                                  const fs::path& with,
                                  const std::string& order,
                                  const fs::path& out) {
  fs::remove_all(out);
  return run_exe("compare --quiet --set 'Analysis/Write PNG=false' --set 'Analysis/Judder "
                 "order=" +
                     order + "' --without " + without.string() + " --with " + with.string() +
                     " --output " + out.string(),
                 "checks-" + out.filename().string());
}
} // namespace

TEST(MeasuredInputCommands, CompareOfTwoDifferentStopsIsAnErrorNamingBothValues) {
  const fs::path a = judder_run("j300", "--set 'Stop/Initial speed=300'");
  const fs::path b = judder_run("j600", "--set 'Stop/Initial speed=600'");
  const fs::path c =
      judder_run("j300p", "--set 'Stop/Initial speed=300' --set 'Stop/Line pressure=44.9'");
  const fs::path out = fs::path(BRAKE_TEST_TMP) / "measured_input_checks" / "cmp";
  auto r = compare(a, b, "2", out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "not of the same stop: initial speed");
  EXPECT_HAS(r.output, "300 rpm in --without");
  EXPECT_HAS(r.output, "600 rpm in --with");
  EXPECT_HAS(r.output, "Stop/Initial speed");
  EXPECT_FALSE(fs::exists(out));
  // 0.2 % apart in the line pressure: compared, with a warning naming both.
  r = compare(a, c, "2", out);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_HAS(r.output, "warning: compare: the two runs are not of the same stop: line pressure");
  EXPECT_HAS(r.output, "45 bar in --without");
  EXPECT_HAS(r.output, "44.9 bar in --with");
  // The same stop (a copy: one file given twice is an error of its own): no word about the
  // stops (the identical series get their own warning).
  const fs::path a2 = a.parent_path().parent_path() / "j300-copy.csv";
  fs::copy_file(a, a2, fs::copy_options::overwrite_existing);
  r = compare(a, a2, "2", out);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("not of the same stop"), std::string::npos) << r.output;
  // A judder order above the Nyquist frequency (2 kHz output: 1 kHz; order 500 at 300 rpm is
  // 2.5 kHz).
  r = compare(a, a2, "500", out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Analysis/Judder order = 500: at 300 rpm");
  EXPECT_HAS(r.output, "its frequency is 2500 Hz, at or above the Nyquist frequency 1000 Hz");
  EXPECT_FALSE(fs::exists(out));
}

TEST(MeasuredInputCommands, SynthWithASensorTableShorterThanTheStopIsAnError) {
  // The 300 rpm stop stands at about 1.53 s; the record's tail goes to about 1.73 s.
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "measured_input_checks" / "sensors";
  fs::create_directories(dir);
  const auto table = [&](double end) {
    const fs::path f = dir / ("sensors-" + std::to_string(static_cast<int>(end * 100)) + ".csv");
    std::ofstream os(f);
    // The sensors' positions in the table's comments (without them, a warning that the paper
    // rig's are declared: SixthProbe.SynthSensorsWithoutTheirPositions...).
    os << "# thermocouples: radius 95.7 mm, rig angle 0 deg\n";
    os << "time_s,temp_inner_C,temp_outer_C\n";
    for (int k = 0; 0.05 * k <= end + 1e-9; ++k)
      os << 0.05 * k << "," << 50 + k << "," << 50 + k << "\n";
    return f;
  };
  const std::string stop = " --quiet --set 'Stop/Initial speed=300' --set 'Measured run/Tail "
                           "after standstill=0.2' --set 'Measured run/Model output rate=8000'";
  const fs::path out = dir / "run";
  fs::remove_all(out);
  auto r = run_exe("synth --sensors " + table(1.0).string() + " --output " + out.string() + stop,
                   "checks-sensors-short");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "synth --sensors ");
  EXPECT_HAS(r.output, "the table ends at t = 1 s (line 23), but the stop lasts 1.5");
  EXPECT_FALSE(fs::exists(out));
  // Past the standstill, short of the tail: a warning.
  r = run_exe("synth --sensors " + table(1.6).string() + " --output " + out.string() + stop,
              "checks-sensors-tail");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_HAS(r.output, "warning: synth --sensors ");
  EXPECT_HAS(r.output, "held over the last");
  // Covering the record: no word.
  r = run_exe("synth --sensors " + table(2.0).string() + " --output " + out.string() + stop,
              "checks-sensors-full");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}
