#pragma once
// The contribution of thermo-mechanical (T-M) coupling to brake judder (paper Section 5.2,
// Fig. 14), from the envelopes of a run with T-M (subscript w) and one without (wo).
//
// The printed formula is garbled: "C_u = E_uw - E_uwo/E_uwo * 100 %", C_l = (E_lwo - E_lw)/E_lwo,
// C_a = (C_u + C_l)/2. Three readings are implemented (docs/judder-analysis.md, where the paper's
// numbers are evaluated under each):
//  literal:             C_u = (E_uw - E_uwo) / E_uwo,      C_l = (E_lwo - E_lw) / E_lwo
//                       on the absolute envelopes. With the paper's pressure extremes this gives
//                       only ~6 %, far from the 45 % it reports.
//  share_of_with:       C_u = (e_uw - e_uwo) / e_uw,       C_l = (e_lw - e_lwo) / e_lw
//  (default)            on the excursions e_u = E_u - trend, e_l = trend - E_l about each run's
//                       trend line: the share of the with-T-M fluctuation that T-M adds. The
//                       paper's pressure extremes about 45 bar give C_a = 44.9 % (reported: 45 %).
//  relative_to_without: C_u = (e_uw - e_uwo) / e_uwo,      C_l = (e_lw - e_lwo) / e_lwo
//                       (growth of the fluctuation relative to the run without T-M).
// All contributions in percent.
#include "judder/analysis/envelope.h"
#include "judder/analysis/run_analysis.h"

#include <vector>

namespace judder::analysis {

struct ContributionValues {
  double upper_pct = 0, lower_pct = 0, average_pct = 0; ///< C_u, C_l, C_a [%]; NaN if undefined
};

/// The contribution at one instant from the envelope values and trends of both runs (the trends
/// are ignored by the literal definition). NaN where a denominator is not positive.
ContributionValues contribution(double upper_with,
                                double lower_with,
                                double trend_with,
                                double upper_without,
                                double lower_without,
                                double trend_without,
                                ContributionDefinition definition);

struct ContributionOptions {
  ContributionDefinition definition = ContributionDefinition::share_of_with;
  double t_begin_s = 0.0, t_end_s = 6.0; ///< [s] compared window (clipped to both envelopes)
  double grid_s = 0.01;                  ///< [s] common time grid
  double smoothing_s = 0.5;              ///< [s] width of the centred moving mean (0 = none)
  /// Grid points where a denominator (excursion or envelope) is below this fraction of its median
  /// over the grid are dropped: a near-zero excursion would give an arbitrary percentage.
  double min_denominator_fraction = 0.05;
};

struct ContributionCurves {
  ContributionDefinition definition = ContributionDefinition::share_of_with;
  std::vector<double> time_s; ///< grid points where C is defined [s]
  std::vector<double> upper_with, lower_with, trend_with;
  std::vector<double> upper_without, lower_without, trend_without;
  std::vector<double> upper_pct, lower_pct, average_pct; ///< C_u, C_l, C_a [%]
  std::vector<double> average_smoothed_pct;              ///< moving mean of C_a [%]

  std::size_t size() const { return time_s.size(); }
  /// Summary: maximum and mean of C_a, maximum of the smoothed C_a, C_a(smoothed) at the end.
  double max_average_pct() const;
  double mean_average_pct() const;
  double max_smoothed_pct() const;
  double final_smoothed_pct() const;
};

/// C_u, C_l, C_a over time on a common grid. InputError if the envelopes do not overlap in time
/// or leave no defined point.
ContributionCurves compute_contribution(const Envelope& with,
                                        const Envelope& without,
                                        const ContributionOptions& options);

} // namespace judder::analysis
