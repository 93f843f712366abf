#pragma once
// Upper and lower envelopes of a judder signal (paper Section 5.2): "most of the local maximums
// constitute the upper envelope curve ... most of the local minimums the lower envelope curve".
//
// Implemented robustly for noisy measured data: the stop is cut into judder cycles of 1 / order
// revolutions (cycle j: order * r(t) in [j, j + 1), with r the cumulative revolutions), and each
// complete cycle contributes exactly one point to each envelope: its largest sample (upper) and
// its smallest (lower), at the times where they occur. A local maximum detector on raw samples
// would pick noise peaks; a cycle holds exactly one maximum of an order-locked signal. The cycle's
// angle-average is the trend line about which the excursions e_u = E_u - trend and
// e_l = trend - E_l are measured (tm_contribution.h).
#include <limits>
#include <vector>

namespace judder::analysis {

struct EnvelopeOptions {
  double t_begin_s = -std::numeric_limits<double>::infinity(); ///< [s]
  double t_end_s = std::numeric_limits<double>::infinity();    ///< [s]
  double max_gap_rev = 0.05; ///< [rev] cycles with a larger dropout gap are skipped
};

struct Envelope {
  double order = 0.0;                      ///< cycles per revolution used
  std::vector<double> upper_time_s, upper; ///< one point per complete cycle: time and value
  std::vector<double> lower_time_s, lower;
  std::vector<double> trend_time_s, trend; ///< cycle mid-time and angle-average

  std::size_t n_cycles() const { return upper.size(); }
  /// Linear interpolation between the points; NaN outside [first, last] point time.
  double upper_at(double t_s) const;
  double lower_at(double t_s) const;
  double trend_at(double t_s) const;
};

/// Envelopes of `signal` (NaN = missing) for a judder of `order` > 0 cycles per revolution.
/// Preconditions as revolution_stats(); InputError naming the culprit otherwise.
Envelope compute_envelope(const std::vector<double>& time_s,
                          const std::vector<double>& revolutions,
                          const std::vector<double>& signal,
                          double order,
                          const EnvelopeOptions& options = {});

} // namespace judder::analysis
