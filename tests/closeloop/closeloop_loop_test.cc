// `brake-judder close-loop` end to end: synthetic runs (brake-judder synth, 300 rpm stops of
// ~1.7 s, default noise) with one undeclared effect each; the loop must rank it first, fit its
// parameter within the stated tolerance of the truth, and cut the model error (feature excess,
// in noise units) to at most a third. Clean data: nothing added. Two effects: both found. A run
// without displacement sensors: works, says what it could not test. Bad input: exit 2 naming the
// culprit.
#include "closeloop_test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using closeloop_test::fitted;
using closeloop_test::run_exe;
using Result = closeloop_test::ExeResult;

const std::string short_stop = " --quiet --set \"Stop/Initial speed=300\""
                               " --set \"Measured run/Tail after standstill=0.2\""
                               " --set \"Measured run/Model output rate=8000\""
                               " --set \"Measured run/Cold displacement channels=true\"";

fs::path dir(const std::string& tag) {
  return fs::path(BRAKE_TEST_TMP) / ("closeloop-" + tag);
}

// synth with `effect_args`, then close-loop --fast over the judder-side library; summary.json.
nlohmann::json synth_and_close(const std::string& tag,
                               const std::string& effect_args,
                               const std::string& loop_args = "--effects a,g,h,i,j") {
  return closeloop_test::synth_and_close(dir(tag), short_stop + effect_args, loop_args);
}

void expect_first_and_error_cut(const nlohmann::json& j, const std::string& effect) {
  ASSERT_FALSE(j.is_null());
  ASSERT_GE(j["added"].size(), 1u) << j["verdict"];
  EXPECT_EQ(j["added"][0]["effect"], effect) << j["verdict"];
  EXPECT_EQ(j["steps"][0]["ranking"][0]["effect"], effect);
  const double before = j["excess_before"], after = j["excess_after"];
  EXPECT_GT(before, 3.0); // the effect is well above the noise
  EXPECT_LE(after, before / 3.0) << "excess before " << before << ", after " << after;
}

} // namespace

TEST(CloseLoop, UndeclaredHubRunoutIsRankedFirstFittedAndRemoved) {
  const auto j = synth_and_close("hub", " --set \"Effects/Hub run-out/Amplitude=30\""
                                        " --set \"Effects/Hub run-out/Phase=60\"");
  expect_first_and_error_cut(j, "hub_runout");
  const auto& a = j["added"][0];
  EXPECT_NEAR(fitted(a, "hub_runout_amplitude"), 30.0, 1.5); // 5 %
  EXPECT_NEAR(std::remainder(fitted(a, "hub_runout_phase") - 60.0, 360.0), 0.0, 3.0);
  EXPECT_EQ(j["added"].size(), 1u) << j["verdict"];
}

TEST(CloseLoop, UndeclaredTransducerGainAndOffsetAreRankedFirstAndFitted) {
  const auto j = synth_and_close("transducer", " --set \"Effects/Transducer gain offset/"
                                               "Pressure gain=1.05\""
                                               " --set \"Effects/Transducer gain offset/"
                                               "Torque offset=15\"");
  expect_first_and_error_cut(j, "transducer_gain_offset");
  const auto& a = j["added"][0];
  EXPECT_NEAR(fitted(a, "pressure_gain"), 1.05, 0.005);
  EXPECT_NEAR(fitted(a, "torque_offset"), 15.0, 3.0);
  EXPECT_NEAR(fitted(a, "torque_gain"), 1.0, 0.01);
}

TEST(CloseLoop, UndeclaredThermoMechanicalDtvGrowthIsRankedFirstAndFitted) {
  const auto j = synth_and_close("tm", " --set \"Effects/Thermo-mechanical DTV/Amplitude=15\"");
  expect_first_and_error_cut(j, "thermo_mechanical_dtv");
  EXPECT_NEAR(fitted(j["added"][0], "dtvT_2nd_order_amplitude"), 15.0, 1.5); // 10 %
}

