#pragma once
// One rank's piece of the thermal stage's ParaView series, written with the VTK library: the
// locally owned hexahedra of the mesh (or their boundary faces) with *shared* points, nodal
// fields at the vertices and true cell fields (material_id, boundary_id, ...), zlib-compressed
// raw binary, float32 values. deal.II 9.4's own VTU writer (DataOut) gives every cell its own
// copy of its 8 points and writes cell data as point data: 4.3x the points on the default disc,
// and ids a ParaView Threshold sees as point data.
//
// Limitation: nodal fields are the values at the mesh vertices, so a degree-2 solution is drawn
// linearly between vertices (its mid-edge values are not shown); the exact tables (dtvT.csv,
// face_maps.csv) are for numbers.
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fe_thermal {

class VtuPiece {
public:
  enum class Cells {
    volume,        ///< the locally owned active hexahedra; cell field material_id
    boundary_faces ///< the boundary faces of those cells; cell field boundary_id
  };
  VtuPiece(const dealii::Triangulation<3>& tria, Cells cells);
  ~VtuPiece();

  std::size_t n_points() const { return vertex_.size(); }
  std::size_t n_cells() const { return cell_.size(); }

  /// Removes every field added since the last write (the ids stay).
  void clear_fields();
  /// Nodal field `name`: components [first, first + n) (n = 1 or 3) of the ghosted vector v on
  /// dofs (a DoFHandler of the same triangulation) at every vertex of the piece.
  void add_point_field(const std::string& name,
                       const dealii::DoFHandler<3>& dofs,
                       const dealii::TrilinosWrappers::MPI::Vector& v,
                       unsigned first_component = 0,
                       unsigned n_components = 1);
  /// Cell field `name` from a value per active cell of the triangulation (a boundary face
  /// takes its cell's value).
  void add_cell_field(const std::string& name, const dealii::Vector<float>& per_active_cell);

  /// The piece as VTK XML (time and cycle as field data TIME and CYCLE), written atomically.
  void write(const std::filesystem::path& file, double time, unsigned cycle) const;
  /// The .pvtu record of the pieces (file names relative to the record), written atomically;
  /// its field list is this piece's (every rank adds the same fields).
  void write_record(const std::filesystem::path& file,
                    const std::vector<std::string>& pieces) const;

private:
  struct CellRef {
    int level, index;
    unsigned face; ///< face number for boundary faces
  };
  struct Field {
    std::string name;
    unsigned n_components;
    bool on_cells;
    std::vector<float> values;
  };
  const std::vector<dealii::types::global_dof_index>& vertex_dofs(const dealii::DoFHandler<3>& dofs,
                                                                  unsigned component) const;

  const dealii::Triangulation<3>& tria_;
  Cells kind_;
  std::vector<CellRef> cell_;
  std::vector<unsigned> vertex_;   ///< triangulation vertex index of each point
  std::vector<long long> connect_; ///< VTK point numbers, 8 (hex) or 4 (quad) per cell
  std::vector<int> ids_;           ///< material_id or boundary_id per cell
  std::vector<Field> fields_;
  /// vertex -> dof index per (DoFHandler, component), built on first use.
  struct DofMap {
    const dealii::DoFHandler<3>* dofs;
    unsigned component;
    dealii::types::global_dof_index n_dofs;
    std::vector<dealii::types::global_dof_index> dof;
  };
  mutable std::vector<DofMap> dof_maps_;
};

} // namespace fe_thermal
