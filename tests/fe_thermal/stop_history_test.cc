// The FE's stop history (the judder's timeseries.csv): the continuous disc angle comes from the
// `revolutions` column's whole turns and `angle_deg`'s angle within the turn, exact at any
// speed and sample rate; the two columns must agree.
#include "common/errors.h"
#include "fe_thermal/stop_history.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

namespace {

namespace fs = std::filesystem;

// A constant-speed history at `rpm`, one row every dt_s, angle written the judder's way.
fs::path write_history(const std::string& name,
                       double rpm,
                       double dt_s,
                       int n_rows,
                       bool with_revolutions,
                       double revolution_error = 0) {
  const fs::path file = fs::path(BRAKE_TEST_TMP) / "stop_history" / (name + ".csv");
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << "time_s,speed_rpm,angle_deg," << (with_revolutions ? "revolutions," : "")
      << "pressure_bar,mu\n"
      << std::setprecision(10);
  const double a0 = 30.0;
  for (int i = 0; i < n_rows; ++i) {
    const double t = i * dt_s, turns = rpm / 60.0 * t;
    const double a = std::fmod(a0 + 360.0 * turns, 360.0);
    out << t << "," << rpm << "," << a << ",";
    if (with_revolutions)
      out << turns + (i == n_rows / 2 ? revolution_error : 0.0) << ",";
    out << "45,0.4\n";
  }
  return file;
}

TEST(StopHistory, TheAngleIsContinuousAtMoreThanHalfATurnPerSample) {
  // 3000 rpm sampled every 13 ms: 0.65 turns (234 deg) between rows. From angle_deg alone the
  // turns cannot be told (a wrap looks like a step back); the revolutions column tells them.
  const double rpm = 3000, dt = 0.013;
  const auto h =
      fe_thermal::StopHistory::read_csv(write_history("fast", rpm, dt, 40, true), 39 * dt);
  for (int i = 0; i < 40; ++i) {
    const double t = i * dt;
    EXPECT_NEAR(h.angle_deg(t), 30.0 + 360.0 * rpm / 60.0 * t, 1e-6) << "t = " << t;
  }
}

TEST(StopHistory, WithoutRevolutionsTheWrappedAngleIsUnwrappedAtModerateSampling) {
  const double rpm = 1200, dt = 0.005; // 36 deg per row
  const auto h =
      fe_thermal::StopHistory::read_csv(write_history("slow", rpm, dt, 200, false), 199 * dt);
  EXPECT_NEAR(h.angle_deg(199 * dt), 30.0 + 360.0 * rpm / 60.0 * 199 * dt, 1e-6);
}

TEST(StopHistory, RevolutionsThatContradictTheAngleAreAnInputErrorNamingTheLine) {
  const fs::path f = write_history("inconsistent", 1200, 0.005, 100, true, 0.25);
  try {
    (void)fe_thermal::StopHistory::read_csv(f, 0.49);
    FAIL() << "accepted";
  } catch (const common::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(f.string()), std::string::npos) << m;
    EXPECT_NE(m.find("revolutions"), std::string::npos) << m;
    EXPECT_NE(m.find(":52"), std::string::npos) << m; // row 50 is line 52 (header = line 1)
  }
}

} // namespace
