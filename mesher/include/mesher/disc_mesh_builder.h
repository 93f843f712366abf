#pragma once
// build_disc_mesh: the structured, conforming, all-hexahedral mesh of the parametric ventilated
// disc (paper Section 4.1, Fig. 5: five parts in one global cylindrical frame), with the face
// run-out applied (RunoutMorph).
//
// The cross-section is a tensor grid of radial node lines (bore, mounting face, hat wall inner and
// outer radius, ring inner radius, R_e, rim, with the requested divisions between them) and axial
// node lines (plate / vanes / plate / hat wall / flange); each grid cell of the section, swept
// over the circumferential divisions, is solid with one material id or void. Vane-layer cells
// are solid only in the vane sectors. Because every part shares the same node lines, the mesh is
// conforming by construction (no hanging nodes, every interior face shared by exactly two cells).
#include "common/face_runout.h"
#include "mesher/disc_geometry.h"
#include "mesher/disc_mesh.h"

namespace mesher {

/// Builds the mesh. Preconditions: geometry.validate() passes (it is called again here).
/// Postconditions: every cell hexahedral with a positive scaled Jacobian at all 8 corners (else
/// common::InputError naming the run-out source and the worst cell: the run-out is too large or
/// too wavy for this resolution); every boundary face carries one id of mesh_ids.h; friction
/// face nodes sit exactly at -h/2 - inner and h/2 + outer (no run-out: exactly at -h/2, +h/2).
DiscMesh build_disc_mesh(const DiscGeometry& geometry, const common::FaceRunout& runout);

} // namespace mesher
