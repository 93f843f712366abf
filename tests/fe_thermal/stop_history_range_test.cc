// The stop history's samples against the stop the judder stage accepts (common/stop_ranges.h):
// a speed or pressure no stop can have is an error naming the file, the line, the column, the
// value and the range, where before the FE failed after its first steps with "air properties
// requested at 1116 °C", naming no input.
#include "common/errors.h"
#include "fe_thermal/stop_history.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

// A 1 s history at 1200 rpm and 45 bar, 11 rows; row `bad` (0-based) gets `column` = value.
fs::path history(const std::string& name, const std::string& column, double value, int bad = 4) {
  const fs::path file = fs::path(BRAKE_TEST_TMP) / "stop_history_range" / (name + ".csv");
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out.precision(10);
  out << "time_s,speed_rpm,pressure_bar,mu\n";
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i;
    out << t << "," << (column == "speed_rpm" && i == bad ? value : 1200.0 * (1 - 0.5 * t)) << ","
        << (column == "pressure_bar" && i == bad ? value : 45.0) << ",0.4\n";
  }
  return file;
}

std::string error_of(const fs::path& file) {
  try {
    (void)fe_thermal::StopHistory::read_csv(file, 1.0);
  } catch (const common::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " was accepted";
  return "";
}

#define EXPECT_HAS(msg, fragment)                                                                  \
  EXPECT_NE(std::string(msg).find(fragment), std::string::npos)                                    \
      << "message '" << (msg) << "' lacks '" << (fragment) << "'"

} // namespace

TEST(StopHistoryRange, APressureOfAHundredThousandBarIsAnErrorNamingLineColumnAndRange) {
  const auto m = error_of(history("p1e5", "pressure_bar", 1e5));
  EXPECT_HAS(m, "p1e5.csv:6, column 'pressure_bar': 100000 bar");
  EXPECT_HAS(m, "expected a brake pressure in [0, 1000] bar");
  EXPECT_HAS(m, "Stop/Line pressure");
}

TEST(StopHistoryRange, ASpeedOfTenMillionRpmIsAnErrorNamingLineColumnAndRange) {
  const auto m = error_of(history("n1e7", "speed_rpm", 1e7));
  EXPECT_HAS(m, "n1e7.csv:6, column 'speed_rpm': 10000000 rpm");
  EXPECT_HAS(m, "expected a disc speed in [0, 30000] rpm");
  EXPECT_HAS(m, "Stop/Initial speed");
}

TEST(StopHistoryRange, TheEdgesOfTheRangesAreAccepted) {
  // 1000 bar (a 500 bar line pressure's judder peaks) and 30000 rpm (the highest initial speed).
  EXPECT_NO_THROW(fe_thermal::StopHistory::read_csv(history("p1000", "pressure_bar", 1000.0), 1.0));
  EXPECT_NO_THROW(
      fe_thermal::StopHistory::read_csv(history("n30000", "speed_rpm", 30000.0, 0), 1.0));
  EXPECT_HAS(error_of(history("p1001", "pressure_bar", 1000.5)), "1000.5 bar");
}
