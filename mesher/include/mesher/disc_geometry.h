#pragma once
// The parametric ventilated disc: every dimension and every mesh resolution parameter.
//
// Cross-section in the global cylindrical frame (r, phi, z), z along the axis of rotation, the
// friction ring's mid-plane at z = 0. Drawn for the default hat side (outboard, +z):
//
//   z ^        flange (hat, material 1)
//     |  b5 +--------------------+
//     |     | mounting |         |          the mounting face (id 16) is the flange face that
//     |  b4 +----------+----+----+          faces the ring, r in [r_bore, r_mount]
//     |                     |hat |          hat wall (material 1)
//     |                     |wall|
//     |  b3                 +----+------+-----------------------------+ outboard friction face
//     |                     |   neck    |  outboard plate (4)         |
//     |  b2                 +-----------+-----------------------------+
//     |                                 |  vanes (5) / vent channels  |
//     |  b1                             +-----------------------------+
//     |                                 |  inboard plate (3)          |
//     |  b0                             +-----------------------------+ inboard friction face
//     +---------------------------------------------------------------------------> r
//       r_bore   r_mount   r_hat_in r_hat_out r_ring_in    R_e          r_outer
//
// b0 = -h/2, b1 = b0 + t_inboard, b2 = h/2 - t_outboard, b3 = h/2, b4 = b3 + hat height - flange
// thickness, b5 = b3 + hat height. With the hat on the inboard side the picture is mirrored in
// z (the neck joins the inboard plate and the hat protrudes towards -z).
//
// Circumferentially the disc has n_vanes pitches of 360/n_vanes degrees; pitch k starts with the
// vane, phi in [k p, k p + w_vane], followed by the vent channel. Units: the struct stores SI
// (metres, radians); parameter files use millimetres and degrees (the engineer's units).
#include "common/parameter_handler.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace mesher {

enum class HatSide { outboard, inboard };

struct DiscGeometry {
  // ---- dimensions [m]
  double outer_radius = 0.128;      ///< friction ring outer radius (rim)
  double ring_inner_radius = 0.064; ///< inner radius of both plates and of the vanes
  double effective_radius = 0.0957; ///< R_e: a node line of the mesh (sensors, DTV_T output)
  double thickness = 0.022;         ///< h: disc thickness between the friction faces
  double inboard_plate_thickness = 0.0065;
  double outboard_plate_thickness = 0.0065;
  int n_vanes = 36;
  double vane_angle = 3.0 * M_PI / 180.0; ///< angular width of one vane [rad]
  HatSide hat_side = HatSide::outboard;
  double hat_outer_radius = 0.060;   ///< outer radius of the hat wall; the neck spans to r_ring_in
  double hat_wall_thickness = 0.005; ///< radial thickness of the hat wall
  double hat_height = 0.026;         ///< axial distance hat-side friction face -> flange top
  double flange_thickness = 0.006;   ///< axial thickness of the hat's mounting flange
  double bore_radius = 0.0325;       ///< centre bore
  double mounting_radius = 0.052;    ///< outer radius of the mounting (hub contact) face

  // ---- resolution (divisions before the global refinement factor)
  int n_circ_vane = 1;    ///< circumferential divisions across one vane
  int n_circ_channel = 2; ///< circumferential divisions across one vent channel
  // The defaults are the paper's 16 radii x 8 heights x 108 circumferential divisions, refined
  // where the FE stage's answer needs it (docs/fe_thermal.md, "Mesh convergence of the
  // default"): 8 + 8 ring divisions instead of 3 + 3, cut at the pad band's edges.
  int n_rad_ring_inside = 8;  ///< radial divisions of the ring between r_ring_in and R_e
  int n_rad_ring_outside = 8; ///< radial divisions of the ring between R_e and r_outer
  int n_rad_neck = 2;
  int n_rad_hat_wall = 2;
  int n_rad_flange = 2;   ///< between the mounting face and the hat wall
  int n_rad_mounting = 3; ///< across the mounting face
  int n_ax_plate = 1;     ///< axial divisions of each plate (and of the neck)
  int n_ax_vane = 2;
  int n_ax_hat_wall = 2;
  int n_ax_flange = 1;
  /// Multiplies every division count above (rounded to the nearest integer, at least 1): 1, 1.5,
  /// 2, 3 ... for a convergence study.
  double refinement = 1.0;
  /// Axial grading of each plate (and the neck): size of its cell next to the vanes over the
  /// size of its cell at the friction face (1: uniform; > 1: thinner cells at the face).
  double plate_grading = 1.0;
  /// Extra node circles of the friction ring [m] (e.g. the pad band's edges), strictly inside
  /// (r_ring_in, r_outer) and != R_e; the ring's radial divisions inside/outside R_e are spread
  /// over the pieces they cut (in proportion to length, at least one each).
  /// from_parameters: the pads' inner and outer radii (common::BrakeGeometry, Brake/Pad inner
  /// radius, Pad outer radius, 66 / 120 mm), where the frictional heat input starts and stops,
  /// plus Mesh resolution/Ring node radii.
  std::vector<double> ring_node_radii = {0.066, 0.120};

  // ---- report only
  double density = 7200.0; ///< [kg/m^3] grey cast iron, paper Table 2 (for the mass report)

  /// Declares every entry (mm, deg in the files) in subsections "Disc geometry" and
  /// "Mesh resolution", with the defaults above.
  static void declare_parameters(common::ParameterHandler& prm);
  /// Reads the entries declared above and validates them (validate()).
  static DiscGeometry from_parameters(common::ParameterHandler& prm);

  /// Checks consistency (plates thinner than the disc, bore < mounting < hat < ring < R_e < rim,
  /// vane narrower than its pitch, ...). Throws common::InputError naming the parameter(s).
  void validate() const;

  double pitch_angle() const { return 2.0 * M_PI / n_vanes; }
  double vane_height() const {
    return thickness - inboard_plate_thickness - outboard_plate_thickness;
  }
  double hat_side_plate_thickness() const {
    return hat_side == HatSide::outboard ? outboard_plate_thickness : inboard_plate_thickness;
  }
  /// A division count n after the refinement factor: max(1, round(n * refinement)).
  int divisions(int n) const { return std::max(1, static_cast<int>(std::lround(n * refinement))); }
  /// The widest angle between neighbouring node angles of a ring [rad] (a vane's or a
  /// channel's division).
  double widest_angular_division() const {
    return std::max(vane_angle / divisions(n_circ_vane),
                    (pitch_angle() - vane_angle) / divisions(n_circ_channel));
  }
  /// The mesh's cells are straight between its node angles: the rim is a polygon, whose edges
  /// come closest to the axis at their midpoints, outer_radius x cos(half the widest angular
  /// division) [m]. A pad grid point beyond it is off the friction face.
  double rim_inscribed_radius() const {
    return outer_radius * std::cos(0.5 * widest_angular_division());
  }
  int n_circumferential() const {
    return n_vanes * (divisions(n_circ_vane) + divisions(n_circ_channel));
  }

  /// Exact volume of the parametric solid (flat faces) [m^3], per material id 1..5 (index = id).
  std::vector<double> analytic_volume_by_material() const;
  /// An upper bound of the mesh's cell count (every radial by every axial division, all the way
  /// round): the memory guard of validate() and the size the mesher announces before building.
  double max_cells() const;
  double analytic_volume() const;
};

} // namespace mesher
