// Mesh grading (issue 12): plates graded towards the friction faces, node circles at given
// radii of the friction ring (the pad band's edges), a non-integer refinement factor.
#include "common/face_runout.h"
#include "mesher/disc_mesh_builder.h"
#include "test_helpers.h"

#include <algorithm>
#include <cmath>
#include <set>

using mesher::DiscGeometry;

namespace {
// The axial node lines of the inboard plate (z from -h/2 up to the vanes), flat disc [m].
std::vector<double> inboard_plate_lines(const mesher::DiscMesh& m, const DiscGeometry& g) {
  std::vector<double> z;
  for (const double h : m.heights_mm)
    if (h * 1e-3 <= -0.5 * g.thickness + g.inboard_plate_thickness + 1e-12)
      z.push_back(h * 1e-3);
  std::sort(z.begin(), z.end());
  return z;
}
} // namespace

TEST(MeshGrading, PlateCellsGrowGeometricallyFromTheFrictionFaceByTheGradingRatio) {
  DiscGeometry g;
  g.n_ax_plate = 4;
  g.plate_grading = 3.0;
  const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
  const std::vector<double> z = inboard_plate_lines(m, g);
  ASSERT_EQ(z.size(), 5u);
  EXPECT_NEAR(z.front(), -0.5 * g.thickness, 1e-15);
  EXPECT_NEAR(z.back(), -0.5 * g.thickness + g.inboard_plate_thickness, 1e-15);
  const double q = std::pow(3.0, 1.0 / 3.0);
  for (std::size_t i = 1; i + 1 < z.size(); ++i)
    EXPECT_NEAR((z[i + 1] - z[i]) / (z[i] - z[i - 1]), q, 1e-12) << i;
  EXPECT_NEAR((z[4] - z[3]) / (z[1] - z[0]), 3.0, 1e-12);
  // The outboard plate mirrors it: its thinnest cell is at z = +h/2.
  std::vector<double> top;
  for (const double h : m.heights_mm)
    if (h * 1e-3 >= 0.5 * g.thickness - g.outboard_plate_thickness - 1e-12 &&
        h * 1e-3 <= 0.5 * g.thickness + 1e-12)
      top.push_back(h * 1e-3);
  std::sort(top.begin(), top.end());
  ASSERT_EQ(top.size(), 5u);
  EXPECT_NEAR((top[1] - top[0]) / (top[4] - top[3]), 3.0, 1e-12);
}

TEST(MeshGrading, RingNodeRadiiAreNodeCirclesOfBothFrictionFaces) {
  DiscGeometry g;
  g.ring_node_radii = {0.066, 0.120};
  g.n_rad_ring_inside = 6;
  g.n_rad_ring_outside = 6;
  const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
  std::set<long> radii_um;
  for (const double r : m.face_radius_mm)
    radii_um.insert(std::lround(r * 1e3));
  for (const long r : {66000L, 120000L, 95700L, 64000L, 128000L})
    EXPECT_EQ(radii_um.count(r), 1u) << r;
  // The divisions are spread over the pieces (at least one each) and still add up: 6 + 6.
  EXPECT_EQ(radii_um.size(), 6u + 6u + 1u);
  // The cells either side of 66 mm: [64, 66] is one cell, [66, 95.7] the other five.
  EXPECT_EQ(std::count_if(radii_um.begin(), radii_um.end(),
                          [](long r) { return r > 66000 && r < 95700; }),
            4);
}

TEST(MeshGrading, ANonIntegerRefinementFactorRoundsEveryDivisionCount) {
  DiscGeometry g; // 1 + 2 circumferential divisions per pitch
  g.refinement = 1.5;
  EXPECT_EQ(g.divisions(1), 2);
  EXPECT_EQ(g.divisions(2), 3);
  EXPECT_EQ(g.divisions(3), 5);
  EXPECT_EQ(g.n_circumferential(), g.n_vanes * 5);
  const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
  EXPECT_EQ(m.angles_deg.size(), std::size_t(g.n_vanes * 5));
}

TEST(MeshGrading, BadGradingOrNodeRadiusIsAnInputErrorNamingTheParameter) {
  DiscGeometry g;
  g.plate_grading = 0.5;
  mesher_test::expect_input_error([&] { g.validate(); }, {"Plate grading", "0.5"});
  g = DiscGeometry();
  g.ring_node_radii = {0.130};
  mesher_test::expect_input_error([&] { g.validate(); }, {"Ring node radii", "130 mm"});
  g.ring_node_radii = {g.effective_radius};
  mesher_test::expect_input_error([&] { g.validate(); }, {"Ring node radii", "R_e"});
}
