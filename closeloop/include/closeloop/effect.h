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

struct ThermalSurrogateParameters; // closeloop/thermal_surrogate.h
struct SensorPosition;             // closeloop/measured_run.h

/// One physical parameter of an effect: the value it is on at, its prior range (what the
/// close-loop's fit may explore) and its neutral value (the effect switched off).
struct EffectParameter {
  std::string name; ///< e.g. "pressure_gain"
  std::string unit; ///< e.g. "-", "bar"
  double value = 0;
  double lower = 0, upper = 0; ///< prior range, lower <= value <= upper
  double neutral = 0;          ///< value at which the effect does nothing
  /// True for a magnitude (the effect vanishes at neutral); false for a shape parameter (a
  /// phase, a frequency) that means nothing while the magnitudes are neutral. The close-loop's
  /// significance test looks at magnitudes only.
  bool magnitude = true;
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
  /// Thermal effects (emissivity, convection and heat-share errors, temperature-dependent disc
  /// properties) change the disc-thermal surrogate's inputs before it runs on the friction power
  /// M_b omega of the first judder pass.
  virtual void modify_thermal_inputs(ThermalSurrogateParameters& /*params*/) const {}
  /// True if the effect feeds the disc temperature back into the judder model (friction fade):
  /// the forward model then runs the surrogate and a second judder pass.
  virtual bool needs_disc_temperature() const { return false; }
  /// Called with the surrogate's face temperature [C] at the instants time_s [s] (both the same
  /// length, time increasing) when needs_disc_temperature(); changes the judder inputs of the
  /// second pass.
  virtual void
  modify_model_inputs_with_temperature(judder::JudderRunParameters& /*params*/,
                                       const std::vector<double>& /*time_s*/,
                                       const std::vector<double>& /*face_temperature_C*/) const {}
  virtual void modify_true_signals(ChannelTable& /*signals*/) const {}
  virtual void modify_measurement(ChannelTable& /*signals*/) const {}

  /// False if the effect acts only through modify_true_signals / modify_measurement: the
  /// close-loop's forward model then reuses a cached judder simulation when only this effect's
  /// parameters change (finite-difference sensitivities cost no judder run). Conservative
  /// default: true.
  virtual bool acts_before_simulation() const { return true; }
  /// False if the effect, although it acts before the signals are formed, leaves the (first)
  /// judder pass unchanged: the thermal effects, which change only the disc-thermal surrogate's
  /// inputs. The forward model then reuses a cached judder pass and reruns only the surrogate
  /// (a fraction of a second), and the fit treats the effect as cheap. Default:
  /// acts_before_simulation().
  virtual bool changes_judder_inputs() const { return acts_before_simulation(); }
  /// True if the residual is multimodal in the effect's parameters, so that its fit screens
  /// several starts (and fits from the best) even when every evaluation is a judder stop. Friction
  /// fade: a change of mu changes the deceleration, the model's disc angle drifts against the
  /// data's, and the order features wrap in phase (measured: from gamma = 0 the fit of a 1e-3 /K
  /// fade stalls at 0, from 5e-4 at 3.4e-4, from 1e-3 at the truth). Default: false.
  virtual bool multimodal_residual() const { return false; }
  /// The displacement sensors of the run (rig positions), given by the forward model before
  /// modify_true_signals, for effects that move them (hub run-out). Default: ignored.
  virtual void set_displacement_sensors(const std::vector<SensorPosition>& /*sensors*/) {}

  /// True unless every parameter is at its neutral value.
  bool is_active() const;
  /// {"effect": name, "parameters": {name: {value, unit, lower, upper}}}: the ground truth the
  /// synth records beside (never inside) the run folder.
  nlohmann::json to_json() const;
};

} // namespace closeloop
