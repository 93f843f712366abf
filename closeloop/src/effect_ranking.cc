#include "closeloop/effect_ranking.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace closeloop {

using common::cat;

ResidualSignature residual_signature(const ResidualFeatures& f, const Eigen::VectorXd& z) {
  ResidualSignature sig;
  const auto& labels = f.labels();
  // Excess energy over the noise expectation (1 per feature) per channel and component type.
  std::map<std::pair<std::size_t, int>, double> energy;
  double total = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int type = (labels[i].component + 1) / 2; // 0 trend, n order n
    const double e = z(i) * z(i) - 1.0;
    energy[{labels[i].channel, type}] += e;
    total += e;
  }
  if (energy.empty() || total <= 0) {
    sig.text = "the residual is at the noise level in every channel";
    return sig;
  }
  const auto best = std::max_element(energy.begin(), energy.end(),
                                     [](auto& a, auto& b) { return a.second < b.second; });
  sig.channel = f.channels()[best->first.first];
  const int type = best->first.second;
  sig.component = type == 0 ? "trend" : cat("order ", type);
  sig.kind = type == 0 ? "trend (per-revolution mean)" : "oscillation locked to the order";
  sig.share = best->second / total;
  // Evolution over the revolutions: the component's amplitude (weighted) per segment.
  std::vector<std::pair<double, double>> amp; // (time, amplitude)
  std::map<std::size_t, double> per_seg;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i].channel == best->first.first && (labels[i].component + 1) / 2 == type &&
        f.segment_is_revolution(labels[i].segment))
      per_seg[labels[i].segment] += z(i) * z(i);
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
                 std::round(sig.share * 1000) / 10, " % of the excess residual; ", sig.evolution);
  return sig;
}

EffectRanking::EffectRanking(const ForwardModel& model,
                             const ResidualFeatures& features,
                             Options options)
    : model_(model)
    , features_(features)
    , options_(std::move(options)) {}

LoopResult EffectRanking::run(const std::vector<std::shared_ptr<Effect>>& candidates,
                              const std::function<void(const std::string&)>& log) const {
  LoopResult out;
  const EffectFitter fitter(model_, features_, options_.fit);
  auto neutral = [](const std::shared_ptr<Effect>& e) {
    std::vector<double> v;
    for (const auto& p : e->parameters())
      v.push_back(p.neutral);
    e->set_parameters(v);
  };
  for (const auto& c : candidates)
    neutral(c);
  auto excess = [](const Eigen::VectorXd& z) {
    return z.size() ? std::sqrt(std::max(0.0, z.squaredNorm() / z.size() - 1.0)) : 0.0;
  };
  const Eigen::VectorXd z0 = fitter.weighted_residual({});
  out.excess_before = excess(z0);
  out.signature_before = residual_signature(features_, z0);

  std::vector<std::shared_ptr<Effect>> remaining = candidates;
  while (!remaining.empty() && static_cast<int>(out.added.size()) < options_.max_effects) {
    RankingStep step;
    for (const auto& c : remaining) {
      if (log)
        log(cat("fitting ", c->name(), " (model: ", out.added.size(), " effect(s) added)"));
      EffectFit fit = fitter.fit(out.added, c);
      if (log)
        log(cat("  ", c->name(), ": delta BIC ", fit.delta_bic, ", explained ",
                fit.explained_fraction, ", ", fit.n_evaluations, " evaluations"));
      step.candidates.push_back(std::move(fit));
      neutral(c);
    }
    std::sort(step.candidates.begin(), step.candidates.end(),
              [](const EffectFit& a, const EffectFit& b) { return a.delta_bic > b.delta_bic; });
    const EffectFit& best = step.candidates.front();
    if (best.delta_bic > options_.min_delta_bic && best.significant) {
      const auto it = std::find_if(remaining.begin(), remaining.end(),
                                   [&](const auto& e) { return e->name() == best.effect; });
      std::vector<double> v;
      for (const auto& p : best.parameters)
        v.push_back(p.value);
      (*it)->set_parameters(v);
      out.added.push_back(*it);
      out.added_fits.push_back(best);
      remaining.erase(it);
      step.added = true;
      step.added_effect = best.effect;
      // Joint refit by coordinate descent (two sweeps): an effect added earlier was fitted
      // while the later one was missing and may have absorbed part of it (a pressure gain
      // error inflates a hub run-out's 1st order).
      if (out.added.size() >= 2)
        for (int sweep = 0; sweep < 2; ++sweep)
          for (std::size_t i = 0; i < out.added.size(); ++i) {
            ForwardModel::Effects others;
            for (std::size_t q = 0; q < out.added.size(); ++q)
              if (q != i)
                others.push_back(out.added[q]);
            if (log)
              log(cat("refitting ", out.added[i]->name(), " with the other added effects"));
            out.added_fits[i] = fitter.fit(others, out.added[i]);
          }
    }
    out.steps.push_back(std::move(step));
    if (!out.steps.back().added)
      break;
  }
  const Eigen::VectorXd z1 = fitter.weighted_residual(out.added);
  out.excess_after = excess(z1);
  out.signature_after = residual_signature(features_, z1);
  if (out.added.empty()) {
    if (out.excess_before <= options_.noise_excess)
      out.verdict = "no significant missing effect: the residual is at the noise level";
    else
      out.verdict = "residual not explained by any candidate: " + out.signature_before.text;
  } else {
    std::string names;
    for (const auto& e : out.added)
      names += (names.empty() ? "" : ", ") + e->name();
    out.verdict = "added " + names;
    if (out.excess_after > options_.noise_excess)
      out.verdict +=
          "; the remaining residual is not explained by any candidate: " + out.signature_after.text;
    else
      out.verdict += "; the remaining residual is at the noise level";
  }
  return out;
}

} // namespace closeloop
