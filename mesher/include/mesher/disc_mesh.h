#pragma once
// The structured all-hexahedral mesh of a ventilated disc, held in memory: what the writers
// (MSH, VTU, CSV, report) and in-process users (tests, the pipeline) work on.
//
// Node order of a hexahedron is Gmsh's / VTK's (type 5 / VTK_HEXAHEDRON): nodes 0-3 the bottom
// face counter-clockwise seen from the top, 4-7 the top face. In the mesher's cells the local
// axes are (r, phi, z) in that order, so every cell is right-handed (positive Jacobian) unless
// the run-out morph distorted it beyond repair (build_disc_mesh checks that it did not).
// Boundary quads are ordered so that their normal (right-hand rule) points out of the solid.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mesher {

struct BoundaryQuad {
  std::array<std::uint32_t, 4> nodes; ///< outward-oriented
  std::uint32_t cell;                 ///< the cell it bounds
  std::uint8_t id;                    ///< a boundary id of mesh_ids.h
};

struct DiscMesh {
  std::vector<std::array<double, 3>> nodes;        ///< x, y, z [m], global frame
  std::vector<std::array<std::uint32_t, 8>> cells; ///< hexahedra (Gmsh/VTK order)
  std::vector<std::uint8_t> material;              ///< material id per cell (mesh_ids.h)
  std::vector<BoundaryQuad> boundary;              ///< every boundary face exactly once
  std::vector<double> axial_shift;                 ///< run-out morph applied per node [m]

  /// Friction-face node pairs: inboard_face_nodes[i] (z ~ -h/2) and outboard_face_nodes[i]
  /// (z ~ +h/2) sit at the same nominal disc angle face_angle_deg[i] and radius face_radius_mm[i].
  std::vector<std::uint32_t> inboard_face_nodes, outboard_face_nodes;
  std::vector<double> face_angle_deg, face_radius_mm;

  std::vector<double> angles_deg; ///< the n_circumferential node angles, ascending in [0, 360)
  std::vector<double> radii_mm;   ///< the radial node lines of the cross-section
  std::vector<double> heights_mm; ///< the axial node lines of the cross-section (flat disc)
  double thickness = 0.0;         ///< nominal disc thickness h [m]
  std::string runout_description; ///< where the face run-out came from

  std::size_t n_nodes() const { return nodes.size(); }
  std::size_t n_cells() const { return cells.size(); }

  /// Exact volume of the trilinear hexahedron c [m^3] (2x2x2 Gauss rule: det J is of degree
  /// <= 2 in each reference coordinate).
  double cell_volume(std::size_t c) const;
  /// Minimum over the 8 corners of the scaled Jacobian det[e1 e2 e3] / (|e1||e2||e3|), with
  /// e1, e2, e3 the cell's edges leaving the corner along its local axes. 1 for a box; > 0 at
  /// every corner for a valid cell.
  double scaled_jacobian(std::size_t c) const;
  /// Inboard / outboard face run-out actually in the mesh at pair i [um], positive away from
  /// the mid-plane: -(z + h/2) and z - h/2, from the node coordinates.
  double inboard_runout_um(std::size_t i) const;
  double outboard_runout_um(std::size_t i) const;
};

} // namespace mesher
