#pragma once
// An "effect": one physical or instrumental phenomenon, switched on at a chosen magnitude, that
// the synthetic-run generator (`brake-judder synth`) puts into a run and that the close-loop
// tries to find in a residual; also the rig calibrations of the close-loop's baseline (friction
// curve, caliper stiffness, inertia), which act through the same hooks. Each effect is one small
// class behind this interface (one new file pair per effect); docs/closeloop.md, "Effects".
//
// Where an effect acts in the data's path is decided by the one hook it implements, i.e. by the
// stage base it derives from; the forward model's caching follows from that stage alone (no
// flags that must agree with the overrides):
//
//   JudderInputEffect         modify_model_inputs           the judder model's parameters or
//                                                           excitation (a judder pass reruns)
//   ThermalInputEffect        modify_thermal_inputs         the disc-thermal surrogate's inputs
//                                                           (the cached judder pass is reused)
//   TemperatureFeedbackEffect modify_model_inputs_with_     the surrogate's face temperature
//                             temperature                   fed back into a second judder pass
//   TrueSignalEffect          modify_true_signals           the model's true signals (physics
//                                                           outside its equations; cached pass)
//   MeasurementEffect         modify_measurement            the sampled signals (instruments)
#include "closeloop/channel_table.h"
#include "judder/judder_parameters.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace closeloop {

struct ThermalSurrogateParameters; // closeloop/thermal_surrogate.h
struct SensorPosition;             // closeloop/measured_run.h

/// One parameter of an effect: its value, the box the close-loop's fit may search, its physical
/// prior range (where a fitted value is plausible, with the source of that range) and its neutral
/// value (the effect switched off).
struct EffectParameter {
  std::string name; ///< e.g. "pressure_gain"
  std::string unit; ///< e.g. "-", "bar"
  double value = 0;
  double lower = 0, upper = 0; ///< search box, lower <= value <= upper
  double neutral = 0;          ///< value at which the effect does nothing
  /// True for a magnitude (the effect vanishes at neutral); false for a shape parameter (a
  /// phase, a frequency) that means nothing while the magnitudes are neutral. The close-loop's
  /// significance test looks at magnitudes only.
  bool magnitude = true;
  /// Physical prior range; NaN = the search box. A fitted value outside it is "implausible" and
  /// never added, e.g. a T-M growth that cancels DTV0 (searched on both sides of 0 so that the
  /// report can say so).
  double plausible_lower = NAN, plausible_upper = NAN;
  std::string prior_source; ///< where the plausible range comes from (report, docs)
  /// Campaigns (several runs fitted together): true if the parameter takes one value per run
  /// (a property of the stop, e.g. its T-M growth), false if it is shared (a property of the
  /// rig, pads, disc or instruments).
  bool per_run = false;
  /// The close-loop searches the box on a logarithmic scale (a frequency over two decades:
  /// grid starts and steps spread evenly in log). Needs 0 < lower.
  bool log_scale = false;

  double plausible_lo() const { return std::isnan(plausible_lower) ? lower : plausible_lower; }
  double plausible_hi() const { return std::isnan(plausible_upper) ? upper : plausible_upper; }
};

/// The stage of the data's path an effect acts at (see the header comment).
enum class EffectStage {
  judder_inputs,
  thermal_inputs,
  temperature_feedback,
  true_signals,
  measurement
};
std::string to_string(EffectStage s);

/// What the forward model tells the true-signal effects about the run.
struct TrueSignalContext {
  const std::vector<SensorPosition>* displacement_sensors = nullptr; ///< rig positions
  /// The judder model's parameters of the pass that made the signals (after the judder-input
  /// effects, calibrations included); null outside the forward model.
  const judder::JudderModel::Parameters* model = nullptr;
};

class Effect {
public:
  virtual ~Effect() = default;

  /// Short identifier, e.g. "transducer_gain_offset".
  virtual std::string name() const = 0;
  /// The effect's parameters at their current values.
  virtual std::vector<EffectParameter> parameters() const = 0;
  /// Sets the parameters (same order and length as parameters()); InputError if a value is
  /// outside its search box.
  virtual void set_parameters(const std::vector<double>& values) = 0;
  /// Channels the effect should move (the close-loop ranks candidates on these).
  virtual std::vector<std::string> affected_channels() const = 0;
  /// Where it acts: fixed by the stage base the effect derives from.
  virtual EffectStage stage() const = 0;
  /// A copy with the same parameters (campaigns hold one instance per run).
  virtual std::shared_ptr<Effect> clone() const = 0;

  /// True if the residual is multimodal in the effect's parameters, so that its fit screens
  /// several starts even when every evaluation is a judder stop. Default: false.
  virtual bool multimodal_residual() const { return false; }

  /// True unless every parameter is at its neutral value.
  bool is_active() const;
  /// True for the effects that can only act on a judder pass (judder inputs, temperature
  /// feedback): each evaluation costs a judder stop.
  bool needs_judder_pass() const {
    return stage() == EffectStage::judder_inputs || stage() == EffectStage::temperature_feedback;
  }
  /// {"effect": name, "parameters": {name: {value, unit, lower, upper}}}: the ground truth the
  /// synth records beside (never inside) the run folder.
  nlohmann::json to_json() const;
};

/// Physics inside the judder model: pad stiffness vs pressure, T-M DTV growth, the friction-curve
/// and caliper-stiffness calibrations.
class JudderInputEffect : public Effect {
public:
  EffectStage stage() const final { return EffectStage::judder_inputs; }
  virtual void modify_model_inputs(judder::JudderRunParameters& params) const = 0;
};

/// The disc-thermal surrogate's inputs (emissivity, convection and heat-share errors,
/// temperature-dependent properties), before it runs on the friction power M_b omega of the
/// judder pass.
class ThermalInputEffect : public Effect {
public:
  EffectStage stage() const final { return EffectStage::thermal_inputs; }
  virtual void modify_thermal_inputs(ThermalSurrogateParameters& params) const = 0;
};

/// Feeds the surrogate's face temperature back into the judder model (friction fade): the
/// forward model runs the surrogate, then a second judder pass.
class TemperatureFeedbackEffect : public Effect {
public:
  EffectStage stage() const final { return EffectStage::temperature_feedback; }
  /// Called with the face temperature [C] at the instants time_s [s] (both the same length, time
  /// increasing); changes the judder inputs of the second pass.
  virtual void
  modify_model_inputs_with_temperature(judder::JudderRunParameters& params,
                                       const std::vector<double>& time_s,
                                       const std::vector<double>& face_temperature_C) const = 0;
};

/// On the model's true signals at its output rate (physics outside the model's equations: a hub
/// run-out, a caliper mounting resonance; the inertia calibration of the speed balance).
class TrueSignalEffect : public Effect {
public:
  EffectStage stage() const final { return EffectStage::true_signals; }
  virtual void modify_true_signals(ChannelTable& signals,
                                   const TrueSignalContext& context) const = 0;
};

/// On the sampled signals before noise and dropouts (instrument effects).
class MeasurementEffect : public Effect {
public:
  EffectStage stage() const final { return EffectStage::measurement; }
  virtual void modify_measurement(ChannelTable& signals) const = 0;
};

} // namespace closeloop
