#pragma once
// A campaign: the measured runs the close-loop fits together (one run is a campaign of one), with
// the model they share. Each run has its own forward model (its conditions, DTV0, measured
// kinematics) and residual features; the model is a list of effects, each held as one instance
// per run whose parameters are shared (a property of the rig, pads, disc or instruments) or per
// run (a property of the stop) as EffectParameter::per_run says.
//
//   Campaign c(runs);
//   const std::size_t f = c.add(std::make_shared<FrictionCurveCalibration>(), true);
//   auto free = c.free_parameters({f});
//   c.set(free, x);                                   // box-scaled values
//   Eigen::VectorXd z = c.weighted_residual(Fold::fit); // all runs, concatenated
//
// The runs are simulated in parallel (one thread per run, at most the hardware's threads): each
// run's forward model and effect instances are touched by one thread only.
#include "closeloop/effect.h"
#include "closeloop/forward_model.h"
#include "closeloop/measured_run.h"
#include "closeloop/residuals.h"

#include <Eigen/Dense>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace closeloop {

struct CampaignRun {
  std::string name;   ///< run name (report)
  std::string folder; ///< the run folder
  std::shared_ptr<const MeasuredRun> run;
  std::shared_ptr<ForwardModel> model;
  std::shared_ptr<ResidualFeatures> features;
  bool inertia_declared = true; ///< run.json gave inertia_kgm2
};

/// One effect of the model: an instance per run.
struct CampaignEffect {
  std::string name;
  bool calibration = false;
  std::vector<std::shared_ptr<Effect>> per_run;
  /// Runs the effect acts in (false: held at neutral there, e.g. the inertia calibration in a
  /// run that declares its inertia).
  std::vector<bool> active_in;
};

/// A free parameter of a fit: effect `effect`, its parameter `parameter`, in run `run` (per-run
/// parameters) or in every run it is active in (shared: run = -1).
struct FreeParameter {
  std::size_t effect = 0;
  std::size_t parameter = 0;
  int run = -1;
  double lower = 0, upper = 1;
  bool log_scale = false;
  std::string label; ///< "effect.parameter" or "effect.parameter[run]"

  /// Box coordinate x in [0, 1] of a value, the value at x, and d value / dx at x.
  double to_box(double v) const {
    if (!(upper > lower))
      return 0.0;
    return log_scale ? std::log(v / lower) / std::log(upper / lower)
                     : (v - lower) / (upper - lower);
  }
  double from_box(double x) const {
    return log_scale ? lower * std::pow(upper / lower, x) : lower + x * (upper - lower);
  }
  double slope(double x) const {
    return log_scale ? from_box(x) * std::log(upper / lower) : upper - lower;
  }
};

class Campaign {
public:
  using Fold = ResidualFeatures::Fold;

  explicit Campaign(std::vector<CampaignRun> runs);

  std::size_t n_runs() const { return runs_.size(); }
  const CampaignRun& run(std::size_t r) const { return runs_[r]; }
  CampaignRun& run(std::size_t r) { return runs_[r]; }

  const std::vector<CampaignEffect>& effects() const { return effects_; }
  /// Adds the prototype (cloned per run; `active_in` empty = every run); returns its index.
  std::size_t
  add(const std::shared_ptr<Effect>& prototype, bool calibration, std::vector<bool> active_in = {});
  /// Removes the effect at index (later indices shift down by one).
  void remove(std::size_t index);
  /// Index of the effect named `name`, or -1.
  long find(const std::string& name) const;
  /// Sets every parameter of effect `index` to its neutral value in every run.
  void set_neutral(std::size_t index);

  /// The free parameters of the listed effects (a shared parameter once, a per-run one per run
  /// it is active in).
  std::vector<FreeParameter> free_parameters(const std::vector<std::size_t>& effects) const;
  /// Box-scaled current values / setting them (clamped to the box).
  Eigen::VectorXd get(const std::vector<FreeParameter>& p) const;
  void set(const std::vector<FreeParameter>& p, const Eigen::VectorXd& x);
  /// Physical value of free parameter i at box-scaled x_i.
  static double value(const FreeParameter& p, double x) { return p.from_box(x); }
  /// The EffectParameter (of the first run the effect is active in) behind a free parameter.
  EffectParameter parameter(const FreeParameter& p) const;

  /// The effects of run r that act there (for the forward model).
  ForwardModel::Effects effects_of_run(std::size_t r) const;
  /// The simulated channels of run r at its instants.
  ChannelTable simulate(std::size_t r) const;
  /// Weighted residual of every run in the fold, concatenated in run order.
  Eigen::VectorXd weighted_residual(Fold fold) const;
  /// Per feature of weighted_residual(fold): its cluster (run * windows + validation window) and
  /// its run.
  std::vector<int> clusters(Fold fold) const;
  std::vector<std::size_t> run_of_feature(Fold fold) const;
  /// Per feature of weighted_residual(fold): channel name and component type (0 trend, n order n).
  struct FeatureKind {
    std::size_t run;
    std::string channel;
    int type;
  };
  std::vector<FeatureKind> feature_kinds(Fold fold) const;
  std::size_t n_features(Fold fold) const;
  /// Re-estimates every run's noise levels from its residual against the current model.
  void estimate_noise();

  std::size_t n_judder_runs() const;

private:
  std::vector<CampaignRun> runs_;
  std::vector<CampaignEffect> effects_;
};

} // namespace closeloop
