#pragma once
// The mesh report: what an engineer checks before trusting a mesh. Counts per part and per
// boundary id, volume and mass against the analytic value of the parametric geometry, element
// quality, and the DTV actually applied at R_e against the input.
#include "common/face_runout.h"
#include "mesher/disc_geometry.h"
#include "mesher/disc_mesh.h"

#include <filesystem>
#include <map>
#include <string>

namespace mesher {

struct MeshReport {
  std::size_t n_nodes = 0, n_cells = 0, n_boundary_faces = 0;
  std::map<int, std::size_t> cells_per_material, faces_per_boundary;
  std::map<int, double> volume_per_material, analytic_volume_per_material; ///< [m^3]
  std::map<int, double> min_quality_per_material; ///< min scaled Jacobian per part
  double volume = 0, analytic_volume = 0;         ///< [m^3] (analytic: flat faces)
  double mass = 0, analytic_mass = 0;             ///< [kg]
  double min_scaled_jacobian = 0, max_scaled_jacobian = 0;

  // Run-out and DTV. "applied" = from the node coordinates; "input" = the FaceRunout there.
  std::string runout_source;
  double max_face_error_um = 0; ///< max |applied - input| over all friction-face nodes, both faces
  double effective_radius_mm = 0;
  std::size_t n_angles_at_re = 0;
  double dtv_pp_input_um = 0, dtv_pp_applied_um = 0; ///< peak-to-peak at R_e, over the nodes
  double max_dtv_error_um = 0;                       ///< max |applied - input| DTV at R_e
  std::array<double, 4> dtv_order_amplitude_um{};    ///< |DTV| harmonics 1..3 at R_e (index = n)

  /// Evaluates everything on mesh. geometry and runout must be those it was built from.
  static MeshReport
  make(const DiscGeometry& geometry, const common::FaceRunout& runout, const DiscMesh& mesh);
  /// mesh_report.md (readable) and mesh_report.json (the same numbers, SI + named units).
  void write_markdown(const std::filesystem::path& file) const;
  void write_json(const std::filesystem::path& file) const;
};

} // namespace mesher
