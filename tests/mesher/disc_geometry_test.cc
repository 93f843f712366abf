// The parametric geometry: validation of inconsistent dimensions, analytic and meshed volume.
#include "common/face_runout.h"
#include "mesher/disc_geometry.h"
#include "mesher/disc_mesh_builder.h"
#include "test_helpers.h"

#include <cmath>

using mesher::DiscGeometry;
using mesher_test::expect_input_error;

namespace {

double mesh_volume(const mesher::DiscMesh& m, int material = 0) {
  double v = 0;
  for (std::size_t c = 0; c < m.n_cells(); ++c)
    if (material == 0 || m.material[c] == material)
      v += m.cell_volume(c);
  return v;
}

// Independent derivation of the volume of the straight-edged mesh: a cell spanning [r1, r2] x
// [phi, phi + d] x [z1, z2] of a flat disc is a prism over the quadrilateral with corners on the
// two circles, of area (r2^2 - r1^2) sin(d) / 2 (versus (r2^2 - r1^2) d / 2 for the exact
// annular sector). So each part's mesh volume is its analytic volume times
// sum(sin d_j) / sum(d_j) over the circumferential divisions it occupies.
double discrete_volume(const DiscGeometry& g, const mesher::DiscMesh& m) {
  const auto exact = g.analytic_volume_by_material();
  const int nv = g.divisions(g.n_circ_vane), nc = g.divisions(g.n_circ_channel);
  double s_all = 0, d_all = 0, s_vane = 0, d_vane = 0;
  for (int k = 0; k < g.n_vanes; ++k)
    for (int i = 0; i < nv + nc; ++i) {
      const double d = i < nv ? g.vane_angle / nv : (g.pitch_angle() - g.vane_angle) / nc;
      s_all += std::sin(d), d_all += d;
      if (i < nv)
        s_vane += std::sin(d), d_vane += d;
    }
  (void)m;
  return (exact[1] + exact[2] + exact[3] + exact[4]) * s_all / d_all + exact[5] * s_vane / d_vane;
}

} // namespace

TEST(DiscGeometry, DefaultsDescribeThePapersDiscWithThePapersResolutionAtTheirCounts) {
  DiscGeometry g;
  EXPECT_EQ(g.n_vanes, 36);
  EXPECT_EQ(g.n_circumferential(), 108);
  EXPECT_DOUBLE_EQ(g.effective_radius, 0.0957);
  // The default refines only the friction ring radially (docs/fe_thermal.md, "Mesh convergence
  // of the default"): 8 + 8 divisions instead of the paper's 3 + 3, with node circles at the pad
  // band's edges; 16 - 6 + 16 = 26 radii.
  EXPECT_EQ(mesher::build_disc_mesh(g, common::FaceRunout()).radii_mm.size(), 26u);
  // The paper's counts (meshes/paper-disc.prm).
  g.n_rad_ring_inside = g.n_rad_ring_outside = 3;
  g.ring_node_radii.clear();
  const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
  EXPECT_EQ(m.radii_mm.size(), 16u);  // paper: 16 radii ...
  EXPECT_EQ(m.heights_mm.size(), 8u); // ... and 8 heights in the cross-section
  EXPECT_EQ(m.angles_deg.size(), 108u);
  // 3 / 3.5 / 3.5 deg divisions of each 10 deg pitch.
  EXPECT_NEAR(m.angles_deg[1] - m.angles_deg[0], 3.0, 1e-12);
  EXPECT_NEAR(m.angles_deg[2] - m.angles_deg[1], 3.5, 1e-12);
  EXPECT_NEAR(m.angles_deg[3] - m.angles_deg[2], 3.5, 1e-12);
}

