#include "common/dtv0_checks.h"

#include "common/errors.h"

#include <algorithm>

namespace common {

double max_dtv0_peak_to_peak_um(const FaceRunout& runout) {
  if (runout.is_flat())
    return 0.0;
  // A harmonic run-out does not depend on the radius: any radius gives its DTV0.
  const std::vector<double> radii =
      runout.is_measured() ? runout.radii_mm() : std::vector<double>{100.0};
  double pp = 0.0;
  for (const double r : radii) {
    const auto [lo, hi] = runout.dtv_range_um(r);
    pp = std::max(pp, hi - lo);
  }
  return pp;
}

void require_plausible_dtv0(double pp_um,
                            const std::string& what,
                            const std::string& detail,
                            const std::string& hint) {
  if (!(pp_um > max_plausible_dtv0_pp_um))
    return;
  throw InputError(cat(what, ": DTV0 is ", pp_um, " um peak-to-peak", detail,
                       ", beyond any brake disc's thickness variation (at most ",
                       max_plausible_dtv0_pp_um, " um; a disc is reworked at ~15-20 um): ", hint));
}

std::string dtv0_resolution_warning(double pp_um,
                                    const std::string& what,
                                    const std::string& where,
                                    const std::string& hint) {
  // 1e-9 um: the rounding of the circumferential mean, a zero DTV0 (its own warning where it
  // matters), not a measurable thickness.
  if (!(pp_um >= 1e-9 && pp_um < min_resolved_dtv0_pp_um))
    return {};
  return cat(what, ": DTV0 is ", pp_um, " um peak-to-peak", where,
             ", below what a run-out gauge resolves (", min_resolved_dtv0_pp_um, " um): ", hint);
}

std::string dtv0_radii_warning(const std::vector<double>& radii_mm,
                               double pad_inner_mm,
                               double pad_outer_mm,
                               const std::string& what,
                               const std::string& consequence) {
  if (radii_mm.empty() || (radii_mm.back() >= pad_inner_mm && radii_mm.front() <= pad_outer_mm))
    return {};
  const double lo = radii_mm.front(), hi = radii_mm.back();
  std::string unit_hint;
  if (hi * 1000 >= pad_inner_mm && lo * 1000 <= pad_outer_mm)
    unit_hint = cat(" (in metres: ", lo, "-", hi, " m = ", lo * 1000, "-", hi * 1000, " mm)");
  return cat(what, ": its radii (", lo, "-", hi,
             " mm) lie outside the pads' (Brake/Pad inner radius, Pad outer radius: ", pad_inner_mm,
             "-", pad_outer_mm, " mm): ", consequence, "; radius_mm in another unit?", unit_hint);
}

} // namespace common
