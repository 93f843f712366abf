#include "mesher/mesh_writers.h"

#include "common/atomic_file.h"
#include "common/csv_table.h"
#include "common/errors.h"
#include "common/mesh_ids.h"
#include "common/msh_precheck.h"

#include <gmsh.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <map>
#include <set>

namespace mesher {

namespace {
// The name of a material / boundary id in mesh_ids (the physical group's name in Gmsh).
template <std::size_t n>
std::string group_name(const std::array<mesh_ids::Named, n>& table, int id, const char* what) {
  for (const auto& entry : table)
    if (entry.id == id)
      return std::string(entry.name);
  throw common::InputError(
      common::cat("write_msh: ", what, " id ", id, " is not one of common/mesh_ids.h"));
}

// Ends the Gmsh session on every path out of write_msh (Gmsh errors are not std::exception).
struct GmshSession {
  GmshSession() {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~GmshSession() {
    try {
      gmsh::finalize();
    } catch (...) {
    }
  }
};
} // namespace

void write_msh(const DiscMesh& mesh, const std::filesystem::path& file) {
  common::AtomicPath out(file);
  try {
    GmshSession session;
    gmsh::model::add("ventilated_disc");
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::option::setNumber("Mesh.SaveAll", 0);

    // Cells grouped by material, faces by boundary id.
    std::map<int, std::vector<std::size_t>> hex_tags, hex_nodes, quad_tags, quad_nodes;
    for (std::size_t c = 0; c < mesh.n_cells(); ++c) {
      const int m = mesh.material[c];
      hex_tags[m].push_back(c + 1);
      for (auto n : mesh.cells[c])
        hex_nodes[m].push_back(n + 1);
    }
    for (std::size_t f = 0; f < mesh.boundary.size(); ++f) {
      const int b = mesh.boundary[f].id;
      quad_tags[b].push_back(mesh.n_cells() + f + 1);
      for (auto n : mesh.boundary[f].nodes)
        quad_nodes[b].push_back(n + 1);
    }
    for (const auto& [m, tags] : hex_tags)
      gmsh::model::addDiscreteEntity(3, m);
    for (const auto& [b, tags] : quad_tags)
      gmsh::model::addDiscreteEntity(2, b);

    // All nodes are classified on the first volume entity (which is in a physical group, so
    // Gmsh saves them); MSH 4.1 lets elements of any entity refer to them.
    std::vector<std::size_t> node_tags(mesh.n_nodes());
    std::vector<double> coords;
    coords.reserve(3 * mesh.n_nodes());
    for (std::size_t n = 0; n < mesh.n_nodes(); ++n) {
      node_tags[n] = n + 1;
      coords.insert(coords.end(), mesh.nodes[n].begin(), mesh.nodes[n].end());
    }
    gmsh::model::mesh::addNodes(3, hex_tags.begin()->first, node_tags, coords);
    for (const auto& [m, tags] : hex_tags) {
      gmsh::model::mesh::addElementsByType(m, 5, tags, hex_nodes[m]);
      gmsh::model::addPhysicalGroup(3, {m}, m);
      gmsh::model::setPhysicalName(3, m, group_name(mesh_ids::materials, m, "material"));
    }
    for (const auto& [b, tags] : quad_tags) {
      gmsh::model::mesh::addElementsByType(b, 3, tags, quad_nodes[b]);
      gmsh::model::addPhysicalGroup(2, {b}, b);
      gmsh::model::setPhysicalName(2, b, group_name(mesh_ids::boundaries, b, "boundary"));
    }
    gmsh::write(out.temporary().string());
  } catch (const common::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw common::InputError("writing '" + file.string() + "' through Gmsh failed: " + e.what());
  } catch (...) {
    throw common::InputError("writing '" + file.string() +
                             "' through Gmsh failed (Gmsh error; is the folder writable?)");
  }
  // Gmsh does not report a short write (full disk): read the file back through the structural
  // check the thermal stage applies, which notices any truncation.
  try {
    (void)common::check_msh_structure(out.temporary());
  } catch (const common::InputError& e) {
    throw common::InputError(
        "writing '" + file.string() +
        "' failed: the file Gmsh wrote is incomplete (disk full?): " + e.what());
  }
  out.commit();
}

void write_vtu(const DiscMesh& mesh,
               const common::FaceRunout& runout,
               const std::filesystem::path& file,
               const std::filesystem::path& boundary_file) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.n_nodes()));
  for (std::size_t n = 0; n < mesh.n_nodes(); ++n)
    points->SetPoint(static_cast<vtkIdType>(n), mesh.nodes[n].data());

  auto point_array = [&](const char* name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(static_cast<vtkIdType>(mesh.n_nodes()));
    a->Fill(0.0);
    return a;
  };
  auto shift = point_array("axial_shift_um");
  auto face = point_array("face_runout_um");
  auto dtv = point_array("dtv0_um");
  for (std::size_t n = 0; n < mesh.n_nodes(); ++n)
    shift->SetValue(static_cast<vtkIdType>(n), mesh.axial_shift[n] * 1e6);
  for (std::size_t i = 0; i < mesh.inboard_face_nodes.size(); ++i) {
    const auto a = static_cast<vtkIdType>(mesh.inboard_face_nodes[i]);
    const auto b = static_cast<vtkIdType>(mesh.outboard_face_nodes[i]);
    face->SetValue(a, mesh.inboard_runout_um(i));
    face->SetValue(b, mesh.outboard_runout_um(i));
    const double d = runout.dtv_um(mesh.face_angle_deg[i], mesh.face_radius_mm[i]);
    dtv->SetValue(a, d);
    dtv->SetValue(b, d);
  }

  // VTK serialises into memory; the bytes then go through write_file_atomically, which checks
  // that every one of them reached the disk (VTK's own file output does not notice a full disk
  // reliably: a truncated disc.vtu was renamed into place, an empty disc_boundary.vtu left).
  auto write = [&](vtkUnstructuredGrid* grid, const std::filesystem::path& path) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->WriteToOutputStringOn();
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
      throw common::InputError("writing '" + path.string() +
                               "' through VTK failed (VTK error code " +
                               std::to_string(writer->GetErrorCode()) + ")");
    const std::string bytes = writer->GetOutputString();
    common::write_file_atomically(path, [&](std::ostream& os) { os << bytes; });
  };

  {
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->Allocate(static_cast<vtkIdType>(mesh.n_cells()));
    vtkNew<vtkIntArray> mat;
    mat->SetName("material_id");
    vtkNew<vtkDoubleArray> quality;
    quality->SetName("scaled_jacobian");
    for (std::size_t c = 0; c < mesh.n_cells(); ++c) {
      vtkIdType ids[8];
      for (int k = 0; k < 8; ++k)
        ids[k] = mesh.cells[c][k];
      grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
      mat->InsertNextValue(mesh.material[c]);
      quality->InsertNextValue(mesh.scaled_jacobian(c));
    }
    grid->GetCellData()->AddArray(mat);
    grid->GetCellData()->AddArray(quality);
    grid->GetPointData()->AddArray(shift);
    grid->GetPointData()->AddArray(face);
    grid->GetPointData()->AddArray(dtv);
    write(grid, file);
  }
  if (!boundary_file.empty()) {
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->Allocate(static_cast<vtkIdType>(mesh.boundary.size()));
    vtkNew<vtkIntArray> bid;
    bid->SetName("boundary_id");
    for (const auto& q : mesh.boundary) {
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k)
        ids[k] = q.nodes[k];
      grid->InsertNextCell(VTK_QUAD, 4, ids);
      bid->InsertNextValue(q.id);
    }
    grid->GetCellData()->AddArray(bid);
    write(grid, boundary_file);
  }
}

void write_face_runout_csv(const DiscMesh& mesh, const std::filesystem::path& file) {
  std::vector<std::vector<double>> rows;
  rows.reserve(mesh.inboard_face_nodes.size());
  for (std::size_t i = 0; i < mesh.inboard_face_nodes.size(); ++i)
    rows.push_back({mesh.face_angle_deg[i], mesh.face_radius_mm[i], mesh.inboard_runout_um(i),
                    mesh.outboard_runout_um(i)});
  common::write_csv(
      file, {"angle_deg", "radius_mm", "inner_um", "outer_um"}, rows,
      common::CsvMetadata(
          {"face run-out actually applied to the mesh (from the friction-face node coordinates)",
           "values: axial position of each face, positive away from the mid-plane [um]",
           "nominal disc thickness = " + common::cat(mesh.thickness * 1e3) + " mm",
           "source: " + mesh.runout_description},
          {{"nominal_thickness_mm", mesh.thickness * 1e3}, {"source", mesh.runout_description}}),
      12);
}

} // namespace mesher
