#pragma once
// An effect with one physical parameter (radiation, convection and heat-share errors, friction
// fade, pad stiffness vs pressure, T-M DTV growth): name, parameter with its prior range,
// affected channels and the range check live here once; the derived class keeps only its
// physics (the hooks) and its parameter-file entry.
#include "closeloop/effect.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace closeloop {

class ScalarEffect : public Effect {
public:
  std::string name() const final { return name_; }
  std::vector<EffectParameter> parameters() const final { return {parameter_}; }
  /// One value inside the prior range; InputError naming the effect, the parameter, the value
  /// and the range otherwise.
  void set_parameters(const std::vector<double>& values) final;
  std::vector<std::string> affected_channels() const final { return channels_; }

protected:
  /// parameter: name, unit, initial value, prior range, neutral value (InputError if the value
  /// is outside the range); range_note is appended to the out-of-range message (why the bound is
  /// where it is).
  ScalarEffect(std::string name,
               EffectParameter parameter,
               std::vector<std::string> channels,
               std::string range_note = "");

  double value() const { return parameter_.value; }

  /// Declares "Effects/<subsection>/<entry>" as a Double in [lower, upper].
  static void declare_entry(dealii::ParameterHandler& prm,
                            const std::string& subsection,
                            const std::string& entry,
                            const std::string& default_value,
                            double lower,
                            double upper,
                            const std::string& help);
  /// Reads "Effects/<subsection>/<entry>".
  static double
  get_entry(dealii::ParameterHandler& prm, const std::string& subsection, const std::string& entry);

private:
  std::string name_;
  EffectParameter parameter_;
  std::vector<std::string> channels_;
  std::string range_note_;
};

} // namespace closeloop
