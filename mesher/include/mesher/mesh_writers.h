#pragma once
// Writers of a DiscMesh: Gmsh MSH 4.1 (for the FE stage and any FE tool), VTU (ParaView) and the
// exact face run-out table (CSV). All outputs are written atomically.
#include "common/face_runout.h"
#include "mesher/disc_mesh.h"

#include <filesystem>

namespace mesher {

/// ASCII Gmsh MSH 4.1 through the Gmsh SDK. One discrete volume entity per material and one
/// discrete surface entity per boundary id, each in a physical group whose integer tag is the
/// id (what deal.II's GridIn::read_msh reads as material / boundary id) and whose name is the
/// id's name in common/mesh_ids.h ("inboard_plate", "inboard_friction_face", ...), so a Gmsh
/// user sees the parts by name. Nodes and elements are numbered 1.. in DiscMesh order (elements:
/// hexes, then boundary quads). The Gmsh session is opened and closed inside the call (so it must
/// not be called while another Gmsh session of this process is open). Lengths in metres.
void write_msh(const DiscMesh& mesh, const std::filesystem::path& file);

/// VTK XML unstructured grid (float64 points) with cell fields material_id and
/// scaled_jacobian, point fields axial_shift_um (run-out morph), face_runout_um (run-out away
/// from the mid-plane on the friction faces, 0 elsewhere) and dtv0_um (the input DTV0 at the
/// friction-face nodes, 0 elsewhere). If boundary_file is not empty, the boundary quads are
/// written there with cell field boundary_id.
void write_vtu(const DiscMesh& mesh,
               const common::FaceRunout& runout,
               const std::filesystem::path& file,
               const std::filesystem::path& boundary_file = {});

/// The run-out actually in the mesh at every friction-face node pair, as a dtv0.csv of the
/// measured-run format (angle_deg, radius_mm, inner_um, outer_um; values from the node
/// coordinates, 12 significant digits), so it can be read back with FaceRunout::read_csv.
void write_face_runout_csv(const DiscMesh& mesh, const std::filesystem::path& file);

} // namespace mesher
