#include "mesher/disc_mesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace mesher {

namespace {
// Reference corner (i, j, k) in {0,1}^3 of Gmsh/VTK hex node n.
constexpr std::array<std::array<int, 3>, 8> corner = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

Eigen::Vector3d point(const DiscMesh& m, std::uint32_t n) {
  return Eigen::Vector3d(m.nodes[n][0], m.nodes[n][1], m.nodes[n][2]);
}
} // namespace

double DiscMesh::cell_volume(std::size_t c) const {
  // V = int_[0,1]^3 det J(xi) dxi for the trilinear map x(xi) = sum_n x_n N_n(xi).
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  std::array<Eigen::Vector3d, 8> x;
  for (int n = 0; n < 8; ++n)
    x[n] = point(*this, cells[c][n]);
  double v = 0;
  for (double a : g)
    for (double b : g)
      for (double d : g) {
        const double xi[3] = {a, b, d};
        Eigen::Matrix3d jac = Eigen::Matrix3d::Zero();
        for (int n = 0; n < 8; ++n) {
          for (int dir = 0; dir < 3; ++dir) {
            // dN_n/dxi_dir for N_n = prod_k (corner_k ? xi_k : 1 - xi_k)
            double dn = corner[n][dir] ? 1.0 : -1.0;
            for (int k = 0; k < 3; ++k)
              if (k != dir)
                dn *= corner[n][k] ? xi[k] : 1.0 - xi[k];
            jac.col(dir) += dn * x[n];
          }
        }
        v += 0.125 * jac.determinant();
      }
  return v;
}

double DiscMesh::scaled_jacobian(std::size_t c) const {
  double q = 1.0;
  for (int n = 0; n < 8; ++n) {
    // The three neighbours of corner n along the local axes; their order (i, j, k) keeps the
    // orientation, so a right-handed cell gives a positive determinant at every corner.
    Eigen::Matrix3d e;
    for (int dir = 0; dir < 3; ++dir) {
      std::array<int, 3> nb = corner[n];
      nb[dir] = 1 - nb[dir];
      const int m = static_cast<int>(std::find(corner.begin(), corner.end(), nb) - corner.begin());
      const double sign = corner[n][dir] ? -1.0 : 1.0;
      e.col(dir) = sign * (point(*this, cells[c][m]) - point(*this, cells[c][n]));
    }
    const double norms = e.col(0).norm() * e.col(1).norm() * e.col(2).norm();
    q = std::min(q, norms > 0 ? e.determinant() / norms : -1.0);
  }
  return q;
}

double DiscMesh::inboard_runout_um(std::size_t i) const {
  return -(nodes[inboard_face_nodes[i]][2] + 0.5 * thickness) * 1e6;
}

double DiscMesh::outboard_runout_um(std::size_t i) const {
  return (nodes[outboard_face_nodes[i]][2] - 0.5 * thickness) * 1e6;
}

} // namespace mesher