TEST(DiscGeometry, MeshVolumeIsWithinHalfAPercentOfTheAnalyticVolume) {
  for (const DiscGeometry& g : {DiscGeometry(), mesher_test::coarse_geometry()}) {
    const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
    const double v = mesh_volume(m), va = g.analytic_volume();
    EXPECT_LT(std::abs(v - va) / va, 0.005);
    for (int mat = 1; mat <= 5; ++mat) {
      const double vm = mesh_volume(m, mat), vam = g.analytic_volume_by_material()[mat];
      EXPECT_LT(std::abs(vm - vam) / vam, 0.005) << "material " << mat;
    }
  }
}

TEST(DiscGeometry, MeshVolumeEqualsTheChordFormulaToRoundOff) {
  for (auto side : {mesher::HatSide::outboard, mesher::HatSide::inboard}) {
    DiscGeometry g;
    g.hat_side = side;
    const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
    EXPECT_NEAR(mesh_volume(m) / discrete_volume(g, m), 1.0, 1e-12);
  }
}

TEST(DiscGeometry, VolumeErrorConvergesAtSecondOrderInTheCircumferentialSize) {
  double err[3];
  for (int f = 1; f <= 3; ++f) {
    DiscGeometry g = mesher_test::coarse_geometry();
    g.n_circ_vane = f;
    g.n_circ_channel = f;
    const auto m = mesher::build_disc_mesh(g, common::FaceRunout());
    err[f - 1] = g.analytic_volume() - mesh_volume(m);
    EXPECT_GT(err[f - 1], 0.0); // chords lie inside the circle
  }
  // 1 - sin(d)/d ~ d^2/6: the error falls as the square of the division angle.
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.05);
  EXPECT_NEAR(err[0] / err[2], 9.0, 0.15);
}

TEST(DiscGeometry, DefaultMassIsThatOfAPassengerCarFrontDisc) {
  const DiscGeometry g;
  const double mass = g.density * g.analytic_volume();
  // 256 x 22 mm ventilated discs weigh 5-7 kg with their bolt holes and chamfers.
  EXPECT_GT(mass, 4.5);
  EXPECT_LT(mass, 7.0);
}

TEST(DiscGeometry, PlatesThickerThanTheDiscAreRejectedNamingTheParameters) {
  DiscGeometry g;
  g.inboard_plate_thickness = 0.012;
  g.outboard_plate_thickness = 0.012;
  expect_input_error([&] { g.validate(); },
                     {"Inboard plate thickness", "Disc thickness", "22 mm", "24 mm"});
}

TEST(DiscGeometry, HubLargerThanTheRingIsRejected) {
  DiscGeometry g;
  g.hat_outer_radius = 0.130;
  expect_input_error([&] { g.validate(); }, {"Hat outer radius", "130 mm"});
}

TEST(DiscGeometry, RingInnerRadiusBeyondTheRimIsRejected) {
  DiscGeometry g;
  g.ring_inner_radius = 0.140;
  expect_input_error([&] { g.validate(); }, {"Friction ring inner radius", "Outer radius"});
}

TEST(DiscGeometry, NegativeAndNonFiniteDimensionsAreRejected) {
  DiscGeometry g;
  g.hat_wall_thickness = -0.001;
  expect_input_error([&] { g.validate(); }, {"Hat wall thickness", "-1 mm"});
  DiscGeometry h;
  h.thickness = std::nan("");
  expect_input_error([&] { h.validate(); }, {"Disc thickness", "nan"});
}

TEST(DiscGeometry, VaneWiderThanItsPitchIsRejected) {
  DiscGeometry g;
  g.vane_angle = 12.0 * M_PI / 180.0;
  expect_input_error([&] { g.validate(); }, {"Vane angular width", "12 deg", "10 deg"});
}

TEST(DiscGeometry, EffectiveRadiusOutsideTheFrictionRingIsRejected) {
  DiscGeometry g;
  g.effective_radius = 0.050;
  expect_input_error([&] { g.validate(); }, {"Effective radius", "50 mm"});
}

TEST(DiscGeometry, MountingFaceMustFitInsideTheHatWall) {
  DiscGeometry g;
  g.mounting_radius = 0.058;
  expect_input_error([&] { g.validate(); }, {"Mounting face outer radius", "58 mm"});
}
