#pragma once
// The close-loop's search (issue 6, steps 3-4): rank the candidate effects on the residual and
// add them greedily.
//
//   step s: fit every candidate not yet in the model on top of the current model (EffectFitter),
//           rank by delta BIC (BIC_current - BIC_with_candidate, on the feature vector);
//           add the best if delta BIC > Options::min_delta_bic (10: "very strong" evidence on
//           Kass and Raftery's scale) and it is significant (a parameter more than 3 sigma from
//           neutral); then the next step from the new model;
//   stop:   no candidate passes, or Options::max_effects added.
// Verdict: "no significant missing effect" if nothing was added and the residual is noise
// (feature excess below Options::noise_excess); "residual not explained by any candidate" if
// nothing (more) passes but the residual still holds more than noise, with its signature.
#include "closeloop/effect_fit.h"

#include <functional>
#include <string>
#include <vector>

namespace closeloop {

/// Where a residual sits: the channel and component (trend, order n) holding most of its
/// weighted energy above noise, and how it evolves (growth with time / speed).
struct ResidualSignature {
  std::string channel;
  std::string component; ///< "trend", "order 1", "order 2", "order 3"
  double share = 0;      ///< of the excess weighted energy
  std::string kind;      ///< "trend" or "oscillation (order-locked)"
  std::string evolution; ///< e.g. "grows over the stop (x3.2 from first to last third)"
  std::string text;      ///< one sentence for the report
};

ResidualSignature residual_signature(const ResidualFeatures& features, const Eigen::VectorXd& z);

struct RankingStep {
  std::vector<EffectFit> candidates; ///< sorted by delta_bic, best first
  bool added = false;
  std::string added_effect;
};

struct LoopResult {
  std::vector<RankingStep> steps;
  ForwardModel::Effects added; ///< at their fitted values, in the order added
  std::vector<EffectFit> added_fits;
  std::string verdict;
  ResidualSignature signature_before, signature_after;
  double excess_before = 0, excess_after = 0; ///< feature excess (noise units)
};

class EffectRanking {
public:
  struct Options {
    double min_delta_bic = 10.0;
    int max_effects = 3;
    double noise_excess = 0.5; ///< feature excess below this: the residual is noise
    EffectFitter::Options fit;
  };

  EffectRanking(const ForwardModel& model, const ResidualFeatures& features, Options options);

  /// Runs the greedy selection from the baseline (no effect) over `candidates` (each is
  /// modified: the added ones keep their fitted values, the others end at neutral).
  LoopResult run(const std::vector<std::shared_ptr<Effect>>& candidates,
                 const std::function<void(const std::string&)>& log = {}) const;

private:
  const ForwardModel& model_;
  const ResidualFeatures& features_;
  Options options_;
};

} // namespace closeloop
