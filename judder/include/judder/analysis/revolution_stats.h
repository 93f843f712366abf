#pragma once
// Statistics of a signal per complete disc revolution, the basis of the paper's BPV and BTV
// figures (Section 5.2, Fig. 12(d), (f)): "max BPV" is the largest peak-to-peak of the brake
// pressure within one revolution (../shared/paper/NOTES.md, section 1), not the global range.
//
// Revolution k is the part of the stop where the cumulative revolution count r(t) (the
// `revolutions` column of timeseries.csv) lies in [k, k+1). It is listed when the series covers it
// completely (r reaches k + 1) and it lies inside the requested time window.
#include <cstddef>
#include <limits>
#include <vector>

namespace judder::analysis {

struct RevolutionStat {
  long index = 0;            ///< k: the revolution spans r in [k, k+1)
  double t_begin_s = 0.0;    ///< time at r = k [s] (linear interpolation in r)
  double t_end_s = 0.0;      ///< time at r = k + 1 [s]
  double t_mid_s = 0.0;      ///< time at r = k + 1/2 [s]
  double mean_speed_rpm = 0; ///< 60 / (t_end - t_begin) [rpm]: exact mean over the revolution
  double min = 0.0;          ///< smallest finite sample (unit of the signal)
  double max = 0.0;          ///< largest finite sample
  double mean = 0.0;         ///< mean over r in [k, k+1] of the linear interpolant
  double peak_to_peak = 0.0; ///< max - min
  double t_at_min_s = 0.0;   ///< time of the smallest sample [s]
  double t_at_max_s = 0.0;   ///< time of the largest sample [s]
  std::size_t n_samples = 0; ///< finite samples with r in [k, k+1)
  double max_gap_rev = 0.0;  ///< largest gap in r between finite samples, ends included [rev]
  bool complete = false;     ///< n_samples >= 2 and max_gap_rev <= the allowed gap
};

struct RevolutionStatsOptions {
  double t_begin_s = -std::numeric_limits<double>::infinity(); ///< window start [s]
  double t_end_s = std::numeric_limits<double>::infinity();    ///< window end [s]
  /// [rev] A revolution whose finite samples leave a gap larger than this (dropouts) is listed
  /// with complete = false and excluded from maxima. 0.05 rev = 18 deg: a 2nd-order peak is then
  /// missed by at most 1 - cos(0.1 pi) = 4.9 % of its amplitude.
  double max_gap_rev = 0.05;
};

/// Per-revolution statistics of `signal` (NaN = missing sample, skipped).
/// Preconditions (InputError naming the column otherwise): time_s finite and strictly increasing,
/// revolutions finite and non-decreasing, all three of equal length.
std::vector<RevolutionStat> revolution_stats(const std::vector<double>& time_s,
                                             const std::vector<double>& revolutions,
                                             const std::vector<double>& signal,
                                             const RevolutionStatsOptions& options = {});

/// Largest peak-to-peak over the complete revolutions (NaN if there is none); `at` (optional)
/// receives the index into `stats` of that revolution.
double max_peak_to_peak(const std::vector<RevolutionStat>& stats, std::size_t* at = nullptr);

/// Cumulative revolutions from the speed (trapezoidal integration of speed_rpm / 60 over time),
/// for measured runs without an encoder. NaN speeds are bridged linearly between finite samples.
/// InputError if time is not strictly increasing or no speed sample is finite.
std::vector<double> revolutions_from_speed(const std::vector<double>& time_s,
                                           const std::vector<double>& speed_rpm,
                                           double revolutions_at_t0 = 0.0);

} // namespace judder::analysis
