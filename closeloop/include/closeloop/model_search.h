#pragma once
// The close-loop's search (docs/closeloop.md, "The search"): calibrate the baseline, then find
// what the calibrated model still misses, add it only if it is identifiable, significant,
// physically plausible, has its own signature and predicts data it was not fitted to, and report
// every decision.
//
//   0. the default baseline's residual (the report's "before");
//   1. calibration: the rig's friction curve, caliper stiffness and (if run.json does not
//      declare it) inertia, fitted on the fit windows (direct pre-fit of the friction curve on
//      the per-revolution torque, then Levenberg-Marquardt on the forward model); the noise
//      levels are re-estimated on the calibrated residual;
//   2. screening: every candidate of the library is fitted with the calibration (and the effects
//      already added) profiled out: the residual minimised is (I - Q Q^T) z, Q an orthonormal
//      basis of their linearised sensitivities. A candidate whose own signature lies mostly in
//      that span is "not identifiable from these runs" (confounded with the calibration);
//      ranked by the BIC gain on the fit windows;
//   3. acceptance, best first: delta BIC above the threshold, a magnitude significant against the
//      cluster-robust uncertainty, every value inside its physical prior range and off the search
//      box's bounds ("implausible: structural mismatch in <channel, component>" otherwise), an
//      instrument effect's signature consistent (a gain moves trend and orders alike), and the
//      joint refit (calibration + added effects + candidate, on the fit windows) lowering the
//      error of the held-out windows by more than chance; the first candidate that passes is
//      added, the others keep the reason they did not;
//   4. after each addition: effects whose magnitudes returned to neutral are removed;
//   5. the final fit of calibration and added effects on all windows, with cluster-robust
//      uncertainties; verdict.
#include "closeloop/campaign.h"
#include "closeloop/least_squares.h"
#include "closeloop/residual_signature.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace closeloop {

/// A fitted parameter as the report shows it.
struct ParameterEstimate {
  std::string effect, parameter, unit;
  std::string run; ///< empty for a shared parameter
  /// sigma = sqrt(sigma_robust^2 + sigma_split^2): the cluster-robust statistical uncertainty
  /// and the split-sample term |theta_fit - theta_all| (the fit windows' value against every
  /// window's: half the difference between the two halves' estimates, which a model-form error
  /// that changes over the stop makes larger than the noise does); set by the final fit (0 in
  /// the screening's assessments).
  double value = 0, sigma = 0, sigma_classical = 0, sigma_robust = 0, sigma_split = 0;
  double neutral = 0, lower = 0, upper = 0, plausible_lower = 0, plausible_upper = 0;
  std::string prior_source;
  bool magnitude = true;
  bool unidentified = false; ///< not separable from the others (held at neutral or sigma inf)
  std::string note;
};

/// What the search concluded about one candidate in one step.
struct CandidateAssessment {
  std::string effect;
  std::vector<ParameterEstimate> parameters;
  std::size_t n_features = 0;
  double rss_before = 0, rss_after = 0, explained_fraction = 0, delta_bic = 0;
  bool significant = false;
  bool plausible = true;
  std::string implausible_reason;
  /// Share of the candidate's sensitivity (Jacobian norm) outside the span of the calibration
  /// and the added effects: 1 = its own signature, 0 = entirely theirs.
  double own_signature = 1;
  std::string confounded_with; ///< the profiled parameter its signature resembles most
  bool identifiable = true;
  bool signature_tested = false, signature_ok = true;
  std::string signature_note;
  bool held_out_tested = false, held_out_ok = false;
  double held_out_rss_before = 0, held_out_rss_after = 0;
  std::map<std::string, double> reduction_by_channel;
  std::string dominant_component; ///< "pressure_bar, order 2": where its reduction lies
  std::string outcome;            ///< "added", or why not
  std::size_t n_evaluations = 0;
};

struct SearchStep {
  std::vector<CandidateAssessment> candidates; ///< by delta BIC, best first
  std::string added;                           ///< empty: nothing added
};

/// Errors of one run under one model, on the three folds.
struct FoldErrors {
  RunErrors all, fit, held_out;
};

