#pragma once
// Evaluates FE fields at points of a friction face given in disc-frame polar coordinates.
//
// Each point (r, phi) is located once, on the mesh as read (node coordinates include the cold
// LRO/DTV): the boundary faces with the requested id are projected onto the (x, y) plane, the
// face whose bilinear image contains (r cos phi, r sin phi) is found, and the point is placed on
// that face (so its z is the face's z there, run-out included). Its reference coordinates in the
// adjacent cell are stored; evaluating a field is then a short sum of shape values times dof
// values. In parallel each point is owned by the lowest rank whose cells contain it, and
// evaluate() returns the values on every rank.
//
// The weights of a point (its cell's dof indices and the shape values at its reference point)
// depend only on the DoFHandler and the component, not on the field: they are computed on the
// first evaluate() with a given (DoFHandler, component) and reused, so a later evaluation is a
// sparse dot product per point (precondition: the DoFHandler keeps its dofs meanwhile; a
// changed number of dofs rebuilds the weights).
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <vector>

namespace fe_thermal {

struct PolarPoint {
  double radius_m = 0.0;
  double angle_rad = 0.0; ///< disc-frame phi = atan2(y, x)
};

class FaceSampler {
public:
  /// InputError naming `what`, the point and the face id if a point lies off the face.
  FaceSampler(const dealii::Triangulation<3>& tria,
              dealii::types::boundary_id face,
              const std::vector<PolarPoint>& points,
              MPI_Comm comm,
              const std::string& what);

  std::size_t n_points() const { return z_.size(); }
  /// The face's z [m] at point i, as meshed (all ranks).
  double mesh_z(std::size_t i) const { return z_[i]; }
  const std::vector<double>& mesh_z() const { return z_; }
  /// Component `component` of the ghosted FE vector v (on dofs, same triangulation) at every
  /// point, on every rank.
  std::vector<double> evaluate(const dealii::DoFHandler<3>& dofs,
                               const dealii::TrilinosWrappers::MPI::Vector& v,
                               unsigned int component = 0) const;

private:
  struct Located {
    std::size_t index; // point number
    int level, cell_index;
    dealii::Point<3> unit;
  };
  /// Evaluation weights of the local points for one (DoFHandler, component):
  /// value(point p) = sum_{k in [offset[p], offset[p+1])} weight[k] v(dof[k]).
  struct Weights {
    const dealii::DoFHandler<3>* dofs = nullptr;
    unsigned int component = 0;
    dealii::types::global_dof_index n_dofs = 0;
    std::vector<std::size_t> offset;
    std::vector<dealii::types::global_dof_index> dof;
    std::vector<double> weight;
  };
  const Weights& weights(const dealii::DoFHandler<3>& dofs, unsigned int component) const;

  MPI_Comm comm_;
  const dealii::Triangulation<3>& tria_;
  std::vector<Located> local_; // points owned by this rank
  std::vector<double> z_;
  mutable std::vector<Weights> weights_;
};

} // namespace fe_thermal
