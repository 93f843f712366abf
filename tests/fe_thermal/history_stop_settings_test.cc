// Sixth probe: where a stop history is given, Stop/Initial speed and Stop/Line pressure are not
// used (they set the constant-deceleration stop). `thermal --history` of a 300 rpm stop with
// --set 'Stop/Initial speed=1200', or of a 45 bar stop with 'Stop/Line pressure=200', exited 0
// with the history's results and no word. A setting the history contradicts is now named, with
// the measured-run reader's tolerance (closeloop/src/measured_run.cc): beyond [2/3, 1.5] times
// an error, beyond +-15 % a warning; the defaults, untouched, are never compared.
#include "thermal_test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path tmp(const std::string& name) {
  return fs::path(BRAKE_TEST_TMP) / "history_stop_settings" / name;
}

// A 0.3 s history from 300 rpm (to 290 rpm) at 45 bar with a +-5 bar pressure variation
// (timeseries.csv's columns). The variation is a third of the time above 45 bar, a third below and
// a third at it: its median while braking is 45 bar exactly.
fs::path write_300_rpm_history(const fs::path& file) {
  fs::create_directories(file.parent_path());
  std::ofstream f(file);
  f << "time_s,speed_rpm,pressure_bar,mu\n";
  const double variation[6] = {0, 0, 5, 0, 0, -5};
  for (int k = 0; k <= 30; ++k)
    f << 0.01 * k << ',' << 300.0 - k / 3.0 << ',' << 45.0 + variation[k % 6] << ",0.4\n";
  return file;
}

const std::string short_run = " --quiet --set 'Time stepping/End time=0.2'"
                              " --set 'Time stepping/Time step=0.05'"
                              " --set 'Time stepping/Output interval=0.05'"
                              " --set 'Coupling/Pressure grid angles=36' --set 'Output/Angles=36'";

#define EXPECT_HAS(text, fragment)                                                                 \
  EXPECT_NE((text).find(fragment), std::string::npos) << "expected '" << (fragment) << "' in:\n"   \
                                                      << (text)

} // namespace

TEST(HistoryStopSettings, ASpeedOrPressureTheHistoryContradictsIsAnErrorNamingBoth) {
  fs::remove_all(tmp("contradicts"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("contradicts/disc.msh"));
  const fs::path h = write_300_rpm_history(tmp("contradicts/h300.csv"));
  const auto run = [&](const std::string& name, const std::string& sets) {
    return fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " + h.string() +
                                            " --output " + tmp("contradicts/out-" + name).string() +
                                            short_run + sets,
                                        tmp("contradicts/" + name + ".log"));
  };
  auto r = run("speed", " --set 'Stop/Initial speed=1200'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Initial speed = 1200 rpm (default 1200)");
  r = run("speed", " --set 'Stop/Initial speed=1000'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Initial speed = 1000 rpm (default 1200), but the stop history '" +
                           h.string() +
                           "' starts at 300 rpm (column speed_rpm, first row; 0.3 "
                           "times the setting): the history governs the stop, the "
                           "setting is not used");
  EXPECT_FALSE(fs::exists(tmp("contradicts/out-speed")));
  r = run("pressure", " --set 'Stop/Line pressure=200'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Line pressure = 200 bar (default 45), but the stop history '" +
                           h.string() +
                           "' brakes at 45 bar (column pressure_bar, median while braking; 0.225 "
                           "times the setting)");
  EXPECT_HAS(r.output, "the history governs the stop, the setting is not used");
  EXPECT_FALSE(fs::exists(tmp("contradicts/out-pressure")));
  // Both: one message names both settings.
  r = run("both", " --set 'Stop/Initial speed=1000' --set 'Stop/Line pressure=20'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Initial speed = 1000 rpm");
  EXPECT_HAS(r.output, "; and Stop/Line pressure = 20 bar");
}

