// The two-way loop's verdict from its sequence of changes (pipeline/coupling_status.h): hand
// sequences for each outcome.
#include "pipeline/coupling_status.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pipeline;

TEST(CouplingStatus, RelativeChangeOfTheFinalDtvTHandValues) {
  EXPECT_DOUBLE_EQ(coupling_change(2.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(coupling_change(4.0, 3.0), -0.25);
  EXPECT_EQ(coupling_change(0.0, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(coupling_change(0.0, 1e-9)));
}

TEST(CouplingStatus, EachOutcomeIsNamedFromTheChanges) {
  EXPECT_EQ(coupling_status({}, 1, 0.01), "one pass (one-way coupling)");
  // A sequence like the default case's (docs/pipeline.md): converged after 3 passes.
  EXPECT_EQ(coupling_status({1.148889736, 0.008820576}, 4, 0.01),
            "converged after 3 passes (change 0.8821 % < 1 %)");
  EXPECT_TRUE(coupling_converged({1.1, 0.0088}, 0.01));
  EXPECT_FALSE(coupling_converged({1.1, 0.0088}, 0.005));
  EXPECT_FALSE(coupling_converged({}, 0.01));
  // Exactly at the tolerance is not below it.
  EXPECT_FALSE(coupling_converged({0.01}, 0.01));
  // Growth that does not shrink: a runaway, a result.
  EXPECT_EQ(coupling_status({0.2, 0.3, 0.45}, 4, 0.01),
            "growing: changes 20 %, 30 %, 45 % (the passes run away)");
  // Alternating signs.
  EXPECT_EQ(coupling_status({0.2, -0.1}, 3, 0.01), "oscillating: changes 20 %, -10 % (decaying)");
  EXPECT_EQ(coupling_status({0.2, -0.3}, 3, 0.01),
            "oscillating: changes 20 %, -30 % (not decaying)");
  // Shrinking but not yet below the tolerance, or only one change.
  EXPECT_EQ(coupling_status({0.5, 0.1}, 3, 0.01),
            "not converged after 3 passes: changes 50 %, 10 %");
  EXPECT_EQ(coupling_status({0.5}, 2, 0.01), "not converged after 2 passes: changes 50 %");
  EXPECT_EQ(coupling_status({1.5, 0.0123, 1.497e-6}, 4, 1e-5),
            "converged after 4 passes (change 0.0001497 % < 0.001 %)");
  EXPECT_EQ(coupling_status({std::numeric_limits<double>::infinity()}, 2, 0.01),
            "not converged after 2 passes: changes inf");
}
