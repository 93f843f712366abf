#include "fe_thermal/vtu_piece.h"

#include "common/atomic_file.h"
#include "common/errors.h"

#include <deal.II/fe/fe.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <map>
#include <sstream>

namespace fe_thermal {

using namespace dealii;

namespace {
// deal.II numbers a hexahedron's (quadrilateral's) vertices lexicographically, VTK around the
// bottom face then the top face.
constexpr unsigned hex_to_vtk[8] = {0, 1, 3, 2, 4, 5, 7, 6};
constexpr unsigned quad_to_vtk[4] = {0, 1, 3, 2};
} // namespace

VtuPiece::VtuPiece(const Triangulation<3>& tria, Cells cells)
    : tria_(tria)
    , kind_(cells) {
  std::map<unsigned, long long> point_of_vertex;
  const auto point = [&](unsigned v) {
    const auto [it, added] = point_of_vertex.emplace(v, static_cast<long long>(vertex_.size()));
    if (added)
      vertex_.push_back(v);
    return it->second;
  };
  for (const auto& cell : tria.active_cell_iterators()) {
    if (!cell->is_locally_owned())
      continue;
    if (kind_ == Cells::volume) {
      cell_.push_back({cell->level(), cell->index(), 0});
      ids_.push_back(cell->material_id());
      for (const unsigned v : hex_to_vtk)
        connect_.push_back(point(cell->vertex_index(v)));
      continue;
    }
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary()) {
        cell_.push_back({cell->level(), cell->index(), f});
        ids_.push_back(cell->face(f)->boundary_id());
        for (const unsigned v : quad_to_vtk)
          connect_.push_back(point(cell->face(f)->vertex_index(v)));
      }
  }
}

VtuPiece::~VtuPiece() = default;

void VtuPiece::clear_fields() {
  fields_.clear();
}

const std::vector<types::global_dof_index>& VtuPiece::vertex_dofs(const DoFHandler<3>& dofs,
                                                                  unsigned component) const {
  for (const DofMap& m : dof_maps_)
    if (m.dofs == &dofs && m.component == component && m.n_dofs == dofs.n_dofs())
      return m.dof;
  const FiniteElement<3>& fe = dofs.get_fe();
  AssertThrow(component < fe.n_components() && fe.n_dofs_per_vertex() == fe.n_components(),
              ExcMessage("VtuPiece: a nodal field needs one dof per vertex and component"));
  std::map<unsigned, long long> point_of_vertex;
  for (std::size_t p = 0; p < vertex_.size(); ++p)
    point_of_vertex[vertex_[p]] = static_cast<long long>(p);
  DofMap m{&dofs, component, dofs.n_dofs(), std::vector<types::global_dof_index>(vertex_.size())};
  std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
  for (const CellRef& c : cell_) {
    const typename DoFHandler<3>::active_cell_iterator cell(&tria_, c.level, c.index, &dofs);
    cell->get_dof_indices(indices);
    for (unsigned v = 0; v < GeometryInfo<3>::vertices_per_cell; ++v) {
      const auto it = point_of_vertex.find(cell->vertex_index(v));
      if (it != point_of_vertex.end()) // a face piece holds only the face's vertices
        m.dof[it->second] = indices[fe.component_to_system_index(component, v)];
    }
  }
  dof_maps_.push_back(std::move(m));
  return dof_maps_.back().dof;
}

void VtuPiece::add_point_field(const std::string& name,
                               const DoFHandler<3>& dofs,
                               const TrilinosWrappers::MPI::Vector& v,
                               unsigned first_component,
                               unsigned n_components) {
  Field f{name, n_components, false, std::vector<float>(n_points() * n_components)};
  for (unsigned k = 0; k < n_components; ++k) {
    const auto& dof = vertex_dofs(dofs, first_component + k);
    for (std::size_t p = 0; p < dof.size(); ++p)
      f.values[p * n_components + k] = static_cast<float>(v(dof[p]));
  }
  fields_.push_back(std::move(f));
}

void VtuPiece::add_cell_field(const std::string& name, const Vector<float>& per_active_cell) {
  Field f{name, 1, true, std::vector<float>(n_cells())};
  for (std::size_t c = 0; c < cell_.size(); ++c) {
    const typename Triangulation<3>::active_cell_iterator cell(&tria_, cell_[c].level,
                                                               cell_[c].index);
    f.values[c] = per_active_cell(cell->active_cell_index());
  }
  fields_.push_back(std::move(f));
}

