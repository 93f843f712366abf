#pragma once
// Where a residual sits (the close-loop's report and verdicts): the channel and component (trend,
// order n) that hold most of its weighted energy above the noise, and how that part evolves over
// the stop.
#include "closeloop/campaign.h"
#include "closeloop/residuals.h"

#include <Eigen/Dense>

#include <string>

namespace closeloop {

struct ResidualSignature {
  std::string channel;
  std::string component; ///< "trend", "order 1", "order 2", "order 3"
  double share = 0;      ///< of the excess weighted energy
  std::string kind;      ///< "trend" or "oscillation (order-locked)"
  std::string evolution; ///< e.g. "grows over the stop (x3.2 from first to last third)"
  std::string text;      ///< one sentence for the report
};

/// One run: z = features.weighted_residual(...) (all features).
ResidualSignature residual_signature(const ResidualFeatures& features, const Eigen::VectorXd& z);
/// A campaign: z = campaign.weighted_residual(Fold::all); energies summed over the runs, the
/// evolution read in the run that holds most of the dominant component.
ResidualSignature residual_signature(const Campaign& campaign, const Eigen::VectorXd& z);

} // namespace closeloop