TEST(CloseLoop, UndeclaredPressureDependentPadStiffnessIsRankedFirstAndFitted) {
  // At 25 bar, 20 bar below the reference: k_p x (1 - 0.015 x 20) = 0.7 k_p.
  const auto j = synth_and_close("pad", " --set \"Stop/Line pressure=25\""
                                        " --set \"Effects/Pad stiffness pressure/"
                                        "Sensitivity=0.015\"");
  expect_first_and_error_cut(j, "pad_stiffness_pressure");
  EXPECT_NEAR(fitted(j["added"][0], "pad_stiffness_sensitivity"), 0.015, 0.003); // 20 %
}

TEST(CloseLoop, UndeclaredCaliperMountResonanceIsRankedFirstAndFitted) {
  // 2nd order sweeps 10 Hz -> 0 during the 300 rpm stop: through the 8 Hz mount mode.
  const auto j = synth_and_close("mount", " --set \"Effects/Caliper mount/Compliance=20\""
                                          " --set \"Effects/Caliper mount/Frequency=8\""
                                          " --set \"Effects/Caliper mount/Damping ratio=0.05\"");
  expect_first_and_error_cut(j, "caliper_mount_resonance");
  const auto& a = j["added"][0];
  EXPECT_NEAR(fitted(a, "mount_compliance"), 20.0, 4.0); // 20 %
  EXPECT_NEAR(fitted(a, "mount_frequency"), 8.0, 0.4);   // 5 %
}

TEST(CloseLoop, CleanRunAddsNoEffect) {
  const auto j = synth_and_close("clean", "");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["added"].size(), 0u) << j["verdict"];
  EXPECT_NE(j["verdict"].get<std::string>().find("no significant missing effect"),
            std::string::npos)
      << j["verdict"];
}

TEST(CloseLoop, TwoUndeclaredEffectsHubRunoutAndTransducerAreBothFound) {
  const auto j = synth_and_close("two",
                                 " --set \"Effects/Hub run-out/Amplitude=30\""
                                 " --set \"Effects/Hub run-out/Phase=200\""
                                 " --set \"Effects/Transducer gain offset/"
                                 "Pressure gain=1.04\"",
                                 "--effects h,j,i");
  ASSERT_FALSE(j.is_null());
  ASSERT_EQ(j["added"].size(), 2u) << j["verdict"];
  std::set<std::string> found = {j["added"][0]["effect"], j["added"][1]["effect"]};
  EXPECT_TRUE(found.count("hub_runout") && found.count("transducer_gain_offset"));
  for (const auto& a : j["added"]) {
    if (a["effect"] == "hub_runout")
      EXPECT_NEAR(fitted(a, "hub_runout_amplitude"), 30.0, 1.5);
    else
      EXPECT_NEAR(fitted(a, "pressure_gain"), 1.04, 0.005);
  }
  EXPECT_LE(j["excess_after"].get<double>(), j["excess_before"].get<double>() / 3);
}

TEST(CloseLoop, RunWithoutDisplacementsOrTemperaturesWorksAndSaysWhatItCouldNotTest) {
  const auto j =
      synth_and_close("nodisp",
                      " --set \"Measured run/Omitted channels=disp_inner_1_um, disp_inner_2_um, "
                      "disp_inner_3_um, disp_outer_1_um, disp_outer_2_um, disp_outer_3_um, "
                      "temp_inner_C, temp_outer_C\""
                      " --set \"Measured run/Declare omitted channels=false\""
                      " --set \"Effects/Transducer gain offset/Torque gain=0.95\"",
                      "--effects g,h,j");
  ASSERT_FALSE(j.is_null());
  ASSERT_GE(j["added"].size(), 1u) << j["verdict"];
  EXPECT_EQ(j["added"][0]["effect"], "transducer_gain_offset");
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
