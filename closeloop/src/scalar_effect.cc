#include "closeloop/scalar_effect.h"

#include "common/errors.h"

namespace closeloop {

ScalarEffect::ScalarEffect(std::string name,
                           EffectParameter parameter,
                           std::vector<std::string> channels,
                           std::string range_note)
    : name_(std::move(name))
    , parameter_(std::move(parameter))
    , channels_(std::move(channels))
    , range_note_(std::move(range_note)) {
  set_parameters({parameter_.value});
}

void ScalarEffect::set_parameters(const std::vector<double>& v) {
  common::require(v.size() == 1,
                  common::cat(name_, ": ", v.size(), " parameters given, 1 expected"));
  const EffectParameter& p = parameter_;
  common::require(v[0] >= p.lower && v[0] <= p.upper,
                  common::cat(name_, ": ", p.name, " = ", v[0], p.unit == "-" ? "" : " " + p.unit,
                              " outside its range [", p.lower, ", ", p.upper, "]",
                              range_note_.empty() ? "" : " " + range_note_));
  parameter_.value = v[0];
}

void ScalarEffect::declare_entry(dealii::ParameterHandler& prm,
                                 const std::string& subsection,
                                 const std::string& entry,
                                 const std::string& default_value,
                                 double lower,
                                 double upper,
                                 const std::string& help) {
  prm.enter_subsection("Effects");
  prm.enter_subsection(subsection);
  prm.declare_entry(entry, default_value, dealii::Patterns::Double(lower, upper), help);
  prm.leave_subsection();
  prm.leave_subsection();
}

double ScalarEffect::get_entry(dealii::ParameterHandler& prm,
                               const std::string& subsection,
                               const std::string& entry) {
  prm.enter_subsection("Effects");
  prm.enter_subsection(subsection);
  const double v = prm.get_double(entry);
  prm.leave_subsection();
  prm.leave_subsection();
  return v;
}

} // namespace closeloop
