#include "closeloop/disc_radiation.h"

#include "closeloop/thermal_surrogate.h"
#include "common/errors.h"

namespace closeloop {

DiscRadiation::DiscRadiation(double emissivity) {
  set_parameters({emissivity});
}

void DiscRadiation::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Disc radiation");
  prm.declare_entry("Emissivity", "0", dealii::Patterns::Double(0, max_emissivity),
                    "[-] grey-body emissivity of the friction faces, q = eps sigma (T^4 - "
                    "T_amb^4); 0 = no radiation, as in the paper (machined grey iron ~0.3-0.4, "
                    "oxidised ~0.6-0.8)");
  prm.leave_subsection();
  prm.leave_subsection();
}

DiscRadiation DiscRadiation::from_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Disc radiation");
  DiscRadiation e(prm.get_double("Emissivity"));
  prm.leave_subsection();
  prm.leave_subsection();
  return e;
}

std::vector<EffectParameter> DiscRadiation::parameters() const {
  return {{"emissivity", "-", emissivity_, 0.0, max_emissivity, 0.0}};
}

void DiscRadiation::set_parameters(const std::vector<double>& v) {
  common::require(v.size() == 1,
                  common::cat("disc_radiation: ", v.size(), " parameters given, 1 expected"));
  common::require(v[0] >= 0.0 && v[0] <= max_emissivity,
                  common::cat("disc_radiation: emissivity = ", v[0], " outside its range [0, ",
                              max_emissivity, "]"));
  emissivity_ = v[0];
}

void DiscRadiation::modify_thermal_inputs(ThermalSurrogateParameters& params) const {
  params.emissivity = emissivity_;
}

} // namespace closeloop
