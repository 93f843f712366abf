// `brake-judder close-loop` end to end on data its own model did not make: synthetic runs whose
// truth model differs from the loop's baseline the way a real rig does (`Discrepant truth/Seed`:
// the friction law's velocity reading and coefficients, auxiliary friction, stiffnesses, masses,
// inertia; the loop sees only the run folder), 300 rpm stops of ~1.7 s with the synth's default
// noise, encoder and sampling. Each test is one representative case of the validation matrix
// (scripts/validate-closeloop.sh, docs/closeloop.md "Validation"):
//   - an undeclared effect is found after the calibration, ranked first, within 15 % of the
//     truth, alone; the held-out error falls; max BPV and BTV move toward the measured values;
//   - a discrepant truth without effect: only the calibration, nothing added;
//   - an effect outside the library: "not explained", with its channel and order named;
//   - effects confounded with the calibration in one run (fade vs the friction curve, the pad
//     stiffness's pressure dependence vs the caliper stiffness) are reported as not identifiable
//     there and separated by a campaign of runs;
//   - bad input: exit 2 naming the culprit.
#include "../support/python_csv_check.h"
#include "closeloop_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using closeloop_test::added_effect;
using closeloop_test::fitted;
using closeloop_test::run_exe;
using Result = closeloop_test::ExeResult;

std::string short_stop(int seed, const std::string& tail_s = "0.2") {
  return " --quiet --set \"Stop/Initial speed=300\""
         " --set \"Measured run/Tail after standstill=" +
         tail_s +
         "\""
         " --set \"Measured run/Model output rate=8000\""
         " --set \"Measured run/Cold displacement channels=true\""
         " --set \"Discrepant truth/Seed=" +
         std::to_string(seed) + "\"";
}

fs::path dir(const std::string& tag) {
  return fs::path(BRAKE_TEST_TMP) / ("closeloop-" + tag);
}

nlohmann::json synth_and_close(const std::string& tag,
                               int seed,
                               const std::string& effect_args,
                               const std::string& loop_args = "",
                               const std::string& tail_s = "0.2") {
  return closeloop_test::synth_and_close(dir(tag), short_stop(seed, tail_s) + effect_args,
                                         loop_args);
}

// The acceptance for one effect: ranked first after calibration, added alone, the
// held-out error falls, max BPV and BTV move toward measured (or the report says why not).
void expect_found_alone(const nlohmann::json& j, const std::string& effect) {
  ASSERT_FALSE(j.is_null());
  ASSERT_FALSE(j["steps"].empty());
  EXPECT_EQ(j["steps"][0]["ranking"][0]["effect"], effect) << j["verdict"];
  ASSERT_EQ(j["added"].size(), 1u) << j["verdict"];
  EXPECT_EQ(j["added"][0]["effect"], effect) << j["verdict"];
  EXPECT_LT(j["excess_after_held_out"].get<double>(), j["excess_before_held_out"].get<double>());
  EXPECT_LE(j["excess_after"].get<double>(), j["excess_before"].get<double>() / 3);
  for (const auto& run : j["runs"]) {
    const auto& b = run["errors_before"]["all"];
    const auto& a = run["errors_after"]["all"];
    const double pm = b["max_bpv_measured_bar"], pb = b["max_bpv_simulated_bar"],
                 pa = a["max_bpv_simulated_bar"];
    const double tm = b["max_btv_measured_Nm"], tb = b["max_btv_simulated_Nm"],
                 ta = a["max_btv_simulated_Nm"];
    std::string notes;
    for (const auto& n : j["notes"])
      notes += n.get<std::string>() + "\n";
    if (std::abs(pa - pm) > std::abs(pb - pm) + 0.005 * pm) {
      EXPECT_NE(notes.find("max BPV"), std::string::npos) << "BPV " << pb << " -> " << pa;
    }
    if (std::abs(ta - tm) > std::abs(tb - tm) + 0.005 * tm) {
      EXPECT_NE(notes.find("max BTV"), std::string::npos) << "BTV " << tb << " -> " << ta;
    }
  }
}

} // namespace

TEST(CloseLoop, ThermoMechanicalGrowthOnADiscrepantRigIsFoundAfterCalibration) {
  const auto j = synth_and_close("tm", 31, " --set \"Effects/Thermo-mechanical DTV/Amplitude=15\"");
  ASSERT_NO_FATAL_FAILURE(expect_found_alone(j, "thermo_mechanical_dtv"));
  EXPECT_NEAR(fitted(j["added"][0], "dtvT_2nd_order_amplitude"), 15.0, 0.15 * 15);
  // The calibration ran first and the report sets the growth beside the FE's scaled number.
  EXPECT_FALSE(j["calibration"].empty());
  std::ifstream report(dir("tm") / "loop" / "report.md");
  std::stringstream ss;
  ss << report.rdbuf();
  EXPECT_NE(ss.str().find("Beside the FE"), std::string::npos);
  EXPECT_NE(ss.str().find("## Calibrated baseline"), std::string::npos);
}

