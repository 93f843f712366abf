// `brake-judder synth`: the synthetic measured run, end to end through the executable. A short
// stop (300 rpm, ~1.7 s) keeps these fast; the round trip synth -> reader must give back the
// true signals (recorded beside the run) within the artefacts' statistics.
#include "closeloop/effect_library.h"
#include "closeloop/measured_run.h"
#include "closeloop/measurement_chain.h"
#include "closeloop/synthetic_run.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/text.h"
#include "judder/judder_parameters.h"

#include "../support/python_csv_check.h"
#include "closeloop_test_support.h"

#include "common/parameter_handler.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using closeloop::MeasuredRun;

namespace {

using closeloop_test::slurp;
using Result = closeloop_test::ExeResult;

Result run_synth(const std::string& args, const std::string& tag) {
  return closeloop_test::run_exe("synth " + args, "synth-" + tag);
}

fs::path out_dir(const std::string& tag) {
  return fs::path(BRAKE_TEST_TMP) / ("synth-" + tag);
}

const std::string short_stop = " --quiet --set \"Stop/Initial speed=300\""
                               " --set \"Measured run/Tail after standstill=0.2\""
                               " --set \"Measured run/Model output rate=8000\"";

double residual_std(const std::vector<double>& m,
                    const std::vector<double>& t,
                    double gain = 1,
                    double offset = 0) {
  double s = 0, s2 = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < m.size(); ++k)
    if (!std::isnan(m[k])) {
      const double r = m[k] - (gain * t[k] + offset);
      s += r, s2 += r * r, ++n;
    }
  const double mu = s / n;
  return std::sqrt(std::max(0.0, s2 / n - mu * mu) * n / (n - 1));
}

bool any_contains(const std::vector<std::string>& v, const std::string& part) {
  for (const auto& s : v)
    if (s.find(part) != std::string::npos)
      return true;
  return false;
}

} // namespace

