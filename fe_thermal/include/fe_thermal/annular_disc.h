#pragma once
// A solid annular disc (no vents, no hat) as an all-hex mesh with the ids of mesh_ids.h, for
// verification tests and benchmarks of the FE stage independent of the mesher:
// r_in <= r <= r_out, -h/2 <= z <= h/2 (z = rotation axis, mid-plane z = 0), cells uniform in r,
// phi and z. Boundary ids: z = -h/2 inboard friction face (10), z = +h/2 outboard (11), r = r_out
// outer rim (13), r = r_in mounting face (16: the disc is held at its bore, a stand-in for the
// hat). Material ids: inboard_plate below the mid-plane, outboard_plate above.
// The cold run-out enters the node coordinates as in the mesher: every node is moved axially by
// the face value scaled linearly through the thickness, z' = z + (2 z / h) * f_face(r, phi) with
// f_face positive away from the mid-plane (inner face for z < 0, outer for z > 0).
#include <deal.II/grid/tria.h>

#include <functional>

namespace fe_thermal {

struct AnnularDiscGeometry {
  double inner_radius_m = 0.066;
  double outer_radius_m = 0.128;
  double thickness_m = 0.022;
  unsigned int n_radial = 6;
  unsigned int n_circumferential = 108;
  unsigned int n_axial = 4; ///< even, so that the mid-plane is a mesh plane
  /// Axial position of each face [m], positive away from the mid-plane, at (r [m], phi [rad]).
  std::function<double(double r, double phi)> inner_runout, outer_runout;
};

void make_annular_disc(dealii::Triangulation<3>& tria, const AnnularDiscGeometry& g);

} // namespace fe_thermal
