#pragma once
// Fitting one candidate effect's parameters to a run's residual (issue 6, step 3).
//
// Given the current model (a list of effects at fixed values) and a candidate effect, minimise
//   RSS(theta) = || W [F(measured) - F(simulate(current + candidate(theta)))] ||^2
// over the candidate's prior box (ResidualFeatures: F the trend/order features, W their noise
// weights). Levenberg-Marquardt in box-scaled coordinates x = (theta - lower) / (upper - lower):
// forward-difference Jacobian (step 1e-3 of the range, taken inward at a bound), damped normal
// equations (J^T J + lambda diag(J^T J)) dx = -J^T z, steps projected onto the box, lambda
// divided by 3 on success and multiplied by 4 on failure. Effects that act only after the
// simulation are cheap (a cached judder run) and start from several points of a coarse grid
// (their parameters can be nonlinear: a phase, a frequency); effects that change the model's
// inputs cost a judder stop per evaluation and start from the neutral value only.
//
// Statistics at the optimum (n features, k parameters):
//   covariance      (J^T J)^-1 s^2 with s^2 = RSS / (n - k)   (uncertainty = its diagonal's root)
//   explained       1 - RSS / RSS_0 (the fraction of the current residual the candidate removes)
//   BIC             n ln(RSS / n) + k ln n;  delta_bic = BIC_0 - BIC (> 0: the candidate helps)
//   significant     some magnitude parameter with |theta - neutral| > 3 sigma
#include "closeloop/effect.h"
#include "closeloop/forward_model.h"
#include "closeloop/residuals.h"

#include <memory>
#include <string>
#include <vector>

namespace closeloop {

struct EffectFit {
  std::string effect;
  std::vector<EffectParameter> parameters; ///< at the fitted values
  std::vector<double> sigma; ///< 1-sigma uncertainty per parameter (inf: unidentified)
  std::size_t n_features = 0;
  int n_parameters = 0;
  double rss_before = 0, rss_after = 0; ///< weighted RSS of the current model / with candidate
  double explained_fraction = 0;
  double bic_before = 0, bic_after = 0, delta_bic = 0;
  bool significant = false;
  std::size_t n_evaluations = 0;
  /// Share of the RSS reduction per channel (what the candidate explains where).
  std::map<std::string, double> reduction_by_channel;
  std::string note;
};

class EffectFitter {
public:
  struct Options {
    int max_iterations = 12;          ///< LM iterations per start (cheap effects)
    int max_iterations_expensive = 4; ///< for effects that act before the simulation
    int grid_points = 3;              ///< starts per parameter for cheap effects (interior grid)
    double significance_sigmas = 3.0;
  };

  EffectFitter(const ForwardModel& model, const ResidualFeatures& features, Options options);

  /// Weighted residual of a model (the effects at their current values).
  Eigen::VectorXd weighted_residual(const ForwardModel::Effects& effects) const;
  static double bic(double rss, std::size_t n, int k);

  /// Fits `candidate` on top of `current` (whose values stay fixed). The candidate is left at
  /// its fitted values.
  EffectFit fit(const ForwardModel::Effects& current,
                const std::shared_ptr<Effect>& candidate) const;

private:
  const ForwardModel& model_;
  const ResidualFeatures& features_;
  Options options_;
};

} // namespace closeloop
