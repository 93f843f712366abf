#include "closeloop/residual_signature.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace closeloop {

using common::cat;

namespace {
struct Part {
  const ResidualFeatures* f;
  Eigen::VectorXd z;
};

ResidualSignature signature(const std::vector<Part>& parts) {
  ResidualSignature sig;
  // Excess energy over the noise expectation (1 per feature) per channel and component type.
  std::map<std::pair<std::string, int>, double> energy;
  std::map<std::pair<std::string, int>, std::map<std::size_t, double>> per_run;
  double total = 0;
  for (std::size_t r = 0; r < parts.size(); ++r) {
    const auto& labels = parts[r].f->labels();
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const int type = (labels[i].component + 1) / 2; // 0 trend, n order n
      const double e = parts[r].z(i) * parts[r].z(i) - 1.0;
      const auto key = std::make_pair(parts[r].f->channels()[labels[i].channel], type);
      energy[key] += e;
      per_run[key][r] += e;
      total += e;
    }
  }
  if (energy.empty() || total <= 0) {
    sig.text = "the residual is at the noise level in every channel";
    return sig;
  }
  const auto best = std::max_element(energy.begin(), energy.end(),
                                     [](auto& a, auto& b) { return a.second < b.second; });
  sig.channel = best->first.first;
  const int type = best->first.second;
  sig.component = type == 0 ? "trend" : cat("order ", type);
  sig.kind = type == 0 ? "trend (per-revolution mean)" : "oscillation locked to the order";
  sig.share = best->second / total;
  const auto& runs = per_run[best->first];
  const std::size_t r = std::max_element(runs.begin(), runs.end(), [](auto& a, auto& b) {
                          return a.second < b.second;
                        })->first;
  const ResidualFeatures& f = *parts[r].f;
  const auto& labels = f.labels();
  // Evolution over the revolutions: the component's amplitude (weighted) per segment.
  std::vector<std::pair<double, double>> amp; // (time, amplitude)
  std::map<std::size_t, double> per_seg;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (f.channels()[labels[i].channel] == sig.channel && (labels[i].component + 1) / 2 == type &&
        f.segment_is_revolution(labels[i].segment))
      per_seg[labels[i].segment] += parts[r].z(i) * parts[r].z(i);
  for (const auto& [s, e] : per_seg)
    amp.push_back({f.segment_time_s()[s], std::sqrt(e)});
  std::sort(amp.begin(), amp.end());
  if (amp.size() >= 3) {
    const std::size_t m = std::max<std::size_t>(1, amp.size() / 3);
    double first = 0, last = 0;
    for (std::size_t i = 0; i < m; ++i)
      first += amp[i].second, last += amp[amp.size() - 1 - i].second;
    const double ratio = last / std::max(first, 1e-300);
    if (ratio > 1.5)
      sig.evolution = cat("grows over the stop, i.e. with the dissipated energy (disc "
                          "temperature) and as the speed falls (x",
                          std::round(ratio * 10) / 10, " from the first to the last third)");
    else if (ratio < 1 / 1.5)
      sig.evolution = cat("decays over the stop, i.e. grows with speed (x",
                          std::round(ratio * 10) / 10, " from the first to the last third)");
    else
      sig.evolution = "steady over the stop";
  } else {
    sig.evolution = "too few revolutions to see an evolution";
  }
  sig.text = cat(sig.channel, ", ", sig.component, ": ", sig.kind, ", ",
                 std::round(sig.share * 1000) / 10, " % of the excess residual; ", sig.evolution,
                 parts.size() > 1 ? cat(" (largest in run ", r + 1, ")") : std::string());
  return sig;
}
} // namespace

ResidualSignature residual_signature(const ResidualFeatures& f, const Eigen::VectorXd& z) {
  return signature({{&f, z}});
}

ResidualSignature residual_signature(const Campaign& c, const Eigen::VectorXd& z) {
  std::vector<Part> parts;
  std::size_t off = 0;
  for (std::size_t r = 0; r < c.n_runs(); ++r) {
    const ResidualFeatures& f = *c.run(r).features;
    const std::size_t n = f.n_features();
    common::require(off + n <= static_cast<std::size_t>(z.size()),
                    "residual signature: the residual is shorter than the campaign's features");
    parts.push_back({&f, z.segment(off, n)});
    off += n;
  }
  return signature(parts);
}

} // namespace closeloop