TEST(SynthCommand, RoundTripRecoversNoiseDropoutsAndTransducerGainOffset) {
  const fs::path out = out_dir("roundtrip");
  fs::remove_all(out);
  const Result r = run_synth("--output " + out.string() + short_stop +
                                 " --set \"Measured run/Cold displacement channels=true\""
                                 " --set \"Measured run/Dropouts/Rate=4\""
                                 " --set \"Effects/Transducer gain offset/Pressure gain=1.05\""
                                 " --set \"Effects/Transducer gain offset/Torque offset=15\"",
                             "roundtrip");
  ASSERT_EQ(r.status, 0) << r.output;
  const MeasuredRun run = MeasuredRun::read(out);
  const common::CsvTable truth =
      common::read_csv(fs::path(out.string() + ".synth") / "truth_channels.csv");
  const nlohmann::json rec =
      nlohmann::json::parse(slurp(fs::path(out.string() + ".synth") / "truth.json"));
  // Nothing of the ground truth inside the run folder itself.
  EXPECT_FALSE(fs::exists(out / "truth.json"));
  EXPECT_FALSE(fs::exists(out / "parameters.prm"));

  const auto& ch = run.channels();
  ASSERT_EQ(ch.n_samples(), truth.n_rows());
  const auto tt = truth.column_values("time_s");
  for (std::size_t k = 0; k < tt.size(); ++k)
    ASSERT_NEAR(ch.time_s()[k], tt[k], 1e-7); // written with 8 significant digits
  // Noise std from ~3800 samples: relative standard error 1.2 %; 3 % of the jitter-induced
  // error is negligible at 8 kHz model rate; tolerance 8 %.
  const double n_p = rec["artefacts"]["noise_std"]["pressure_bar"];
  const double n_m = rec["artefacts"]["noise_std"]["torque_Nm"];
  const double n_s = rec["artefacts"]["noise_std"]["speed_rpm"];
  const double n_d = rec["artefacts"]["noise_std"]["disp_inner_2_um"];
  EXPECT_NEAR(residual_std(ch.values("pressure_bar"), truth.column_values("pressure_bar"), 1.05, 0),
              n_p, 0.08 * n_p);
  EXPECT_NEAR(residual_std(ch.values("torque_Nm"), truth.column_values("torque_Nm"), 1, 15), n_m,
              0.08 * n_m);
  EXPECT_NEAR(residual_std(ch.values("disp_inner_2_um"), truth.column_values("disp_inner_2_um")),
              n_d, 0.08 * n_d);
  // Speed is clipped at 0 in the tail: compare while the disc turns.
  {
    std::vector<double> m, t;
    const auto ts = truth.column_values("speed_rpm");
    for (std::size_t k = 0; k < ts.size(); ++k)
      if (ts[k] > 20)
        m.push_back(ch.values("speed_rpm")[k]), t.push_back(ts[k]);
    EXPECT_NEAR(residual_std(m, t), n_s, 0.08 * n_s);
  }
  // Gain/offset: mean residual with gain 1 / offset 0 is the offset + (gain-1) mean(true).
  double sum_true = 0, sum_meas = 0;
  std::size_t n = 0;
  const auto tp = truth.column_values("pressure_bar");
  for (std::size_t k = 0; k < tp.size(); ++k)
    if (!std::isnan(ch.values("pressure_bar")[k]))
      sum_true += tp[k], sum_meas += ch.values("pressure_bar")[k], ++n;
  EXPECT_NEAR(sum_meas / sum_true, 1.05, 5e-4);
  // Dropouts: 4 /s x 5 ms over ~2 s is ~8 runs per channel, ~100 in all: relative error ~10 %;
  // tolerance 35 %.
  const double expected = rec["artefacts"]["expected_dropout_fraction"];
  double f = 0;
  for (const auto& c : ch.names())
    f += ch.missing_fraction(c);
  f /= ch.n_channels();
  EXPECT_NEAR(f, expected, 0.35 * expected);
  // The encoder angle, unwrapped by the reader, follows the true angle within a count (0.1 deg)
  // outside dropouts; over dropouts the reader bridges along the speed integral.
  const auto ta = truth.column_values("angle_deg");
  double worst = 0;
  for (std::size_t k = 0; k < ta.size(); ++k)
    worst = std::max(worst,
                     std::abs(common::wrap_degrees(run.disc_angle_deg()[k] - ta[k] + 180) - 180));
  EXPECT_LT(worst, 0.5);
  // The stop and its tail: the disc stops, then stands still.
  const double t_stop = rec["stop_time_s"];
  EXPECT_GT(t_stop, 1.0);
  EXPECT_NEAR(ch.time_s().back(), t_stop + 0.2, 2e-3);
  // Cold displacement channels: the mid-plane run-out (1:20:30 default) dominates the inner face.
  EXPECT_TRUE(run.has_displacements());
  // Thermocouples from the thermal surrogate (the default without --sensors), with their noise.
  ASSERT_TRUE(run.has_temperatures());
  const double n_T = rec["artefacts"]["noise_std"]["temp_inner_C"];
  EXPECT_NEAR(residual_std(ch.values("temp_inner_C"), truth.column_values("temp_inner_C")), n_T,
              0.08 * n_T);
  EXPECT_EQ(rec["temperatures"], "thermal surrogate");
  // The run's channels.csv and dtv0.csv begin with their header (the spec's "First line:
  // header") and, like the record's truth_channels.csv, load with pandas and numpy as they are.
  for (const fs::path& f : {out / "channels.csv", out / "dtv0.csv"})
    EXPECT_EQ(slurp(f).rfind(f.filename() == "dtv0.csv" ? "angle_deg," : "time_s,", 0), 0u) << f;
  for (const fs::path& d : {out, fs::path(out.string() + ".synth")}) {
    const auto csv = test_support::python_csv_check(d);
    if (csv.available) {
      EXPECT_EQ(csv.status, 0) << csv.log;
    }
  }
}

