#pragma once
// The axial morph that puts the measured (or specified) face run-out into the flat mesh.
//
// A friction-face node at disc angle phi and radius r moves to
//   z = -h/2 - inner_um(phi, r) 1e-6   (inboard face),   z = +h/2 + outer_um(phi, r) 1e-6,
// exactly (the run-out is positive away from the mid-plane). Every other node of the friction
// ring moves by the linear blend of the two face shifts through the thickness,
//   u(phi, r, z) = u_in (h/2 - z)/h + u_out (z + h/2)/h,   u_in = -inner 1e-6, u_out = +outer 1e-6,
// so the plates and vanes move together and each cell's height changes by at most
// |u_out - u_in| / h (1.4 % for 300 um over 22 mm): no cell inverts or degrades. Inside the
// ring (r < r_ring_in: the neck) the shift evaluated at r_ring_in fades to zero at the hat's
// outer radius with a C1 smoothstep, so the hat and the mounting face stay exactly as designed.
#include "common/face_runout.h"
#include "mesher/disc_geometry.h"

namespace mesher {

class RunoutMorph {
public:
  RunoutMorph(const DiscGeometry& geometry, const common::FaceRunout& runout);

  /// Axial shift [m] of a node of the flat disc at angle phi [deg], radius r [m], height z [m]
  /// (z inside [-h/2, h/2] for shifted nodes; 0 elsewhere).
  double axial_shift(double phi_deg, double r, double z) const;

private:
  const DiscGeometry& g_;
  const common::FaceRunout& runout_;
};

} // namespace mesher
