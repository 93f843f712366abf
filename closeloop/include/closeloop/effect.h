#pragma once
// An "effect": one physical or instrumental phenomenon, switched on at a chosen magnitude, that
// the synthetic-run generator (`brake-judder synth`) puts into a run and that the close-loop of
// issue 6 will later try to find in a residual. Each effect is one small class behind this
// interface (one new file per effect); docs/closeloop.md, "Effects", describes the plan.
//
// The synth calls the hooks in the data's order:
//   modify_model_inputs   before the simulation: physics that changes the model's inputs or
//                         parameters (friction fade, pad stiffness, heat share, ...);
//   modify_true_signals   on the model's true signals at its output rate, after the simulation
//                         (physics outside the model's equations: a hub run-out adding a
//                         1st-order pressure component, a caliper mounting resonance);
//   modify_measurement    on the sampled signals before noise and dropouts (instrument effects:
//                         transducer gain and offset).
// Each hook has an identity default, so an effect overrides only the ones it needs.
#include "closeloop/channel_table.h"
#include "judder/judder_parameters.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace closeloop {

/// One physical parameter of an effect: the value it is on at, its prior range (what the
/// close-loop's fit may explore) and its neutral value (the effect switched off).
struct EffectParameter {
  std::string name; ///< e.g. "pressure_gain"
  std::string unit; ///< e.g. "-", "bar"
  double value = 0;
  double lower = 0, upper = 0; ///< prior range, lower <= value <= upper
  double neutral = 0;          ///< value at which the effect does nothing
};

class Effect {
public:
  virtual ~Effect() = default;

  /// Short identifier, e.g. "transducer_gain_offset".
  virtual std::string name() const = 0;
  /// The effect's parameters at their current values.
  virtual std::vector<EffectParameter> parameters() const = 0;
  /// Sets the parameters (same order and length as parameters()); InputError if a value is
  /// outside its prior range.
  virtual void set_parameters(const std::vector<double>& values) = 0;
  /// Channels the effect should move (the close-loop ranks candidates on these).
  virtual std::vector<std::string> affected_channels() const = 0;

  virtual void modify_model_inputs(judder::JudderRunParameters& /*params*/) const {}
  virtual void modify_true_signals(ChannelTable& /*signals*/) const {}
  virtual void modify_measurement(ChannelTable& /*signals*/) const {}

  /// True unless every parameter is at its neutral value.
  bool is_active() const;
  /// {"effect": name, "parameters": {name: {value, unit, lower, upper}}}: the ground truth the
  /// synth records beside (never inside) the run folder.
  nlohmann::json to_json() const;
};

} // namespace closeloop