TEST(SynthCommand, SurrogateThermocouplesHeatDuringTheStopAndCoolInTheTail) {
  // A 600 rpm stop from 50 C with a 3 s tail: the face heats while braking (heat in
  // eta M_b omega), peaks, and after standstill cools by conduction into the plate; both faces
  // read the same (symmetric surrogate); the heat-share effect scales the rise.
  auto rise = [&](const std::string& tag, const std::string& extra, double* t_peak) {
    const fs::path out = out_dir(tag);
    fs::remove_all(out);
    const Result r = run_synth("--output " + out.string() +
                                   " --quiet --set \"Stop/Initial speed=600\""
                                   " --set \"Measured run/Tail after standstill=3\""
                                   " --set \"Measured run/Sample rate=500\""
                                   " --set \"Measured run/Model output rate=4000\"" +
                                   extra,
                               tag);
    EXPECT_EQ(r.status, 0) << r.output;
    const common::CsvTable truth =
        common::read_csv(fs::path(out.string() + ".synth") / "truth_channels.csv");
    const auto t = truth.column_values("time_s");
    const auto Ti = truth.column_values("temp_inner_C");
    const auto To = truth.column_values("temp_outer_C");
    std::size_t k_peak = 0;
    for (std::size_t k = 0; k < Ti.size(); ++k) {
      EXPECT_NEAR(Ti[k], To[k], 1e-9);
      if (Ti[k] > Ti[k_peak])
        k_peak = k;
    }
    EXPECT_NEAR(Ti.front(), 50.0, 0.5);
    EXPECT_LT(Ti.back(), Ti[k_peak] - 1.0); // cools in the tail
    *t_peak = t[k_peak];
    return Ti[k_peak] - Ti.front();
  };
  double tp0 = 0, tp1 = 0;
  const double r0 = rise("tc-neutral", "", &tp0);
  const double r1 = rise("tc-share", " --set \"Effects/Heat share error/Scale=0.8\"", &tp1);
  EXPECT_GT(r0, 10.0);
  EXPECT_GT(tp0, 0.5);
  // Linear conduction, with h and radiation small: the rise scales with the heat share.
  EXPECT_NEAR(r1 / r0, 0.8, 0.02);
}

TEST(SynthCommand, SameSeedReproducesTheRunByteForByte) {
  for (const char* tag : {"seed-a", "seed-b"}) {
    fs::remove_all(out_dir(tag));
    ASSERT_EQ(run_synth("--output " + out_dir(tag).string() + short_stop, tag).status, 0);
  }
  EXPECT_EQ(slurp(out_dir("seed-a") / "channels.csv"), slurp(out_dir("seed-b") / "channels.csv"));
  fs::remove_all(out_dir("seed-c"));
  ASSERT_EQ(run_synth("--output " + out_dir("seed-c").string() + short_stop +
                          " --set \"Measured run/Seed=2\"",
                      "seed-c")
                .status,
            0);
  EXPECT_NE(slurp(out_dir("seed-a") / "channels.csv"), slurp(out_dir("seed-c") / "channels.csv"));
}

TEST(SynthCommand, WithoutEncoderTheReaderIntegratesTheSpeedFromTheInitialAngle) {
  const fs::path out = out_dir("no-encoder");
  fs::remove_all(out);
  const Result r = run_synth("--output " + out.string() + short_stop +
                                 " --set \"Measured run/Disc angle=initial angle\""
                                 " --set \"Stop/Initial disc angle=123\"",
                             "no-encoder");
  ASSERT_EQ(r.status, 0) << r.output;
  const MeasuredRun run = MeasuredRun::read(out);
  EXPECT_FALSE(run.channels().has("angle_deg"));
  EXPECT_EQ(run.angle_source(), closeloop::AngleSource::initial_angle);
  EXPECT_NEAR(*run.conditions().disc_angle_at_t0_deg, 123.0, 1e-9);
  // The reader integrates the noisy speed (0.5 rpm std at 2 kHz): the integral of the noise is a
  // random walk of std 6 dt sigma sqrt(N) ~ 0.1 deg after ~3400 samples, its maximum over the
  // stop ~ 0.3 deg. Tolerance 1 deg (~10 sigma) over ~1700 deg of rotation, while the disc turns
  // (in the tail the speed noise is clipped at 0, which biases the integral).
  const nlohmann::json rec =
      nlohmann::json::parse(slurp(fs::path(out.string() + ".synth") / "truth.json"));
  EXPECT_EQ(rec["initial_disc_angle_deg"], 123.0);
  const common::CsvTable truth =
      common::read_csv(fs::path(out.string() + ".synth") / "truth_channels.csv");
  EXPECT_FALSE(truth.has_column("angle_deg"));
  // Without an angle column in the truth, compare with the reader's own integral of the true
  // speed: a(t) = 123 + int 6 n dt.
  const auto t = truth.column_values("time_s");
  const auto n = truth.column_values("speed_rpm");
  double a = 123.0, worst = 0;
  for (std::size_t k = 1; k < t.size() && n[k] > 0; ++k) {
    a += 3.0 * (n[k] + n[k - 1]) * (t[k] - t[k - 1]);
    worst = std::max(worst, std::abs(run.disc_angle_deg()[k] - a));
  }
  EXPECT_LT(worst, 1.0);
}

