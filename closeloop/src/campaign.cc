#include "closeloop/campaign.h"

#include "common/errors.h"

#include <algorithm>
#include <exception>
#include <future>
#include <thread>

namespace closeloop {

using common::cat;

Campaign::Campaign(std::vector<CampaignRun> runs)
    : runs_(std::move(runs)) {
  common::require(!runs_.empty(), "close-loop: a campaign needs at least one run");
  for (const auto& r : runs_)
    common::require(r.run && r.model && r.features,
                    "close-loop: campaign run '" + r.name + "' is incomplete");
}

std::size_t Campaign::add(const std::shared_ptr<Effect>& prototype,
                          bool calibration,
                          std::vector<bool> active_in) {
  CampaignEffect e;
  e.name = prototype->name();
  e.calibration = calibration;
  for (std::size_t r = 0; r < runs_.size(); ++r)
    e.per_run.push_back(prototype->clone());
  e.active_in = active_in.empty() ? std::vector<bool>(runs_.size(), true) : std::move(active_in);
  common::require(e.active_in.size() == runs_.size(),
                  cat("close-loop: effect ", e.name, " active in ", e.active_in.size(),
                      " runs of a campaign of ", runs_.size()));
  effects_.push_back(std::move(e));
  return effects_.size() - 1;
}

void Campaign::remove(std::size_t index) {
  common::require(index < effects_.size(), cat("close-loop: no effect ", index, " to remove"));
  effects_.erase(effects_.begin() + static_cast<std::ptrdiff_t>(index));
}

long Campaign::find(const std::string& name) const {
  for (std::size_t i = 0; i < effects_.size(); ++i)
    if (effects_[i].name == name)
      return static_cast<long>(i);
  return -1;
}

void Campaign::set_neutral(std::size_t index) {
  for (auto& e : effects_[index].per_run) {
    std::vector<double> v;
    for (const auto& p : e->parameters())
      v.push_back(p.neutral);
    e->set_parameters(v);
  }
}

std::vector<FreeParameter>
Campaign::free_parameters(const std::vector<std::size_t>& effects) const {
  std::vector<FreeParameter> out;
  for (const std::size_t i : effects) {
    const CampaignEffect& e = effects_.at(i);
    std::size_t first = 0;
    while (first < runs_.size() && !e.active_in[first])
      ++first;
    if (first == runs_.size())
      continue;
    const auto params = e.per_run[first]->parameters();
    for (std::size_t j = 0; j < params.size(); ++j) {
      const auto& q = params[j];
      if (q.per_run) {
        for (std::size_t r = 0; r < runs_.size(); ++r)
          if (e.active_in[r])
            out.push_back({i, j, static_cast<int>(r), q.lower, q.upper, q.log_scale,
                           cat(e.name, ".", q.name, "[", runs_[r].name, "]")});
      } else {
        out.push_back({i, j, -1, q.lower, q.upper, q.log_scale, cat(e.name, ".", q.name)});
      }
    }
  }
  return out;
}

EffectParameter Campaign::parameter(const FreeParameter& p) const {
  const CampaignEffect& e = effects_.at(p.effect);
  std::size_t r = p.run >= 0 ? static_cast<std::size_t>(p.run) : 0;
  if (p.run < 0)
    while (r < runs_.size() && !e.active_in[r])
      ++r;
  return e.per_run.at(std::min(r, runs_.size() - 1))->parameters().at(p.parameter);
}

Eigen::VectorXd Campaign::get(const std::vector<FreeParameter>& p) const {
  Eigen::VectorXd x(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = parameter(p[i]).value;
    x(i) = p[i].to_box(v);
  }
  return x;
}

void Campaign::set(const std::vector<FreeParameter>& p, const Eigen::VectorXd& x) {
  // Collect the new values per (effect, run), then set each instance once.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = value(p[i], std::clamp(x(i), 0.0, 1.0));
    CampaignEffect& e = effects_.at(p[i].effect);
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      if (!e.active_in[r] || (p[i].run >= 0 && static_cast<std::size_t>(p[i].run) != r))
        continue;
      auto params = e.per_run[r]->parameters();
      std::vector<double> vals;
      for (const auto& q : params)
        vals.push_back(q.value);
      vals.at(p[i].parameter) =
          std::clamp(v, params[p[i].parameter].lower, params[p[i].parameter].upper);
      e.per_run[r]->set_parameters(vals);
    }
  }
}

ForwardModel::Effects Campaign::effects_of_run(std::size_t r) const {
  ForwardModel::Effects out;
  for (const auto& e : effects_)
    if (e.active_in[r])
      out.push_back(e.per_run[r]);
  return out;
}

ChannelTable Campaign::simulate(std::size_t r) const {
  return runs_.at(r).model->simulate_run(effects_of_run(r));
}

Eigen::VectorXd Campaign::weighted_residual(Fold fold) const {
  const std::size_t n = runs_.size();
  std::vector<Eigen::VectorXd> parts(n);
  auto one = [&](std::size_t r) {
    parts[r] = runs_[r].features->select(runs_[r].features->weighted_residual(simulate(r)), fold);
  };
  const std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
  if (n == 1 || threads == 1) {
    for (std::size_t r = 0; r < n; ++r)
      one(r);
  } else {
    // At most `threads` runs at a time; exceptions are rethrown in the caller.
    for (std::size_t r0 = 0; r0 < n; r0 += threads) {
      std::vector<std::future<void>> futures;
      for (std::size_t r = r0; r < std::min(n, r0 + threads); ++r)
        futures.push_back(std::async(std::launch::async, one, r));
      for (auto& f : futures)
        f.get();
    }
  }
  std::size_t total = 0;
  for (const auto& p : parts)
    total += p.size();
  Eigen::VectorXd z(total);
  std::size_t off = 0;
  for (const auto& p : parts) {
    z.segment(off, p.size()) = p;
    off += p.size();
  }
  return z;
}

std::vector<int> Campaign::clusters(Fold fold) const {
  std::vector<int> c;
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const auto& f = *runs_[r].features;
    const int windows = 1000; // > any validation window count
    for (const auto i : f.indices(fold))
      c.push_back(static_cast<int>(r) * windows + f.labels()[i].window);
  }
  return c;
}

std::vector<std::size_t> Campaign::run_of_feature(Fold fold) const {
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < runs_.size(); ++r)
    out.insert(out.end(), runs_[r].features->indices(fold).size(), r);
  return out;
}

std::vector<Campaign::FeatureKind> Campaign::feature_kinds(Fold fold) const {
  std::vector<FeatureKind> out;
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const auto& f = *runs_[r].features;
    for (const auto i : f.indices(fold))
      out.push_back({r, f.channels()[f.labels()[i].channel], (f.labels()[i].component + 1) / 2});
  }
  return out;
}

std::size_t Campaign::n_features(Fold fold) const {
  std::size_t n = 0;
  for (const auto& r : runs_)
    n += r.features->indices(fold).size();
  return n;
}

void Campaign::estimate_noise() {
  for (std::size_t r = 0; r < runs_.size(); ++r)
    runs_[r].features->noise_from(simulate(r));
}

std::size_t Campaign::n_judder_runs() const {
  std::size_t n = 0;
  for (const auto& r : runs_)
    n += r.model->n_judder_runs();
  return n;
}

} // namespace closeloop
