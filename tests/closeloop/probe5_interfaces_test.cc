// An interface the fifth probe's fix added (docs/hardening.md): the inertia a run that declares
// none gets from the user's Stop/Rotating inertia (ForwardModel::Options).
#include "closeloop/forward_model.h"
#include "closeloop/measured_run.h"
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
