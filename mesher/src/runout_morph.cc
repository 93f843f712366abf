#include "mesher/runout_morph.h"

#include <algorithm>

namespace mesher {

RunoutMorph::RunoutMorph(const DiscGeometry& geometry, const common::FaceRunout& runout)
    : g_(geometry)
    , runout_(runout) {}

double RunoutMorph::axial_shift(double phi_deg, double r, double z) const {
  if (runout_.is_flat())
    return 0.0; // exactly flat faces, not merely within round-off
  const double h = g_.thickness;
  if (z < -0.5 * h - 1e-12 || z > 0.5 * h + 1e-12 || r < g_.hat_outer_radius)
    return 0.0;
  double fade = 1.0;
  double r_eval = r;
  if (r < g_.ring_inner_radius) {
    const double s = (r - g_.hat_outer_radius) / (g_.ring_inner_radius - g_.hat_outer_radius);
    fade = s * s * (3.0 - 2.0 * s);
    r_eval = g_.ring_inner_radius;
  }
  const double r_mm = r_eval * 1e3;
  const double u_in = -runout_.inner_um(phi_deg, r_mm) * 1e-6;
  const double u_out = runout_.outer_um(phi_deg, r_mm) * 1e-6;
  const double w_out = std::clamp((z + 0.5 * h) / h, 0.0, 1.0);
  return fade * ((1.0 - w_out) * u_in + w_out * u_out);
}

} // namespace mesher
