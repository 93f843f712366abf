// common::Progress: throttled progress lines. A run that goes past its estimated end (the judder's
// stop time is an estimate) used to print a line for every step after it (430 of 3 244 lines of
// a default `run`).
#include "common/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace {

std::size_t lines(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

TEST(Progress, StepsPastTheEstimatedEndAreThrottledNotPrintedEveryStep) {
  testing::internal::CaptureStderr();
  {
    common::Progress p("test", 1.0, /*interval_s=*/1000.0);
    p.update(0, 0.0); // the first line
    p.update(1, 0.5); // throttled
    p.update(2, 1.0); // reaches the estimated end: shown once
    for (std::size_t n = 3; n < 500; ++n)
      p.update(n, 1.0 + 0.01 * n); // past the estimate: throttled
    p.finish();
  }
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_EQ(lines(out), 3u) << out;
  EXPECT_NE(out.find("t = 1.000 / 1.000 s"), std::string::npos) << out;
}

TEST(Progress, ARunPastItsEstimateSaysSoInsteadOfANegativeTimeLeft) {
  testing::internal::CaptureStderr();
  {
    common::Progress p("test", 1.0, /*interval_s=*/0.0);
    p.update(0, 1.5);
  }
  const std::string out = testing::internal::GetCapturedStderr();
  EXPECT_NE(out.find("past the estimated 1.000 s"), std::string::npos) << out;
  EXPECT_EQ(out.find("left ~-"), std::string::npos) << out;
}

TEST(Progress, DueSaysExactlyWhenUpdateWouldPrint) {
  std::size_t printed = 0;
  common::Progress p("test", 1.0, /*interval_s=*/1000.0);
  for (std::size_t n = 0; n < 200; ++n) {
    const double t = 0.01 * n;
    const bool due = p.due(t);
    testing::internal::CaptureStderr();
    p.update(n, t);
    const std::size_t out = lines(testing::internal::GetCapturedStderr());
    EXPECT_EQ(due, out == 1) << "step " << n;
    printed += out;
  }
  EXPECT_EQ(printed, 2u); // the first step and the one reaching t = 1
  common::Progress quiet("test", 1.0, 0.0, /*quiet=*/true);
  EXPECT_FALSE(quiet.due(0.5));
}

TEST(Progress, NoTimeLeftIsGuessedBeforeOnePercentOfTheRun) {
  testing::internal::CaptureStderr();
  {
    common::Progress p("test", 100.0, /*interval_s=*/0.0);
    p.update(1, 0.001); // 0.001 % of the run: an extrapolation would be noise
    p.update(2, 50.0);
  }
  const std::string out = testing::internal::GetCapturedStderr();
  const auto first = out.substr(0, out.find('\n'));
  EXPECT_EQ(first.find("left"), std::string::npos) << out;
  EXPECT_NE(out.find("left ~"), std::string::npos) << out; // the second line has it
}

TEST(Progress, QuietPrintsNothing) {
  testing::internal::CaptureStderr();
  {
    common::Progress p("test", 1.0, 0.0, /*quiet=*/true);
    p.update(0, 0.5);
    p.finish();
  }
  EXPECT_TRUE(testing::internal::GetCapturedStderr().empty());
}

} // namespace
