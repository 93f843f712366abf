#pragma once
// The two-way coupling loop's verdict (`brake-judder run`, Coupling/Passes; docs/pipeline.md
// "Two-way coupling"): the relative change of the final 2nd-order DTV_T between passes and what
// the sequence of changes says about the loop.
#include <string>
#include <vector>

namespace pipeline {

/// (current - previous) / previous; 0 if both are 0; +infinity if only previous is 0.
double coupling_change(double previous, double current);

/// changes[i]: the change of pass i + 2 against pass i + 1 (coupling_change). The words, first:
///   "one pass (one-way coupling)"                     passes_requested == 1
///   "converged after n passes (change x % < tol %)"   |last change| < tolerance
///   "growing: changes ... (the passes run away)"      the last two changes > 0, not shrinking
///   "oscillating: changes ... (decaying|not decaying)" the last two of opposite sign
///   "not converged after n passes: changes ..."       otherwise (e.g. one change, or shrinking)
/// A growing loop is a result of the physics, not an error.
std::string
coupling_status(const std::vector<double>& changes, unsigned passes_requested, double tolerance);

/// |last change| < tolerance (and at least one change).
bool coupling_converged(const std::vector<double>& changes, double tolerance);

} // namespace pipeline
