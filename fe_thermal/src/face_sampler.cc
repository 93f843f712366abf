#include "fe_thermal/face_sampler.h"

#include "common/errors.h"

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping_q1.h>

#include <cmath>
#include <limits>

namespace fe_thermal {

using namespace dealii;

namespace {
// Inverse of the bilinear map of a quadrilateral in the plane (vertices in deal.II's
// lexicographic order); Newton from the centre. Returns false if it does not converge.
bool invert_bilinear(const std::array<Point<2>, 4>& v, const Point<2>& x, double& xi, double& eta) {
  xi = eta = 0.5;
  for (unsigned it = 0; it < 30; ++it) {
    const double N0 = (1 - xi) * (1 - eta), N1 = xi * (1 - eta), N2 = (1 - xi) * eta, N3 = xi * eta;
    const Point<2> f(N0 * v[0][0] + N1 * v[1][0] + N2 * v[2][0] + N3 * v[3][0] - x[0],
                     N0 * v[0][1] + N1 * v[1][1] + N2 * v[2][1] + N3 * v[3][1] - x[1]);
    Tensor<1, 2> dxi, deta;
    for (unsigned d = 0; d < 2; ++d) {
      dxi[d] = (1 - eta) * (v[1][d] - v[0][d]) + eta * (v[3][d] - v[2][d]);
      deta[d] = (1 - xi) * (v[2][d] - v[0][d]) + xi * (v[3][d] - v[1][d]);
    }
    const double det = dxi[0] * deta[1] - dxi[1] * deta[0];
    if (std::abs(det) < 1e-300)
      return false;
    const double dx = (f[0] * deta[1] - f[1] * deta[0]) / det;
    const double de = (dxi[0] * f[1] - dxi[1] * f[0]) / det;
    xi -= dx;
    eta -= de;
    // Converged at round-off: the coordinates are ~0.1 m and a fine mesh's faces ~1 mm, so the
    // reference coordinates cannot settle below ~1e-14 (a 1e-14 test stalled on
    // paper-disc-fine); 1e-11 of a face is still far below any length that matters.
    if (std::abs(dx) + std::abs(de) < 1e-11)
      return true;
  }
  return false;
}
} // namespace

FaceSampler::FaceSampler(const Triangulation<3>& tria,
                         types::boundary_id face,
                         const std::vector<PolarPoint>& points,
                         MPI_Comm comm,
                         const std::string& what)
    : comm_(comm)
    , tria_(tria)
    , z_(points.size(), 0.0) {
  struct FaceData {
    int level, index;
    unsigned face_no;
    std::array<Point<2>, 4> xy;
    std::array<double, 4> z;
    double x_min, x_max, y_min, y_max;
  };
  std::vector<FaceData> faces;
  for (const auto& cell : tria.active_cell_iterators()) {
    if (!cell->is_locally_owned())
      continue;
    for (const auto f : cell->face_indices()) {
      if (!cell->face(f)->at_boundary() || cell->face(f)->boundary_id() != face)
        continue;
      FaceData d{cell->level(), cell->index(), f, {}, {}, 1e300, -1e300, 1e300, -1e300};
      for (unsigned v = 0; v < 4; ++v) {
        const Point<3>& p = cell->face(f)->vertex(v);
        d.xy[v] = Point<2>(p[0], p[1]);
        d.z[v] = p[2];
        d.x_min = std::min(d.x_min, p[0]);
        d.x_max = std::max(d.x_max, p[0]);
        d.y_min = std::min(d.y_min, p[1]);
        d.y_max = std::max(d.y_max, p[1]);
      }
      faces.push_back(d);
    }
  }
  const unsigned int rank = Utilities::MPI::this_mpi_process(comm);
  std::vector<unsigned int> found_by(points.size(), std::numeric_limits<unsigned int>::max());
  std::vector<Located> candidates;
  std::vector<double> z_local(points.size(), 0.0);
  const MappingQ1<3> mapping;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point<2> x(points[i].radius_m * std::cos(points[i].angle_rad),
                     points[i].radius_m * std::sin(points[i].angle_rad));
    const double tol = 1e-9 * points[i].radius_m;
    for (const FaceData& d : faces) {
      if (x[0] < d.x_min - tol || x[0] > d.x_max + tol || x[1] < d.y_min - tol ||
          x[1] > d.y_max + tol)
        continue;
      double xi, eta;
      if (!invert_bilinear(d.xy, x, xi, eta) || xi < -1e-9 || xi > 1 + 1e-9 || eta < -1e-9 ||
          eta > 1 + 1e-9)
        continue;
      const double z = (1 - xi) * (1 - eta) * d.z[0] + xi * (1 - eta) * d.z[1] +
                       (1 - xi) * eta * d.z[2] + xi * eta * d.z[3];
      const typename Triangulation<3>::active_cell_iterator cell(&tria, d.level, d.index);
      Point<3> unit = mapping.transform_real_to_unit_cell(cell, Point<3>(x[0], x[1], z));
      for (unsigned k = 0; k < 3; ++k)
        unit[k] = std::min(1.0, std::max(0.0, unit[k]));
      candidates.push_back({i, d.level, d.index, unit});
      found_by[i] = rank;
      z_local[i] = z;
      break;
    }
  }
  // Lowest finding rank owns the point.
  std::vector<unsigned int> owner(points.size());
  Utilities::MPI::min(found_by, comm, owner);
  for (std::size_t i = 0; i < points.size(); ++i)
    common::require(
        owner[i] != std::numeric_limits<unsigned int>::max(),
        common::cat(what, ": the point r = ", points[i].radius_m * 1e3,
                    " mm, phi = ", points[i].angle_rad * 180 / M_PI,
                    " deg is not on the mesh face with boundary id ", int(face),
                    " (is the radius inside the friction face? a mesh of straight cells has a "
                    "polygonal rim, inside its outer radius between the nodes)"));
  for (const Located& c : candidates)
    if (owner[c.index] == rank)
      local_.push_back(c);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (owner[i] != rank)
      z_local[i] = 0.0;
  Utilities::MPI::sum(z_local, comm, z_);
}

