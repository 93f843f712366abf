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
const char* run_json = R"({
  "format": "brake-dyno-run/1",
  "name": "probe5",
  "initial_speed_rpm": 600.0,
  "line_pressure_bar": 40.0,
  "initial_disc_temperature_C": 50.0,
  "inertia_kgm2": 16.3,
  "sample_rate_Hz": 500.0,
  "thermocouples": [{"channel": "temp_inner_C", "face": "inner", "radius_mm": 95.7,
                     "angle_deg": 0.0}]
}
)";

std::string channels() {
  std::ostringstream os;
  os.precision(12);
  os << "time_s,speed_rpm,pressure_bar,torque_Nm,temp_inner_C\n";
  for (int k = 0; k * 0.002 <= 2.4 + 1e-12; ++k) {
    const double t = k * 0.002;
    const double n = std::max(0.0, 600.0 - 300.0 * t);
    os << t << "," << n << "," << (n > 0 ? 40.0 : 0.0) << "," << (n > 0 ? 500.0 : 0.0) << ","
       << 50.0 + 20.0 * std::min(t, 2.0) << "\n";
  }
  return os.str();
}

fs::path make_run(const std::string& name, const std::string& json = run_json) {
  return closeloop_test::write_run_folder(fs::path(BRAKE_TEST_TMP) / "probe5_interfaces" / name,
                                          json, channels());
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
