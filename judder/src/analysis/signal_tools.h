#pragma once
// Internal helpers of the judder analysis: checks of the sampled input, removal of missing samples,
// linear interpolation and detrending. Not a public header (only judder/src/analysis includes it).
//
// Measured dynamometer runs (../shared/spec/measured-run-format.md) have jittery sampling and NaN
// dropouts; every routine here therefore works on (abscissa, value) pairs with arbitrary spacing
// and treats NaN as "no sample", never as a number.
#include "common/disc_kinematics.h"

#include <cstddef>
#include <string>
#include <vector>

namespace judder::analysis::detail {

/// InputError naming `what` unless `x` is finite and strictly increasing (size >= 2).
void require_strictly_increasing(const std::vector<double>& x, const std::string& what);
/// InputError naming `what` unless `x` is finite and non-decreasing (a stopped disc keeps its
/// revolution count; encoders never run backwards during a stop).
void require_non_decreasing(const std::vector<double>& x, const std::string& what);
/// InputError naming `what` unless y.size() == n.
void require_size(const std::vector<double>& y, std::size_t n, const std::string& what);

/// The finite samples of y with their abscissae (NaN and inf are dropouts).
struct Samples {
  std::vector<double> x, y;
  std::size_t size() const { return x.size(); }
};
Samples finite_samples(const std::vector<double>& x, const std::vector<double>& y);

/// Median spacing of x (the nominal sampling interval of jittery data): common's.
using common::median_spacing;

/// Linear interpolation of the samples s at the (ascending) points xq. A point is `valid` when it
/// lies inside [s.x.front(), s.x.back()] and the gap between its two bracketing samples is at most
/// max_gap; invalid points still get the linear value (or the end value outside), so that a
/// window with a few of them can be used with the gap bridged linearly.
void interpolate(const Samples& s,
                 const std::vector<double>& xq,
                 double max_gap,
                 std::vector<double>& yq,
                 std::vector<char>& valid);

/// Value of the piecewise-linear function (x, y) at xq (x ascending; held outside).
double interpolate_at(const std::vector<double>& x, const std::vector<double>& y, double xq);

/// Time at which the non-decreasing r(t) first reaches `target` (linear; held at the ends).
double
time_at_revolution(const std::vector<double>& t, const std::vector<double>& r, double target);

/// Subtracts the least-squares straight line from y (uniform abscissa implied).
void remove_linear_trend(std::vector<double>& y);

} // namespace judder::analysis::detail