TEST(CloseLoop, HubRunoutOnADiscrepantRigIsFoundAfterCalibration) {
  const auto j = synth_and_close("hub", 32,
                                 " --set \"Effects/Hub run-out/Amplitude=30\""
                                 " --set \"Effects/Hub run-out/Phase=60\"");
  ASSERT_NO_FATAL_FAILURE(expect_found_alone(j, "hub_runout"));
  EXPECT_NEAR(fitted(j["added"][0], "hub_runout_amplitude"), 30.0, 0.15 * 30);
  EXPECT_NEAR(std::remainder(fitted(j["added"][0], "hub_runout_phase") - 60.0, 360.0), 0.0, 5.0);
}

TEST(CloseLoop, CaliperMountResonanceOnADiscrepantRigIsFoundAfterCalibration) {
  // The 2nd order sweeps 10 Hz -> 0 during the 300 rpm stop: through the 8 Hz mount mode.
  const auto j = synth_and_close("mount", 33,
                                 " --set \"Effects/Caliper mount/Compliance=20\""
                                 " --set \"Effects/Caliper mount/Frequency=8\""
                                 " --set \"Effects/Caliper mount/Damping ratio=0.05\"");
  ASSERT_NO_FATAL_FAILURE(expect_found_alone(j, "caliper_mount_resonance"));
  EXPECT_NEAR(fitted(j["added"][0], "mount_compliance"), 20.0, 0.15 * 20);
  EXPECT_NEAR(fitted(j["added"][0], "mount_frequency"), 8.0, 0.15 * 8);
}

TEST(CloseLoop, TransducerErrorsOnADiscrepantRigAreFoundAsTheCombinationTheRunIdentifies) {
  // At one line pressure a pressure gain and a pressure offset show only as gain x P0 + offset:
  // the loop holds one of them and fits the reading error at 45 bar (0.05 x 45 = 2.25 bar);
  // the torque offset shows after standstill (0.5 s tail) and in the speed balance.
  const auto j = synth_and_close("transducer", 34,
                                 " --set \"Effects/Transducer gain offset/Pressure gain=1.05\""
                                 " --set \"Effects/Transducer gain offset/Torque offset=15\"",
                                 "", "0.5");
  ASSERT_NO_FATAL_FAILURE(expect_found_alone(j, "transducer_gain_offset"));
  const auto& a = j["added"][0];
  const double error_at_45 = fitted(a, "pressure_gain") * 45 + fitted(a, "pressure_offset") - 45;
  EXPECT_NEAR(error_at_45, 2.25, 0.15 * 2.25);
  EXPECT_NEAR(fitted(a, "torque_offset"), 15.0, 0.15 * 15);
  EXPECT_NEAR(fitted(a, "torque_gain"), 1.0, 0.01);
  const bool held = a["parameters"]["pressure_gain"]["unidentified"].get<bool>() ||
                    a["parameters"]["pressure_offset"]["unidentified"].get<bool>();
  EXPECT_TRUE(held) << "gain and offset are not separable at one pressure";
}

TEST(CloseLoop, DiscrepantRigsWithoutAnEffectGetOnlyTheCalibration) {
  for (const int seed : {35, 36}) {
    const auto j = synth_and_close("clean-" + std::to_string(seed), seed, "");
    ASSERT_FALSE(j.is_null());
    EXPECT_EQ(j["added"].size(), 0u) << "seed " << seed << ": " << j["verdict"];
    EXPECT_LT(j["excess_before"].get<double>(), j["excess_default"].get<double>() / 10)
        << "the calibration explains the rig's difference";
  }
}

