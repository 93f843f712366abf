#include "closeloop/convection_error.h"

#include "closeloop/thermal_surrogate.h"
#include "common/errors.h"

namespace closeloop {

ConvectionError::ConvectionError(double scale) {
  set_parameters({scale});
}

void ConvectionError::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Convection error");
  prm.declare_entry("Scale", "1", dealii::Patterns::Double(min_scale, max_scale),
                    "[-] factor on every convective coefficient of the disc (faces and vents; "
                    "fe_thermal's Limpert correlations); 1 = the correlations as they are");
  prm.leave_subsection();
  prm.leave_subsection();
}

ConvectionError ConvectionError::from_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Convection error");
  ConvectionError e(prm.get_double("Scale"));
  prm.leave_subsection();
  prm.leave_subsection();
  return e;
}

std::vector<EffectParameter> ConvectionError::parameters() const {
  return {{"convection_scale", "-", scale_, min_scale, max_scale, 1.0}};
}

void ConvectionError::set_parameters(const std::vector<double>& v) {
  common::require(v.size() == 1,
                  common::cat("convection_error: ", v.size(), " parameters given, 1 expected"));
  common::require(v[0] >= min_scale && v[0] <= max_scale,
                  common::cat("convection_error: convection_scale = ", v[0], " outside its range [",
                              min_scale, ", ", max_scale, "]"));
  scale_ = v[0];
}

void ConvectionError::modify_thermal_inputs(ThermalSurrogateParameters& params) const {
  params.convection_scale *= scale_;
}

} // namespace closeloop
