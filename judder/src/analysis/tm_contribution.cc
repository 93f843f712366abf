#include "judder/analysis/tm_contribution.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>

namespace judder::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double ratio_pct(double num, double den) {
  return den > 0 ? 100.0 * num / den : nan;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty())
    return nan;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double max_finite(const std::vector<double>& v) {
  double m = nan;
  for (double x : v)
    if (std::isfinite(x) && !(x <= m))
      m = x;
  return m;
}
} // namespace

ContributionValues contribution(
    double uw, double lw, double tw, double uwo, double lwo, double two, ContributionDefinition d) {
  ContributionValues c;
  switch (d) {
  case ContributionDefinition::literal:
    c.upper_pct = ratio_pct(uw - uwo, uwo);
    c.lower_pct = ratio_pct(lwo - lw, lwo);
    break;
  case ContributionDefinition::share_of_with:
    c.upper_pct = ratio_pct((uw - tw) - (uwo - two), uw - tw);
    c.lower_pct = ratio_pct((tw - lw) - (two - lwo), tw - lw);
    break;
  case ContributionDefinition::relative_to_without:
    c.upper_pct = ratio_pct((uw - tw) - (uwo - two), uwo - two);
    c.lower_pct = ratio_pct((tw - lw) - (two - lwo), two - lwo);
    break;
  }
  c.average_pct = 0.5 * (c.upper_pct + c.lower_pct);
  return c;
}

double ContributionCurves::max_average_pct() const {
  return max_finite(average_pct);
}
double ContributionCurves::max_smoothed_pct() const {
  return max_finite(average_smoothed_pct);
}
double ContributionCurves::final_smoothed_pct() const {
  return average_smoothed_pct.empty() ? nan : average_smoothed_pct.back();
}
double ContributionCurves::mean_average_pct() const {
  double s = 0;
  for (double x : average_pct)
    s += x;
  return average_pct.empty() ? nan : s / average_pct.size();
}

ContributionCurves
compute_contribution(const Envelope& with, const Envelope& without, const ContributionOptions& o) {
  common::require(o.grid_s > 0, common::cat("contribution grid ", o.grid_s, " s, expected > 0"));
  common::require(with.n_cycles() >= 2 && without.n_cycles() >= 2,
                  common::cat("T-M contribution: need at least 2 judder cycles in each run, got ",
                              with.n_cycles(), " (with T-M) and ", without.n_cycles(),
                              " (without T-M) in the window"));
  // The common span where all six curves are defined.
  const double t0 = std::max({o.t_begin_s, with.upper_time_s.front(), with.lower_time_s.front(),
                              with.trend_time_s.front(), without.upper_time_s.front(),
                              without.lower_time_s.front(), without.trend_time_s.front()});
  const double t1 = std::min({o.t_end_s, with.upper_time_s.back(), with.lower_time_s.back(),
                              with.trend_time_s.back(), without.upper_time_s.back(),
                              without.lower_time_s.back(), without.trend_time_s.back()});
  common::require(t1 > t0, common::cat("T-M contribution: the envelopes of the two runs do not "
                                       "overlap in time within [",
                                       o.t_begin_s, ", ", o.t_end_s, "] s"));

  std::vector<double> t, uw, lw, tw, uwo, lwo, two;
  const std::size_t n = static_cast<std::size_t>(std::floor((t1 - t0) / o.grid_s + 1e-9)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = t0 + i * o.grid_s;
    t.push_back(ti);
    uw.push_back(with.upper_at(ti));
    lw.push_back(with.lower_at(ti));
    tw.push_back(with.trend_at(ti));
    uwo.push_back(without.upper_at(ti));
    lwo.push_back(without.lower_at(ti));
    two.push_back(without.trend_at(ti));
  }
  // The denominators of the chosen definition, for the near-zero guard.
  std::vector<double> den_u(n), den_l(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (o.definition) {
    case ContributionDefinition::literal:
      den_u[i] = uwo[i];
      den_l[i] = lwo[i];
      break;
    case ContributionDefinition::share_of_with:
      den_u[i] = uw[i] - tw[i];
      den_l[i] = tw[i] - lw[i];
      break;
    case ContributionDefinition::relative_to_without:
      den_u[i] = uwo[i] - two[i];
      den_l[i] = two[i] - lwo[i];
      break;
    }
  }
  const double floor_u = o.min_denominator_fraction * std::abs(median(den_u));
  const double floor_l = o.min_denominator_fraction * std::abs(median(den_l));

  ContributionCurves c;
  c.definition = o.definition;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(den_u[i] > floor_u) || !(den_l[i] > floor_l))
      continue;
    const ContributionValues v =
        contribution(uw[i], lw[i], tw[i], uwo[i], lwo[i], two[i], o.definition);
    if (!std::isfinite(v.average_pct))
      continue;
    c.time_s.push_back(t[i]);
    c.upper_with.push_back(uw[i]);
    c.lower_with.push_back(lw[i]);
    c.trend_with.push_back(tw[i]);
    c.upper_without.push_back(uwo[i]);
    c.lower_without.push_back(lwo[i]);
    c.trend_without.push_back(two[i]);
    c.upper_pct.push_back(v.upper_pct);
    c.lower_pct.push_back(v.lower_pct);
    c.average_pct.push_back(v.average_pct);
  }
  common::require(c.size() > 0, "T-M contribution: no grid point where the contribution is "
                                "defined (the excursions of the runs are zero?)");
  // Centred moving mean over [t - w/2, t + w/2] of the defined points (two-pointer sweep).
  const double half = 0.5 * o.smoothing_s;
  std::size_t lo = 0, hi = 0;
  double sum = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    while (hi < c.size() && c.time_s[hi] <= c.time_s[i] + half)
      sum += c.average_pct[hi++];
    while (c.time_s[lo] < c.time_s[i] - half)
      sum -= c.average_pct[lo++];
    c.average_smoothed_pct.push_back(sum / static_cast<double>(hi - lo));
  }
  return c;
}

} // namespace judder::analysis