TEST(CloseLoop, ThePapersStopOnTheDefaultRigKeepsTheDefaultFrictionCurve) {
  // The synth's defaults (the paper's 45 bar / 1200 rpm stop of 6.4 s, the loop's own baseline
  // as the truth, with noise): the friction pre-fit's quasi-static torque is fitted to the noise
  // by several curves (a velocity reading 20 times the true one among them), of which the judder
  // model tells the true one apart by a factor 10^4 in its residual. The calibration must start
  // from the curve the judder model prefers: before it did, it ended at a curve 20 times off in
  // speed with 120 times the default's excess (found by a hostile-input probe).
  const fs::path d = dir("default-rig");
  fs::remove_all(d);
  const Result s = run_exe("synth --quiet --output " + (d / "run").string(), "default-rig-synth");
  ASSERT_EQ(s.status, 0) << s.output;
  const Result c =
      run_exe("close-loop " + (d / "run").string() + " --output " + (d / "loop").string() +
                  " --fast --quiet --set \"Close loop/Plots=false\"",
              "default-rig-loop");
  ASSERT_EQ(c.status, 0) << c.output;
  std::ifstream in(d / "loop" / "summary.json");
  nlohmann::json j;
  in >> j;
  EXPECT_EQ(j["added"].size(), 0u) << j["verdict"];
  EXPECT_LT(j["excess_before"].get<double>(), 2.0 * j["excess_default"].get<double>())
      << "the calibration made the default rig's model worse";
  std::map<std::string, double> cal;
  for (const auto& p : j["calibration"])
    cal[p["effect"].get<std::string>() + "." + p["parameter"].get<std::string>()] =
        p["value"].get<double>();
  EXPECT_NEAR(cal.at("friction_curve.friction_level"), 1.0, 0.02);
  EXPECT_NEAR(cal.at("friction_curve.friction_speed_scale_log10"), 0.0, 0.05);
  EXPECT_NEAR(cal.at("friction_curve.friction_asymptote_ratio"), 1.0, 0.02);
  EXPECT_NEAR(cal.at("caliper_stiffness.inner_path_stiffness_scale"), 1.0, 0.02);
  EXPECT_NEAR(cal.at("caliper_stiffness.outer_path_stiffness_scale"), 1.0, 0.02);
}

TEST(CloseLoop, ATorqueTransducerLagOutsideTheLibraryIsNotExplainedAndNamed) {
  const auto j = synth_and_close("lag", 37, " --set \"Effects/Torque transducer lag/Lag=5\"");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["added"].size(), 0u) << j["verdict"];
  const std::string v = j["verdict"];
  EXPECT_NE(v.find("not explained"), std::string::npos) << v;
  EXPECT_NE(v.find("torque_Nm, order 2"), std::string::npos) << v;
}

TEST(CloseLoop, AThirdOrderGrowthOutsideTheLibraryIsNotExplainedAndNamed) {
  const auto j =
      synth_and_close("order3", 38, " --set \"Effects/Third-order DTV growth/Amplitude=15\"");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["added"].size(), 0u) << j["verdict"];
  const std::string v = j["verdict"];
  EXPECT_NE(v.find("not explained"), std::string::npos) << v;
  EXPECT_NE(v.find("order 3"), std::string::npos) << v;
}

TEST(CloseLoop, FadeConfoundedWithTheFrictionCurveInOneRunIsSeparatedByACampaign) {
  // One run: a fade and a friction curve that falls with speed look alike (the disc heats as
  // it slows): not identifiable, and not added. Three runs (300 and 450 rpm from 50 C, 300 rpm
  // from 150 C) share the rig's curve and fade; at the same speed the disc is at different
  // temperatures, which only the fade explains.
  const std::string common = " --quiet --set \"Measured run/Tail after standstill=0.2\""
                             " --set \"Measured run/Model output rate=8000\""
                             " --set \"Measured run/Cold displacement channels=true\""
                             " --set \"Discrepant truth/Seed=39\""
                             " --set \"Effects/Friction fade/Coefficient=1.2e-3\"";
  const auto one = closeloop_test::synth_campaign_and_close(dir("fade-one"), common,
                                                            {" --set \"Stop/Initial speed=300\""});
  ASSERT_FALSE(one.is_null());
  EXPECT_TRUE(added_effect(one, "friction_fade").is_null()) << one["verdict"];
  std::string nid;
  for (const auto& s : one["not_identifiable"])
    nid += s.get<std::string>() + "\n";
  EXPECT_NE(nid.find("friction_fade"), std::string::npos) << nid << one["verdict"];

  const auto j = closeloop_test::synth_campaign_and_close(
      dir("fade-campaign"), common,
      {" --set \"Stop/Initial speed=300\"", " --set \"Stop/Initial speed=450\"",
       " --set \"Stop/Initial speed=300\" --set \"Stop/Initial disc temperature=150\""});
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["steps"][0]["ranking"][0]["effect"], "friction_fade") << j["verdict"];
  const auto fade = added_effect(j, "friction_fade");
  ASSERT_FALSE(fade.is_null()) << j["verdict"];
  EXPECT_EQ(j["added"].size(), 1u) << j["verdict"];
  EXPECT_NEAR(fitted(fade, "fade_coefficient"), 1.2e-3, 0.15 * 1.2e-3);
  EXPECT_LT(j["excess_after_held_out"].get<double>(), j["excess_before_held_out"].get<double>());
}

