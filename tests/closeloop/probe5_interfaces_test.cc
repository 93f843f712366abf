// An interface the fifth probe's fix added (docs/hardening.md): the inertia a run that declares
// none gets from the user's Stop/Rotating inertia (ForwardModel::Options).
#include "closeloop/forward_model.h"
#include "closeloop/measured_run.h"
#include "closeloop/run_requirements.h"
#include "closeloop_test_support.h"
#include "judder/judder_parameters.h"

#include "common/parameter_handler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using closeloop::MeasuredRun;
using closeloop_test::replace;

namespace {

// A complete stop, inertia declared (probe5_closeloop_test.cc's).
const std::string run_json = closeloop_test::small_stop_json("probe5", "16.3", false);

fs::path make_run(const std::string& name, const std::string& json = run_json) {
  return closeloop_test::write_run_folder(fs::path(BRAKE_TEST_TMP) / "probe5_interfaces" / name,
                                          json, closeloop_test::small_stop_channels());
}

} // namespace

// Where no run declares inertia_kgm2, the user's Stop/Rotating inertia is the run's inertia
// (the start of the inertia calibration); before, the reader's paper-rig default replaced it.
TEST(Probe5MeasuredRun, TheUsersInertiaIsTheModelsForARunThatDeclaresNone) {
  common::ParameterHandler prm;
  judder::JudderRunParameters::declare(prm);
  const auto jp = judder::JudderRunParameters::parse(prm);
  const MeasuredRun declared = MeasuredRun::read(make_run("fm_declared"));
  const MeasuredRun undeclared = MeasuredRun::read(
      make_run("fm_undeclared", replace(run_json, "  \"inertia_kgm2\": 16.3,\n", "")));
  closeloop::ForwardModel::Options o = closeloop::ForwardModel::Options::fast(500);
  EXPECT_DOUBLE_EQ(closeloop::ForwardModel::for_run(undeclared, jp, o).inertia_kgm2(), 34.0);
  o.undeclared_inertia_kgm2 = 16.0;
  EXPECT_DOUBLE_EQ(closeloop::ForwardModel::for_run(undeclared, jp, o).inertia_kgm2(), 16.0);
  EXPECT_DOUBLE_EQ(closeloop::ForwardModel::for_run(declared, jp, o).inertia_kgm2(), 16.3);
}

// The inertia the brake torque implies (MeasuredRun::implied_inertia) against the calibration's
// reach. The small stop by hand (probe5_closeloop_test.cc): 500 N m from the start speed 585.6 rpm
// (the median of the first 0.1 s) to standstill at 5 % of it, 28.8 rpm at t = 1.904 s: an
// impulse of 952 N m s over (585.6 - 28.8) 2 pi / 60 = 58.31 rad/s, 16.33 kg m^2. Undeclared,
// the calibration starts at the paper rig's 34 kg m^2 and reaches [17, 68]: 0.48 times is
// beyond it, a warning; from Stop/Rotating inertia = 16 it is within, none; a declared inertia
// is the reader's to check, none here.
TEST(Probe5MeasuredRun, AnUndeclaredInertiaBeyondTheCalibrationsReachIsNamed) {
  const fs::path dir =
      make_run("implied_undeclared", replace(run_json, "  \"inertia_kgm2\": 16.3,\n", ""));
  const MeasuredRun undeclared = MeasuredRun::read(dir);
  ASSERT_TRUE(undeclared.implied_inertia().has_value());
  EXPECT_NEAR(undeclared.implied_inertia()->inertia_kgm2, 16.33, 0.01);
  EXPECT_NEAR(undeclared.implied_inertia()->from_rpm, 585.6, 0.1);
  EXPECT_NEAR(undeclared.implied_inertia()->duration_s, 1.904, 0.002);

  const auto w = closeloop::check_undeclared_inertia(undeclared, dir, 34.0, "the default");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("inertia_kgm2 is not declared"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("implies a rotating inertia of 16.3"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("0.48"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("outside the calibration's range [0.5, 2]"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("(the default)"), std::string::npos) << w[0];
  EXPECT_TRUE(closeloop::check_undeclared_inertia(undeclared, dir, 16.0, "set").empty());
  EXPECT_TRUE(closeloop::check_undeclared_inertia(undeclared, dir, 32.0, "set").empty());
  EXPECT_EQ(closeloop::check_undeclared_inertia(undeclared, dir, 33.0, "set").size(), 1u);

  const fs::path declared_dir = make_run(
      "implied_declared", replace(run_json, "\"inertia_kgm2\": 16.3", "\"inertia_kgm2\": 40"));
  const MeasuredRun declared = MeasuredRun::read(declared_dir);
  EXPECT_TRUE(closeloop::check_undeclared_inertia(declared, declared_dir, 40.0, "x").empty());
}