TEST(SynthCommand, NoAngleAtAllGivesARunWhosePhaseMustBeEstimated) {
  const fs::path out = out_dir("no-angle");
  fs::remove_all(out);
  ASSERT_EQ(
      run_synth("--output " + out.string() + short_stop + " --set \"Measured run/Disc angle=none\"",
                "no-angle")
          .status,
      0);
  const MeasuredRun run = MeasuredRun::read(out);
  EXPECT_EQ(run.angle_source(), closeloop::AngleSource::unknown);
  EXPECT_TRUE(any_contains(run.missing_information(), "must be estimated"));
}

TEST(SynthCommand, VirtualSensorsBecomeChannelsAndOmittedDeclaredSensorsAreWarnedAbout) {
  // A stand-in for fe_thermal's sensors.csv: linear heating of both faces and a thermal growth.
  const fs::path sensors = fs::path(BRAKE_TEST_TMP) / "synth-sensors.csv";
  {
    std::ofstream os(sensors);
    // Comment lines as fe_thermal writes them: the displacement sensors' position is taken
    // from here (rig angle 45 deg instead of the rig's 90); the thermocouples' is not given.
    os << "# virtual sensors\n# displacement sensors: rig angle 45 deg; face position away\n"
          "# disp_*_1_um: radius 80 mm\n# disp_*_2_um: radius 100 mm\n";
    os << "time_s,angle_deg,temp_inner_C,temp_outer_C,disp_inner_2_um,"
          "disp_outer_2_um\n";
    for (int k = 0; k <= 40; ++k)
      os << 0.05 * k << ",0," << 50 + 20 * 0.05 * k << "," << 50 + 15 * 0.05 * k << ","
         << 3 * 0.05 * k << "," << 2 * 0.05 * k << "\n";
  }
  const fs::path out = out_dir("sensors");
  fs::remove_all(out);
  const Result r =
      run_synth("--output " + out.string() + " --sensors " + sensors.string() + short_stop +
                    " --set \"Measured run/Omitted channels=temp_outer_C\"",
                "sensors");
  ASSERT_EQ(r.status, 0) << r.output;
  const MeasuredRun run = MeasuredRun::read(out);
  EXPECT_TRUE(any_contains(run.warnings(), "'temp_outer_C', which is missing"));
  ASSERT_TRUE(run.channels().has("temp_inner_C"));
  ASSERT_EQ(run.conditions().displacement_sensors.size(), 2u);
  EXPECT_DOUBLE_EQ(run.conditions().displacement_sensors[0].angle_deg, 45.0);
  EXPECT_DOUBLE_EQ(run.conditions().displacement_sensors[0].radius_mm, 100.0);
  EXPECT_DOUBLE_EQ(run.conditions().thermocouples[0].angle_deg, 0.0); // the rig's default
  EXPECT_FALSE(run.channels().has("temp_outer_C"));
  // temp_inner_C = 50 + 20 t (+ 0.3 C noise) while the sensor file lasts (2 s), held after.
  const auto& t = run.channels().time_s();
  const auto& T = run.channels().values("temp_inner_C");
  double s = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] <= 2.0)
      s += (T[k] - (50 + 20 * t[k])) * (T[k] - (50 + 20 * t[k])), ++n;
  EXPECT_NEAR(std::sqrt(s / n), 0.3, 0.03);
}