const FaceSampler::Weights& FaceSampler::weights(const DoFHandler<3>& dofs,
                                                 unsigned int component) const {
  for (const Weights& w : weights_)
    if (w.dofs == &dofs && w.component == component && w.n_dofs == dofs.n_dofs())
      return w;
  Weights w;
  w.dofs = &dofs;
  w.component = component;
  w.n_dofs = dofs.n_dofs();
  const FiniteElement<3>& fe = dofs.get_fe();
  std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
  w.offset.push_back(0);
  for (const Located& p : local_) {
    const typename DoFHandler<3>::active_cell_iterator cell(&tria_, p.level, p.cell_index, &dofs);
    cell->get_dof_indices(indices);
    for (unsigned i = 0; i < indices.size(); ++i)
      if (fe.system_to_component_index(i).first == component) {
        w.dof.push_back(indices[i]);
        w.weight.push_back(fe.shape_value_component(i, p.unit, component));
      }
    w.offset.push_back(w.dof.size());
  }
  // Replace a stale entry of the same handler and component, if any.
  for (Weights& old : weights_)
    if (old.dofs == &dofs && old.component == component)
      return old = std::move(w);
  weights_.push_back(std::move(w));
  return weights_.back();
}

std::vector<double> FaceSampler::evaluate(const DoFHandler<3>& dofs,
                                          const TrilinosWrappers::MPI::Vector& v,
                                          unsigned int component) const {
  const Weights& w = weights(dofs, component);
  std::vector<double> local(z_.size(), 0.0), result(z_.size(), 0.0);
  for (std::size_t p = 0; p < local_.size(); ++p) {
    double value = 0.0;
    for (std::size_t k = w.offset[p]; k < w.offset[p + 1]; ++k)
      value += w.weight[k] * v(w.dof[k]);
    local[local_[p].index] = value;
  }
  Utilities::MPI::sum(local, comm_, result);
  return result;
}

} // namespace fe_thermal
