#include "closeloop/pad_stiffness_pressure.h"

#include "common/errors.h"

#include <cmath>

namespace closeloop {

namespace {
// Prior: |beta| up to 2 %/bar; with P0 - P_ref within +-25 bar the stiffness factor stays in
// [0.5, 1.5] (kept >= 0.1 in any case: a contact cannot lose its stiffness).
constexpr double beta_max = 0.02;
} // namespace

PadStiffnessPressure::PadStiffnessPressure(double beta, double reference_bar)
    : reference_bar_(reference_bar) {
  common::require(reference_bar > 0 && reference_bar <= 1000,
                  common::cat("pad_stiffness_pressure: reference pressure ", reference_bar,
                              " bar outside (0, 1000]"));
  set_parameters({beta});
}

void PadStiffnessPressure::declare_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Pad stiffness pressure");
  prm.declare_entry("Sensitivity", "0", dealii::Patterns::Double(-beta_max, beta_max),
                    "[1/bar] beta in k_p = k_p,ref [1 + beta (P0 - P_ref)], evaluated at the "
                    "run's line pressure P0; 0: pressure-independent pad stiffness");
  prm.declare_entry("Reference pressure", "45", dealii::Patterns::Double(1e-3, 1000),
                    "[bar] P_ref, the pressure at which k_p,ref (Caliper/Pad contact stiffness) "
                    "holds (paper: its case at 45 bar)");
  prm.leave_subsection();
  prm.leave_subsection();
}

PadStiffnessPressure PadStiffnessPressure::from_parameters(dealii::ParameterHandler& prm) {
  prm.enter_subsection("Effects");
  prm.enter_subsection("Pad stiffness pressure");
  PadStiffnessPressure e(prm.get_double("Sensitivity"), prm.get_double("Reference pressure"));
  prm.leave_subsection();
  prm.leave_subsection();
  return e;
}

std::vector<EffectParameter> PadStiffnessPressure::parameters() const {
  return {{"pad_stiffness_sensitivity", "1/bar", beta_, -beta_max, beta_max, 0.0}};
}

void PadStiffnessPressure::set_parameters(const std::vector<double>& v) {
  common::require(v.size() == 1, common::cat("pad_stiffness_pressure: ", v.size(),
                                             " parameters given, 1 expected"));
  common::require(std::abs(v[0]) <= beta_max,
                  common::cat("pad_stiffness_pressure: pad_stiffness_sensitivity = ", v[0],
                              " 1/bar outside its range [", -beta_max, ", ", beta_max, "]"));
  beta_ = v[0];
}

void PadStiffnessPressure::modify_model_inputs(judder::JudderRunParameters& p) const {
  const double factor = std::max(0.1, 1.0 + beta_ * (p.line_pressure_bar - reference_bar_));
  p.model.k_p *= factor;
}

} // namespace closeloop