// The FE's sensors.csv of today: header first, positions in the sidecar sensors.meta.json
// (docs/formats.md), in-process.
TEST(SyntheticRunSensors, PositionsOfTheFeSensorsAreTakenFromTheSidecar) {
  common::ParameterHandler prm;
  judder::JudderRunParameters::declare(prm);
  closeloop::MeasurementChain::Options::declare_parameters(prm);
  closeloop::SyntheticRun::Options::declare_parameters(prm);
  closeloop::declare_effect_parameters(prm);
  const auto jp = judder::JudderRunParameters::parse(prm);
  closeloop::SyntheticRun synth(jp, closeloop::SyntheticRun::Options::from_parameters(prm),
                                closeloop::MeasurementChain::Options::from_parameters(prm),
                                closeloop::make_effects(prm, jp));
  const fs::path d = fs::path(BRAKE_TEST_TMP) / "synth-sidecar";
  fs::remove_all(d);
  common::CsvMetadata meta;
  meta.properties["sensor_positions"] = {
      {"temp_inner_C", {{"radius_mm", 90.0}, {"rig_angle_deg", 10.0}}},
      {"disp_inner_2_um", {{"radius_mm", 100.0}, {"rig_angle_deg", 45.0}}}};
  common::write_csv(d / "sensors.csv", {"time_s", "temp_inner_C", "disp_inner_2_um"},
                    {{0, 50, 0}, {1, 60, 1}}, meta);
  synth.set_virtual_sensors(common::read_csv(d / "sensors.csv"));
  ASSERT_TRUE(synth.sensor_position("disp_inner_2_um"));
  EXPECT_EQ(synth.sensor_position("disp_inner_2_um")->radius_mm, 100.0);
  EXPECT_EQ(synth.sensor_position("disp_inner_2_um")->angle_deg, 45.0);
  EXPECT_EQ(synth.sensor_position("temp_inner_C")->radius_mm, 90.0);
  EXPECT_EQ(synth.sensor_position("temp_inner_C")->angle_deg, 10.0);
  // A position that is not a number is an error naming the sidecar and the entry.
  meta.properties["sensor_positions"]["disp_inner_2_um"]["radius_mm"] = "far";
  common::write_csv(d / "sensors.csv", {"time_s", "temp_inner_C", "disp_inner_2_um"},
                    {{0, 50, 0}, {1, 60, 1}}, meta);
  try {
    synth.set_virtual_sensors(common::read_csv(d / "sensors.csv"));
    ADD_FAILURE() << "no InputError";
  } catch (const common::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sensors.meta.json"), std::string::npos) << m;
    EXPECT_NE(m.find("disp_inner_2_um.radius_mm"), std::string::npos) << m;
  }
  // A position off the friction ring (66-120 mm at the defaults) by more than close-loop's 20 mm
  // margin went into run.json without a word, for close-loop to refuse (eighth probe: 400 mm).
  // The ring's edges are the defaults' pad radii, written here independently of the code.
  const auto refused = [&](const std::string& text) {
    try {
      synth.set_virtual_sensors(common::read_csv(d / "sensors.csv"));
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError for ") + text;
  };
  for (const double r : {400.0, 141.0, 45.0}) {
    meta.properties["sensor_positions"]["disp_inner_2_um"]["radius_mm"] = r;
    common::write_csv(d / "sensors.csv", {"time_s", "temp_inner_C", "disp_inner_2_um"},
                      {{0, 50, 0}, {1, 60, 1}}, meta);
    const std::string m = refused(std::to_string(r));
    EXPECT_NE(m.find("synth --sensors '" + (d / "sensors.csv").string() + "': its sidecar " +
                     (d / "sensors.meta.json").string() +
                     " (properties.sensor_positions.disp_inner_2_um.radius_mm) places "
                     "disp_inner_2_um at radius " +
                     common::cat(r) + " mm, more than 20 mm " + (r < 66 ? "inside" : "outside") +
                     " the friction ring [66, 120] mm"),
              std::string::npos)
        << m;
  }
  // 1e308 is finite: the message gives the bound it breaks (ninth probe).
  meta.properties["sensor_positions"]["disp_inner_2_um"]["radius_mm"] = 100.0;
  meta.properties["sensor_positions"]["disp_inner_2_um"]["rig_angle_deg"] = 1e308;
  common::write_csv(d / "sensors.csv", {"time_s", "temp_inner_C", "disp_inner_2_um"},
                    {{0, 50, 0}, {1, 60, 1}}, meta);
  EXPECT_NE(refused("1e308").find("disp_inner_2_um.rig_angle_deg must be a finite number of "
                                  "magnitude below 1e6 (mm or deg), found 1e+308"),
            std::string::npos);
  meta.properties["sensor_positions"]["disp_inner_2_um"]["rig_angle_deg"] = 45.0;
  // 20 mm outside is close-loop's limit, kept (a warning there, not an error).
  for (const double r : {140.0, 46.0}) {
    meta.properties["sensor_positions"]["disp_inner_2_um"]["radius_mm"] = r;
    common::write_csv(d / "sensors.csv", {"time_s", "temp_inner_C", "disp_inner_2_um"},
                      {{0, 50, 0}, {1, 60, 1}}, meta);
    EXPECT_NO_THROW(synth.set_virtual_sensors(common::read_csv(d / "sensors.csv"))) << r;
  }
  // The older layout's comments are checked the same way.
  std::ofstream(d / "old.csv") << "# thermocouples: radius 0.0957 mm, rig angle 0 deg\n"
                                  "time_s,temp_inner_C\n0,50\n1,60\n";
  try {
    synth.set_virtual_sensors(common::read_csv(d / "old.csv"));
    ADD_FAILURE() << "no InputError for a thermocouple at 0.0957 mm";
  } catch (const common::InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("its comment 'thermocouples: radius ... mm' places "
                                   "temp_inner_C at radius 0.0957 mm, more than 20 mm inside"),
        std::string::npos)
        << e.what();
  }
}

