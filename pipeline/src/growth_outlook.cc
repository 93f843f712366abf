#include "pipeline/growth_outlook.h"

#include "common/errors.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace pipeline {

namespace {

std::string fmt(double x, int digits = 3) {
  if (!std::isfinite(x))
    return "–";
  std::ostringstream os;
  os << std::setprecision(digits) << x;
  return os.str();
}

double num(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>()
                                                                 : std::nan("");
}

std::string list(const std::vector<int>& v) {
  std::ostringstream os;
  for (std::size_t i = 0; i < v.size(); ++i)
    os << (i ? ", " : "") << v[i];
  return v.empty() ? "none" : os.str();
}

} // namespace

GrowthOutlook growth_outlook(const TeiMargin& tei,
                             const nlohmann::json& trace,
                             const nlohmann::json& passes) {
  GrowthOutlook out;
  std::ostringstream md;
  const double ours = num(trace, "fe_final_dtv_T_second_order_peak_to_peak_um");
  const double need = num(trace, "dtv_T_needed_for_paper_bpv_um");
  const double factor = need / ours;
  const double v0 = tei.initial_sliding_speed_m_s;
  md << "The paper's with-T-M BPV needs a 2nd-order DTV_T of " << fmt(need, 3)
     << " µm peak-to-peak with this run's gain; the FE predicts " << fmt(ours, 3) << " µm, a factor "
     << fmt(factor, 3) << " short. Three candidates, for this run's conditions:\n\n";

  // 1. TEI: the symmetric mode is the thickness variation (DTV); the antisymmetric one is
  // waviness (run-out), which the judder model sees only through the pads' compliance.
  const tei::OrderResult& o2 = tei.order(2);
  const tei::ModeResult& s2 = o2.symmetric;
  md << "1. **Thermoelastic instability** (`brake-judder tei`, docs/fe_thermal-tei.md; initial "
        "sliding speed V0 = "
     << fmt(v0, 4) << " m/s at R_e, stop " << fmt(tei.stop_time_s, 3) << " s). ";
  if (s2.onset_found) {
    const double amp = std::exp(s2.log_amplification);
    md << "Order 2, symmetric (thickness variation): critical speed " << fmt(s2.onset.speed, 3)
       << " m/s (" << fmt(s2.critical_rpm, 4) << " rpm), " << fmt(s2.onset.speed / v0, 3)
       << " × V0; growth rate at V0 " << fmt(s2.initial_growth.real(), 3)
       << " 1/s, amplification over the stop e^" << fmt(s2.log_amplification, 3) << " = "
       << fmt(amp, 3) << ". ";
    if (s2.onset.speed < v0)
      md << "The 2nd order is **unstable** at the start of this stop";
    else
      md << "The 2nd order is **stable** at this speed";
    md << (amp >= factor ? ": TEI alone could give the missing factor. "
                         : ": TEI cannot give the missing factor " + fmt(factor, 3) + ". ");
  } else {
    md << "Order 2, symmetric: no onset below " << fmt(1e3, 4) << " m/s (stable). ";
  }
  md << "Unstable at V0, symmetric orders: " << list(tei.unstable_orders(true))
     << "; antisymmetric (waviness, not thickness) orders: " << list(tei.unstable_orders(false))
     << ". Not the run's own values (the `tei` defaults, the paper's disc): ";
  for (std::size_t i = 0; i < tei.defaults_used.size(); ++i)
    md << (i ? "; " : "") << tei.defaults_used[i];
  md << ".\n";

  // 2. Two-way coupling.
  md << "2. **Two-way coupling** (the FE driven by the with-T-M judder history). ";
  nlohmann::json two_way = nullptr;
  if (passes.is_array() && passes.size() >= 2) {
    const double first = num(passes.front(), "final_dtv_T_second_order_peak_to_peak_um");
    const double last = num(passes.back(), "final_dtv_T_second_order_peak_to_peak_um");
    md << passes.size() << " passes: 2nd-order DTV_T " << fmt(first, 4) << " → " << fmt(last, 4)
       << " µm (gain " << fmt(last / first, 4) << "), against the missing factor "
       << fmt(factor, 3) << ".\n";
    two_way = {{"passes", passes.size()}, {"gain", last / first}};
  } else {
    md << "Not run here (one pass): `--set \"Coupling/Passes=3\"` measures its gain.\n";
  }
  md << "3. **The parameters that drive thermal DTV** (pad stiffness and thickness, ring "
        "thickness, speed, pressure, DTV0, conductivity): not computed by `run`; "
        "`scripts/mechanism-map.sh` maps them one at a time about the paper's stop "
        "(docs/fe_thermal-mechanism-map.md), `brake-judder sweep` about this case.\n";
  md << "\nNothing here is tuned: every number is computed for this run's parameters (those at "
        "the TEI defaults are listed above).\n";
  out.markdown = md.str();
  out.json = {{"dtv_T_needed_for_paper_bpv_um", std::isfinite(need) ? nlohmann::json(need) : nullptr},
              {"fe_dtv_T_second_order_pp_um", std::isfinite(ours) ? nlohmann::json(ours) : nullptr},
              {"missing_factor", std::isfinite(factor) ? nlohmann::json(factor) : nullptr},
              {"tei", tei.to_json()},
              {"two_way", two_way}};
  return out;
}

} // namespace pipeline
