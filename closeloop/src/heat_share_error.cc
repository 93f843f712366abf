#include "closeloop/heat_share_error.h"

#include "closeloop/thermal_surrogate.h"
#include "common/errors.h"

#include <algorithm>

namespace closeloop {

namespace {
// eta of the surrogate's default partition (Charron's, Table 2).
double default_disc_share() {
  const ThermalSurrogateParameters p;
  return fe_thermal::HeatPartition(p.partition, p.disc, p.lining, p.pad_arc_deg / 360.0,
                                   p.fixed_disc_share)
      .disc_share();
}
} // namespace

double HeatShareError::max_scale() {
  return std::min(1.2, 1.0 / default_disc_share());
}

HeatShareError::HeatShareError(double scale) {
  set_parameters({scale});
}

void HeatShareError::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Heat share error");
  prm.declare_entry("Scale", "1", dealii::Patterns::Double(min_scale, max_scale()),
                    common::cat("[-] factor on the share eta of the friction heat entering the "
                                "disc (Charron's effusivity partition, Table 2: eta = ",
                                default_disc_share(), "); scale * eta <= 1, hence the upper bound ",
                                max_scale(), "; 1 = the partition as it is"));
  prm.leave_subsection();
  prm.leave_subsection();
}

HeatShareError HeatShareError::from_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Heat share error");
  HeatShareError e(prm.get_double("Scale"));
  prm.leave_subsection();
  prm.leave_subsection();
  return e;
}

std::vector<EffectParameter> HeatShareError::parameters() const {
  return {{"heat_share_scale", "-", scale_, min_scale, max_scale(), 1.0}};
}

void HeatShareError::set_parameters(const std::vector<double>& v) {
  common::require(v.size() == 1,
                  common::cat("heat_share_error: ", v.size(), " parameters given, 1 expected"));
  common::require(v[0] >= min_scale && v[0] <= max_scale(),
                  common::cat("heat_share_error: heat_share_scale = ", v[0], " outside its range [",
                              min_scale, ", ", max_scale(),
                              "] (the upper bound keeps scale * eta <= 1)"));
  scale_ = v[0];
}

void HeatShareError::modify_thermal_inputs(ThermalSurrogateParameters& params) const {
  params.heat_share_scale *= scale_;
}

} // namespace closeloop