TEST(SynthCommand, OmittingARequiredChannelIsAnErrorNamingIt) {
  const Result r = run_synth("--output " + out_dir("bad").string() + short_stop +
                                 " --set \"Measured run/Omitted channels=torque_Nm\"",
                             "bad");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("Omitted channels"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("torque_Nm"), std::string::npos) << r.output;
}

TEST(SynthCommand, UnknownSensorColumnInSensorsFileIsAnErrorNamingIt) {
  const fs::path sensors = fs::path(BRAKE_TEST_TMP) / "synth-bad-sensors.csv";
  std::ofstream(sensors) << "time_s,temp_hub_C\n0,50\n1,60\n";
  const Result r = run_synth("--output " + out_dir("bad2").string() + " --sensors " +
                                 sensors.string() + short_stop,
                             "bad2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("temp_hub_C"), std::string::npos) << r.output;
}

TEST(SynthCommand, ThermalEffectWithFeSensorsIsAnErrorNamingTheEffect) {
  // The FE's virtual-sensor temperatures are given, not simulated: a thermal effect could not
  // act on them, so asking for both must fail rather than silently write the effect-free data.
  const fs::path sensors = fs::path(BRAKE_TEST_TMP) / "synth-fe-sensors.csv";
  std::ofstream(sensors) << "time_s,temp_inner_C,temp_outer_C\n0,50,50\n1,60,60\n";
  const Result r =
      run_synth("--output " + out_dir("bad3").string() + " --sensors " + sensors.string() +
                    short_stop + " --set \"Effects/Disc radiation/Emissivity=0.5\"",
                "bad3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("disc_radiation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--sensors"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out_dir("bad3") / "channels.csv"));
}

TEST(SynthCommand, OutputIsRequiredAndParametersArePrinted) {
  const Result r = run_synth("--quiet", "no-output");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--output"), std::string::npos) << r.output;
  const Result p = run_synth("--print-parameters", "print");
  EXPECT_EQ(p.status, 0);
  EXPECT_NE(p.output.find("Transducer gain offset"), std::string::npos);
  EXPECT_NE(p.output.find("[Hz] nominal sampling rate"), std::string::npos);
}
