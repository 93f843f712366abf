// The structured hex mesh: validity for default and extreme legal parameters, conformity,
// outward boundary faces, and one id from mesh_ids.h on every boundary face.
#include "common/face_runout.h"
#include "common/mesh_ids.h"
#include "mesher/disc_mesh_builder.h"
#include "test_helpers.h"

#include <Eigen/Dense>

#include <algorithm>
#include <map>
#include <set>

using mesher::DiscGeometry;

namespace {

struct Case {
  std::string name;
  DiscGeometry geometry;
  common::FaceRunout runout;
};

std::vector<Case> sweep() {
  using common::FaceRunout;
  using common::parse_harmonics;
  std::vector<Case> cases;
  cases.push_back({"default", DiscGeometry(), FaceRunout()});
  {
    DiscGeometry g;
    g.n_vanes = 3;
    g.vane_angle = 20.0 * M_PI / 180;
    cases.push_back(
        {"three vanes", g, FaceRunout::from_dtv_harmonics(parse_harmonics("2:150:0", "t"))});
  }
  {
    DiscGeometry g;
    g.n_vanes = 120;
    g.vane_angle = 1.2 * M_PI / 180;
    cases.push_back(
        {"120 vanes", g, FaceRunout::from_dtv_harmonics(parse_harmonics("2:150:0", "t"))});
  }
  {
    DiscGeometry g; // thin plates, the vent takes the rest
    g.inboard_plate_thickness = g.outboard_plate_thickness = 0.001;
    cases.push_back({"thin plates, 300 um DTV", g,
                     FaceRunout::from_dtv_harmonics(parse_harmonics("2:150:30; 1:20:0", "t"))});
  }
  {
    DiscGeometry g; // thin disc, plates nearly fill it
    g.thickness = 0.008;
    g.inboard_plate_thickness = g.outboard_plate_thickness = 0.0039;
    cases.push_back({"8 mm disc, 300 um run-out per face", g,
                     FaceRunout::from_harmonics(parse_harmonics("1:300:0; 3:20:0", "i"),
                                                parse_harmonics("2:300:90", "o"))});
  }
  {
    DiscGeometry g;
    g.hat_side = mesher::HatSide::inboard;
    cases.push_back(
        {"inboard hat", g, FaceRunout::from_dtv_harmonics(parse_harmonics("2:150:0", "t"))});
  }
  {
    DiscGeometry g = mesher_test::coarse_geometry();
    g.refinement = 2;
    cases.push_back({"refined, short-waved 300 um", g,
                     FaceRunout::from_dtv_harmonics(parse_harmonics("12:150:0", "t"))});
  }
  cases.push_back(
      {"measured example", DiscGeometry(),
       FaceRunout::read_csv(std::string(BRAKE_SOURCE_DIR) + "/meshes/dtv0-example.csv")});
  return cases;
}

Eigen::Vector3d at(const mesher::DiscMesh& m, std::uint32_t n) {
  return Eigen::Vector3d(m.nodes[n][0], m.nodes[n][1], m.nodes[n][2]);
}

} // namespace

TEST(DiscMesh, EveryCellIsAHexahedronWithPositiveJacobianAtEveryNodeOverTheSweep) {
  for (const auto& c : sweep()) {
    SCOPED_TRACE(c.name);
    const auto m = mesher::build_disc_mesh(c.geometry, c.runout);
    ASSERT_GT(m.n_cells(), 0u);
    double worst = 1;
    for (std::size_t k = 0; k < m.n_cells(); ++k) {
      std::set<std::uint32_t> distinct(m.cells[k].begin(), m.cells[k].end());
      ASSERT_EQ(distinct.size(), 8u) << "cell " << k << " is degenerate";
      worst = std::min(worst, m.scaled_jacobian(k));
      ASSERT_GT(m.cell_volume(k), 0.0);
    }
    EXPECT_GT(worst, 0.2);
  }
}