void VtuPiece::write(const std::filesystem::path& file, double time, unsigned cycle) const {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n_points()));
  const auto& vertices = tria_.get_vertices();
  for (std::size_t p = 0; p < vertex_.size(); ++p) {
    const Point<3>& x = vertices[vertex_[p]];
    points->SetPoint(static_cast<vtkIdType>(p), x[0], x[1], x[2]);
  }
  const unsigned per_cell = kind_ == Cells::volume ? 8 : 4;
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(n_cells() + 1));
  for (std::size_t c = 0; c <= n_cells(); ++c)
    offsets->SetValue(static_cast<vtkIdType>(c), static_cast<vtkIdType>(c * per_cell));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(connect_.size()));
  for (std::size_t k = 0; k < connect_.size(); ++k)
    connectivity->SetValue(static_cast<vtkIdType>(k), static_cast<vtkIdType>(connect_[k]));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(kind_ == Cells::volume ? VTK_HEXAHEDRON : VTK_QUAD, cells);

  vtkNew<vtkIntArray> ids;
  ids->SetName(kind_ == Cells::volume ? "material_id" : "boundary_id");
  ids->SetNumberOfValues(static_cast<vtkIdType>(ids_.size()));
  for (std::size_t c = 0; c < ids_.size(); ++c)
    ids->SetValue(static_cast<vtkIdType>(c), ids_[c]);
  grid->GetCellData()->AddArray(ids);
  for (const Field& f : fields_) {
    vtkNew<vtkFloatArray> a;
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(static_cast<int>(f.n_components));
    a->SetNumberOfTuples(static_cast<vtkIdType>(f.values.size() / f.n_components));
    std::copy(f.values.begin(), f.values.end(), a->GetPointer(0));
    if (f.on_cells)
      grid->GetCellData()->AddArray(a);
    else
      grid->GetPointData()->AddArray(a);
  }
  vtkNew<vtkDoubleArray> t;
  t->SetName("TIME");
  t->InsertNextValue(time);
  vtkNew<vtkIntArray> n;
  n->SetName("CYCLE");
  n->InsertNextValue(static_cast<int>(cycle));
  grid->GetFieldData()->AddArray(t);
  grid->GetFieldData()->AddArray(n);

  // Serialised into memory, then written through write_file_atomically, which checks that every
  // byte reached the disk (as the mesher's writers do).
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1); // the series is written often; level 9 costs 3x for ~10 %
  writer->SetHeaderTypeToUInt64();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
    throw common::InputError("writing '" + file.string() + "' through VTK failed (VTK error code " +
                             std::to_string(writer->GetErrorCode()) + ")");
  const std::string bytes = writer->GetOutputString();
  common::write_file_atomically(file, [&](std::ostream& os) { os << bytes; });
}

void VtuPiece::write_record(const std::filesystem::path& file,
                            const std::vector<std::string>& pieces) const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
       "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n"
       "  <PUnstructuredGrid GhostLevel=\"0\">\n"
       "    <PPointData>\n";
  for (const Field& f : fields_)
    if (!f.on_cells)
      x << "      <PDataArray type=\"Float32\" Name=\"" << f.name << "\" NumberOfComponents=\""
        << f.n_components << "\"/>\n";
  x << "    </PPointData>\n"
       "    <PCellData>\n"
       "      <PDataArray type=\"Int32\" Name=\""
    << (kind_ == Cells::volume ? "material_id" : "boundary_id") << "\"/>\n";
  for (const Field& f : fields_)
    if (f.on_cells)
      x << "      <PDataArray type=\"Float32\" Name=\"" << f.name << "\"/>\n";
  x << "    </PCellData>\n"
       "    <PPoints>\n"
       "      <PDataArray type=\"Float32\" NumberOfComponents=\"3\"/>\n"
       "    </PPoints>\n";
  for (const std::string& p : pieces)
    x << "    <Piece Source=\"" << p << "\"/>\n";
  x << "  </PUnstructuredGrid>\n</VTKFile>\n";
  const std::string text = x.str();
  common::write_file_atomically(file, [&](std::ostream& os) { os << text; });
}

} // namespace fe_thermal