TEST(CloseLoop, PadStiffnessPressureDependenceIsSeparatedFromTheCaliperByAPressureCampaign) {
  // k_p (1 + beta (P - 45 bar)): in one run a stiffness scale like the caliper's calibration;
  // at 25, 35 and 45 bar with one shared caliper, only beta explains the trend with pressure.
  const auto j = closeloop_test::synth_campaign_and_close(
      dir("pad-campaign"),
      short_stop(40) + " --set \"Effects/Pad stiffness pressure/Sensitivity=0.015\"",
      {" --set \"Stop/Line pressure=25\"", " --set \"Stop/Line pressure=35\"",
       " --set \"Stop/Line pressure=45\""});
  ASSERT_FALSE(j.is_null());
  const auto pad = added_effect(j, "pad_stiffness_pressure");
  ASSERT_FALSE(pad.is_null()) << j["verdict"];
  EXPECT_EQ(j["added"].size(), 1u) << j["verdict"];
  EXPECT_NEAR(fitted(pad, "pad_stiffness_sensitivity"), 0.015, 0.15 * 0.015);
}

TEST(CloseLoop, RunWithoutDisplacementsOrTemperaturesWorksAndSaysWhatItCouldNotTest) {
  const auto j = synth_and_close(
      "nodisp", 41,
      " --set \"Measured run/Omitted channels=disp_inner_1_um, disp_inner_2_um, "
      "disp_inner_3_um, disp_outer_1_um, disp_outer_2_um, disp_outer_3_um, "
      "temp_inner_C, temp_outer_C\""
      " --set \"Measured run/Declare omitted channels=false\""
      " --set \"Effects/Hub run-out/Amplitude=30\" --set \"Effects/Hub run-out/Phase=60\"",
      "--effects g,h,j");
  ASSERT_FALSE(j.is_null());
  ASSERT_GE(j["added"].size(), 1u) << j["verdict"];
  EXPECT_EQ(j["added"][0]["effect"], "hub_runout");
  std::string not_tested;
  for (const auto& s : j["not_tested"])
    not_tested += s.get<std::string>() + "\n";
  EXPECT_NE(not_tested.find("displacement"), std::string::npos) << not_tested;
  EXPECT_NE(not_tested.find("thermocouple"), std::string::npos) << not_tested;
  std::ifstream report(dir("nodisp") / "loop" / "report.md");
  std::stringstream ss;
  ss << report.rdbuf();
  EXPECT_NE(ss.str().find("What could not be tested"), std::string::npos);
  EXPECT_NE(ss.str().find("figures not drawn"), std::string::npos);
  // Every table of the run folder (the measured-run format) and of the loop's folder loads with
  // pandas and numpy as it is (docs/formats.md).
  const auto csv = test_support::python_csv_check(
      dir("nodisp"), "run/channels.csv run/dtv0.csv loop/channels_before_after.csv "
                     "loop/residual_features.csv");
  if (csv.available) {
    EXPECT_EQ(csv.status, 0) << csv.log;
  }
}

TEST(CloseLoopBadInput, MissingRunFolderExitsTwoNamingIt) {
  const Result r =
      run_exe("close-loop /nonexistent/run-42 --output " + (dir("bad1") / "out").string(),
              "closeloop-bad1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/nonexistent/run-42"), std::string::npos) << r.output;
}

TEST(CloseLoopBadInput, UnknownEffectNameExitsTwoNamingIt) {
  const fs::path run =
      fs::path(BRAKE_SOURCE_DIR) / "closeloop/examples/synthetic-stop-45bar-1200rpm";
  const Result r = run_exe("close-loop " + run.string() + " --output " +
                               (dir("bad2") / "out").string() + " --effects h,warp_drive",
                           "closeloop-bad2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("warp_drive"), std::string::npos) << r.output;
}

TEST(CloseLoopBadInput, ATestEffectOfTheSynthIsNoCandidate) {
  const fs::path run =
      fs::path(BRAKE_SOURCE_DIR) / "closeloop/examples/synthetic-stop-45bar-1200rpm";
  const Result r = run_exe("close-loop " + run.string() + " --output " +
                               (dir("bad4") / "out").string() + " --effects t1",
                           "closeloop-bad4");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("torque_transducer_lag"), std::string::npos) << r.output;
}

TEST(CloseLoopBadInput, BadBaselineParameterFileExitsTwoNamingTheEntry) {
  fs::create_directories(dir("bad3"));
  const fs::path prm = dir("bad3") / "baseline.prm";
  {
    std::ofstream o(prm);
    o << "subsection Stop\n  set Line presure = 45\nend\n";
  }
  const fs::path run =
      fs::path(BRAKE_SOURCE_DIR) / "closeloop/examples/synthetic-stop-45bar-1200rpm";
  const Result r = run_exe("close-loop " + run.string() + " " + prm.string() + " --output " +
                               (dir("bad3") / "out").string(),
                           "closeloop-bad3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("Line presure"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir("bad3") / "out" / "summary.json"));
}