struct SearchResult {
  std::vector<ParameterEstimate> calibration; ///< final values (all windows)
  std::vector<SearchStep> steps;
  std::vector<std::string> added; ///< effect names, final model
  std::vector<ParameterEstimate> added_parameters;
  std::vector<std::string> removed;          ///< added, then back at neutral: removed
  std::vector<std::string> not_identifiable; ///< sentences
  std::string verdict;
  std::string verdict_kind; ///< "calibrated baseline", "effect added", "not explained",
                            ///< "not identifiable"
  ResidualSignature signature_default, signature_calibrated, signature_final;
  double excess_default = 0, excess_calibrated = 0, excess_final = 0; ///< all windows
  double excess_calibrated_held_out = 0, excess_final_held_out = 0;
  std::vector<FoldErrors> errors_default, errors_calibrated, errors_final; ///< per run
  std::vector<std::string> notes; ///< BPV/BTV direction, instrument caveats, ...
  std::size_t judder_runs_calibration = 0, judder_runs_screening = 0, judder_runs_validation = 0,
              judder_runs_final = 0;
  double wall_calibration_s = 0, wall_screening_s = 0, wall_validation_s = 0, wall_final_s = 0;
};

class ModelSearch {
public:
  struct Options {
    double min_delta_bic = 10.0; ///< "very strong" evidence (Kass and Raftery)
    double significance = 3.0;   ///< sigmas from neutral
    int max_effects = 3;
    double noise_excess = 0.5; ///< feature excess below this: the residual is noise
    /// A candidate with less than this share of its signature outside the calibration's span
    /// is not identifiable from the runs.
    double min_own_signature = 0.2;
    /// The held-out error must fall by more than this many times the candidate's parameter
    /// count, in units of the held-out reduced chi^2 (about 1 under noise alone).
    double held_out_margin = 2.0;
    bool calibrate_friction = true, calibrate_stiffness = true, calibrate_inertia = true,
         calibrate_angle = true;
    int max_iterations_cheap = 12, max_iterations_expensive = 5, max_iterations_joint = 3;
    int grid_points = 3; ///< starts per parameter of cheap / multimodal candidates
  };

  ModelSearch(Campaign& campaign, Options options);

  /// Runs steps 0-5 over the candidates (prototypes: not modified). The campaign ends with the
  /// calibrated model and the added effects at their final values.
  SearchResult run(const std::vector<std::shared_ptr<Effect>>& candidates,
                   const std::function<void(const std::string&)>& log = {});

  /// The excess sqrt(max(0, mean(z^2) - 1)) of a weighted residual.
  static double excess(const Eigen::VectorXd& z);

private:
  using Fold = ResidualFeatures::Fold;
  struct Fit; // a fit of a set of free parameters and its statistics

  Eigen::VectorXd
  residual_at(const std::vector<FreeParameter>& p, const Eigen::VectorXd& x, Fold fold);
  Eigen::VectorXd steps_for(const std::vector<FreeParameter>& p) const;
  /// True if evaluating the effect at another value needs a judder pass in the current model.
  bool evaluates_judder(const Effect& e) const;
  Fit fit(const std::vector<FreeParameter>& p,
          Fold fold,
          int max_iterations,
          const Eigen::MatrixXd* Q = nullptr,
          const std::vector<Eigen::VectorXd>& extra_starts = {});
  std::vector<ParameterEstimate> estimates(const std::vector<FreeParameter>& p, const Fit& f) const;
  /// Wald test of the fit's magnitudes against neutral (see assess()).
  bool wald_significant(const Fit& f, const std::vector<FreeParameter>& all) const;
  /// Direct fit of the friction curve on the measured torque; with_model_scale: with the factor
  /// the current model's other effects (fade) put on the curve's mu held. Sets the curve to the
  /// best of its starts and returns the other curves (box units of the effect's free
  /// parameters) the judder model should also be tried from: the curve it started from and
  /// every other start's optimum that fits the torque nearly as well (weighted RSS within 10 %
  /// of the best's). The quasi-static torque it fits is not the judder model's: on one stop
  /// several curves fit it to the noise and only the judder model tells them apart.
  std::vector<Eigen::VectorXd> prefit_friction(std::size_t effect, bool with_model_scale);
  /// Starts for a fit of P: the present point with the friction effect's parameters replaced by
  /// each of the curves (prefit_friction()'s alternatives).
  std::vector<Eigen::VectorXd> starts_with_curves(const std::vector<FreeParameter>& P,
                                                  std::size_t friction_effect,
                                                  const std::vector<Eigen::VectorXd>& curves);
  CandidateAssessment assess(const std::shared_ptr<Effect>& candidate,
                             const std::vector<std::size_t>& profiled,
                             const Eigen::MatrixXd& J_profiled,
                             const std::vector<FreeParameter>& profiled_params);
  std::vector<FoldErrors> errors() const;

  Campaign& c_;
  Options o_;
  std::function<void(const std::string&)> log_;
};

} // namespace closeloop