TEST(DiscMesh, IsConformingAndEveryBoundaryFaceHasExactlyOneKnownId) {
  // Faces of all cells, keyed by their sorted node ids: an interior face appears twice, a
  // boundary face once, and the boundary faces are exactly the mesh's boundary quads.
  static const int faces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                  {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  std::set<std::uint8_t> known;
  for (const auto& b : mesh_ids::boundaries)
    known.insert(b.id);
  for (const auto& c : sweep()) {
    SCOPED_TRACE(c.name);
    const auto m = mesher::build_disc_mesh(c.geometry, c.runout);
    std::map<std::array<std::uint32_t, 4>, int> count;
    for (const auto& hex : m.cells)
      for (const auto& f : faces) {
        std::array<std::uint32_t, 4> k = {{hex[f[0]], hex[f[1]], hex[f[2]], hex[f[3]]}};
        std::sort(k.begin(), k.end());
        ++count[k];
      }
    std::size_t n_once = 0;
    for (const auto& [k, n] : count) {
      ASSERT_LE(n, 2) << "a face shared by more than two cells";
      n_once += (n == 1);
    }
    EXPECT_EQ(n_once, m.boundary.size());
    std::set<std::array<std::uint32_t, 4>> seen;
    for (const auto& q : m.boundary) {
      std::array<std::uint32_t, 4> k = q.nodes;
      std::sort(k.begin(), k.end());
      ASSERT_EQ(count[k], 1) << "boundary quad is an interior face";
      ASSERT_TRUE(seen.insert(k).second) << "boundary quad listed twice";
      ASSERT_TRUE(known.count(q.id)) << "unknown boundary id " << int(q.id);
      // Outward: the quad's normal (right-hand rule) points away from its cell's centre.
      Eigen::Vector3d centre = Eigen::Vector3d::Zero(), fc = Eigen::Vector3d::Zero();
      for (auto n : m.cells[q.cell])
        centre += at(m, n) / 8.0;
      for (auto n : q.nodes)
        fc += at(m, n) / 4.0;
      const Eigen::Vector3d normal =
          (at(m, q.nodes[2]) - at(m, q.nodes[0])).cross(at(m, q.nodes[3]) - at(m, q.nodes[1]));
      ASSERT_GT(normal.dot(fc - centre), 0.0) << "boundary quad with id " << int(q.id);
    }
    for (auto mat : m.material)
      ASSERT_TRUE(mat >= 1 && mat <= 5);
  }
}

TEST(DiscMesh, BoundaryFaceCountsPerIdMatchTheStructuredLayout) {
  for (auto side : {mesher::HatSide::outboard, mesher::HatSide::inboard}) {
    DiscGeometry g;
    g.hat_side = side;
    const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
    std::map<int, std::size_t> n;
    for (const auto& q : m.boundary)
      ++n[q.id];
    const std::size_t n_c = g.n_circumferential();
    const std::size_t n_ring = g.divisions(g.n_rad_ring_inside) + g.divisions(g.n_rad_ring_outside);
    const std::size_t n_vane_div = g.n_vanes * g.divisions(g.n_circ_vane);
    const std::size_t n_chan_div = g.n_vanes * g.divisions(g.n_circ_channel);
    const std::size_t plate_z = g.divisions(g.n_ax_plate), vane_z = g.divisions(g.n_ax_vane);
    EXPECT_EQ(n[mesh_ids::inboard_friction_face], n_ring * n_c);
    EXPECT_EQ(n[mesh_ids::outboard_friction_face], n_ring * n_c);
    EXPECT_EQ(n[mesh_ids::outer_rim], 2 * plate_z * n_c + vane_z * n_vane_div);
    // Inner edges: the plate away from the hat (the other joins the neck) and the vane ends.
    EXPECT_EQ(n[mesh_ids::plate_inner_edges], plate_z * n_c + vane_z * n_vane_div);
    // Vent walls: both plates over the channels, and two sides per vane.
    EXPECT_EQ(n[mesh_ids::vent_channel_walls],
              2 * n_ring * n_chan_div + 2 * g.n_vanes * n_ring * vane_z);
    EXPECT_EQ(n[mesh_ids::mounting_face], g.divisions(g.n_rad_mounting) * n_c);
    EXPECT_GT(n[mesh_ids::hat_neck_surfaces], 0u);
    EXPECT_EQ(n.size(), 7u);
  }
}

TEST(DiscMesh, FrictionFacesLieOnTheRequestedSideAndTheMountingFaceFacesTheRing) {
  for (auto side : {mesher::HatSide::outboard, mesher::HatSide::inboard}) {
    DiscGeometry g;
    g.hat_side = side;
    const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
    const double s = side == mesher::HatSide::outboard ? 1.0 : -1.0;
    for (const auto& q : m.boundary) {
      Eigen::Vector3d fc = Eigen::Vector3d::Zero();
      for (auto n : q.nodes)
        fc += at(m, n) / 4.0;
      const Eigen::Vector3d normal =
          (at(m, q.nodes[2]) - at(m, q.nodes[0])).cross(at(m, q.nodes[3]) - at(m, q.nodes[1]));
      if (q.id == mesh_ids::inboard_friction_face) {
        EXPECT_DOUBLE_EQ(fc.z(), -0.5 * g.thickness);
        EXPECT_LT(normal.z(), 0);
      } else if (q.id == mesh_ids::outboard_friction_face) {
        EXPECT_DOUBLE_EQ(fc.z(), 0.5 * g.thickness);
        EXPECT_GT(normal.z(), 0);
      } else if (q.id == mesh_ids::mounting_face) {
        // The flange face towards the ring, at hat height minus flange thickness on the hat side.
        EXPECT_NEAR(fc.z(), s * (0.5 * g.thickness + g.hat_height - g.flange_thickness), 1e-15);
        EXPECT_LT(s * normal.z(), 0);
        EXPECT_LE(std::hypot(fc.x(), fc.y()), g.mounting_radius);
      }
    }
  }
}