TEST(HistoryStopSettings, ASettingBeyondFifteenPercentWarnsAndOneTheHistoryAgreesWithIsQuiet) {
  fs::remove_all(tmp("agrees"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("agrees/disc.msh"));
  const fs::path h = write_300_rpm_history(tmp("agrees/h300.csv"));
  const auto run = [&](const std::string& name, const std::string& sets) {
    return fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " + h.string() +
                                            " --output " + tmp("agrees/out-" + name).string() +
                                            short_run + sets,
                                        tmp("agrees/" + name + ".log"));
  };
  auto r = run("warns", " --set 'Stop/Initial speed=250' --set 'Stop/Line pressure=55'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_HAS(r.output, "[thermal] warning: Stop/Initial speed = 250 rpm (default 1200), but the "
                       "stop history '" +
                           h.string() +
                           "' starts at 300 rpm (column speed_rpm, first row; 1.2 "
                           "times the setting): the history governs the stop");
  EXPECT_HAS(r.output, "[thermal] warning: Stop/Line pressure = 55 bar (default 45)");
  // The history's own stop (300 rpm, 45 bar: within 15 %); the defaults untouched beside a
  // 300 rpm history (what many tests and `run`'s thermal stage of a default case do); a
  // parameter file at the defaults (a thermal parameters.prm echoes them): no word.
  {
    std::ofstream(tmp("agrees/echo.prm")) << "subsection Stop\n  set Initial speed = 1200\n"
                                             "  set Line pressure = 45\nend\n";
  }
  for (const auto& [name, sets] :
       {std::pair<std::string, std::string>{"agrees", " --set 'Stop/Initial speed=300' --set "
                                                      "'Stop/Line pressure=42'"},
        {"defaults", ""},
        {"echo", " " + tmp("agrees/echo.prm").string()}}) {
    r = run(name, sets);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(tmp("agrees/out-" + name) / "dtvT.csv"));
  }
}

// Left by the sixth probe: Stop/Stop duration and Stop/Friction coefficient (the constant-
// deceleration stop's) are not used beside a history either, and were not compared with it. A
// 1 s stop from 300 rpm to standstill (linear) with mu = 0.4: its stop duration is where the
// speed first falls to 1 % of its start (0.99 s), its mu the median while braking (0.4).
TEST(HistoryStopSettings, AStopDurationOrFrictionTheHistoryContradictsIsNamed) {
  fs::remove_all(tmp("duration"));
  const fs::path mesh = fe_thermal_test::write_disc_mesh(tmp("duration/disc.msh"));
  const fs::path h = tmp("duration/stop.csv");
  {
    std::ofstream f(h);
    f << "time_s,speed_rpm,pressure_bar,mu\n";
    for (int k = 0; k <= 100; ++k)
      f << 0.01 * k << ',' << 300.0 * (1 - 0.01 * k) << ",45,0.4\n";
  }
  const auto run = [&](const std::string& name, const std::string& sets) {
    return fe_thermal_test::run_thermal("--mesh " + mesh.string() + " --history " + h.string() +
                                            " --output " + tmp("duration/out-" + name).string() +
                                            short_run + sets,
                                        tmp("duration/" + name + ".log"));
  };
  auto r = run("duration", " --set 'Stop/Stop duration=3'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Stop duration = 3 s (default 6.15), but the stop history '" +
                           h.string() + "' stops at 0.99");
  EXPECT_HAS(r.output, "s (column speed_rpm, first at 1 % of its start; 0.33");
  EXPECT_HAS(r.output, "the history governs the stop, the setting is not used");
  EXPECT_FALSE(fs::exists(tmp("duration/out-duration")));
  r = run("friction", " --set 'Stop/Friction coefficient=0.2'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_HAS(r.output, "Stop/Friction coefficient = 0.2 (default 0.413), but the stop history '" +
                           h.string() +
                           "' brakes with mu 0.4 (column mu, median while braking; 2 times the "
                           "setting)");
  // Within [2/3, 1.5] but beyond 15 %: a warning; the history's own values: no word.
  r = run("warns", " --set 'Stop/Friction coefficient=0.48'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_HAS(r.output, "[thermal] warning: Stop/Friction coefficient = 0.48 (default 0.413)");
  r = run("agrees", " --set 'Stop/Stop duration=1' --set 'Stop/Friction coefficient=0.4'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}
