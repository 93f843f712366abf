// The face run-out in the mesh: exact at the friction-face nodes, a 2nd-order input gives a
// 2nd-order face shape, no input gives exactly flat faces, measured profiles interpolate and
// hold as specified, and the morph leaves the hat untouched.
#include "common/csv_table.h"
#include "common/face_runout.h"
#include "common/mesh_ids.h"
#include "mesher/disc_mesh_builder.h"
#include "mesher/mesh_report.h"
#include "mesher/mesh_writers.h"
#include "test_helpers.h"

#include <cmath>
#include <complex>
#include <set>

using common::FaceRunout;
using common::parse_harmonics;
using mesher::DiscGeometry;

namespace {

const std::string example_csv = std::string(BRAKE_SOURCE_DIR) + "/meshes/dtv0-example.csv";

// Fourier amplitude of order n of the node values v at angles phi [deg] (uniform weights are
// wrong on the 3/3.5/3.5 grid, so integrate the piecewise-linear interpolant exactly).
double amplitude(const std::vector<double>& phi, const std::vector<double>& v, int n) {
  // int over [p0, p1] of a linear function times exp(-i n p), exactly.
  std::complex<double> s = 0;
  const std::complex<double> I(0, 1);
  for (std::size_t i = 0; i < phi.size(); ++i) {
    const std::size_t j = (i + 1) % phi.size();
    const double p0 = phi[i] * M_PI / 180, p1 = (j == 0 ? phi[0] + 360 : phi[j]) * M_PI / 180;
    const double a = v[i], b = v[j], L = p1 - p0;
    // f(p) = a + (b - a)(p - p0)/L; int f e^{-inp} dp by parts.
    const std::complex<double> e0 = std::exp(-I * double(n) * p0),
                               e1 = std::exp(-I * double(n) * p1);
    const std::complex<double> k = -I * double(n);
    s += (b * e1 - a * e0) / k - (b - a) / L * (e1 - e0) / (k * k);
  }
  return std::abs(s) / M_PI;
}

} // namespace

TEST(FaceRunoutInMesh, NoRunoutGivesExactlyFlatFaces) {
  const DiscGeometry g;
  const auto m = mesher::build_disc_mesh(g, FaceRunout());
  for (std::size_t i = 0; i < m.inboard_face_nodes.size(); ++i) {
    EXPECT_EQ(m.nodes[m.inboard_face_nodes[i]][2], -0.5 * g.thickness);
    EXPECT_EQ(m.nodes[m.outboard_face_nodes[i]][2], 0.5 * g.thickness);
  }
  for (double u : m.axial_shift)
    EXPECT_EQ(u, 0.0);
}

TEST(FaceRunoutInMesh, HarmonicFaceRunoutIsAppliedAtEveryFaceNodeToTheHundredthMicrometre) {
  const DiscGeometry g;
  const auto runout = FaceRunout::from_harmonics(parse_harmonics("1:30:20; 2:22.5:40", "in"),
                                                 parse_harmonics("2:22.5:40; 3:5:0", "out"));
  const auto m = mesher::build_disc_mesh(g, runout);
  // 8 + 8 ring divisions (node circles at 66 / 120 mm among them): 17 radii x 108 angles.
  ASSERT_EQ(m.inboard_face_nodes.size(), 17u * 108u);
  for (std::size_t i = 0; i < m.inboard_face_nodes.size(); ++i) {
    const double p = m.face_angle_deg[i] * M_PI / 180;
    // Independent of FaceRunout: the harmonics written out by hand.
    const double inner =
        30 * std::cos(p - 20 * M_PI / 180) + 22.5 * std::cos(2 * p - 40 * M_PI / 180);
    const double outer = 22.5 * std::cos(2 * p - 40 * M_PI / 180) + 5 * std::cos(3 * p);
    EXPECT_NEAR(m.inboard_runout_um(i), inner, 0.01);
    EXPECT_NEAR(m.outboard_runout_um(i), outer, 0.01);
    // The inboard face moves towards -z for a positive run-out.
    EXPECT_NEAR(m.nodes[m.inboard_face_nodes[i]][2], -0.5 * g.thickness - inner * 1e-6, 1e-11);
  }
  const auto report = mesher::MeshReport::make(g, runout, m);
  EXPECT_LT(report.max_face_error_um, 1e-6);
  EXPECT_LT(report.max_dtv_error_um, 0.01);
}

TEST(FaceRunoutInMesh, SecondOrderDtvInputGivesASecondOrderFaceShape) {
  const DiscGeometry g;
  const auto runout = FaceRunout::from_dtv_harmonics(parse_harmonics("2:45:30", "dtv"));
  const auto m = mesher::build_disc_mesh(g, runout);
  std::vector<double> phi, thick, inner;
  for (std::size_t i = 0; i < m.inboard_face_nodes.size(); ++i)
    if (std::abs(m.face_radius_mm[i] - 95.7) < 1e-9) {
      phi.push_back(m.face_angle_deg[i]);
      thick.push_back(m.inboard_runout_um(i) + m.outboard_runout_um(i));
      inner.push_back(m.inboard_runout_um(i));
    }
  ASSERT_EQ(phi.size(), 108u);
  // Of the interpolant of the node values: order 2 at 45 um within the interpolation error
  // (1 - sinc^2 of half a division ~ 1e-3), orders 1, 3, 4 absent to round-off.
  EXPECT_NEAR(amplitude(phi, thick, 2), 45.0, 0.1);
  EXPECT_NEAR(amplitude(phi, inner, 2), 22.5, 0.05);
  for (int n : {1, 3, 4})
    EXPECT_LT(amplitude(phi, thick, n), 1e-3) << "order " << n;
  const auto report = mesher::MeshReport::make(g, runout, m);
  EXPECT_NEAR(report.dtv_order_amplitude_um[2], 45.0, 0.1);
  EXPECT_NEAR(report.dtv_pp_applied_um, report.dtv_pp_input_um, 0.01);
  EXPECT_NEAR(report.dtv_pp_input_um, 90.0, 0.2); // the 108-point grid nearly hits the peaks
}

TEST(FaceRunoutInMesh, MeasuredProfileMatchesTheFileAtCoincidentNodesAndIsHeldOutside) {
  const DiscGeometry g;
  const auto runout = FaceRunout::read_csv(example_csv);
  const auto m = mesher::build_disc_mesh(g, runout);
  // Raw file values, read without FaceRunout.
  const auto t = common::read_csv(example_csv);
  auto file_value = [&](double a, double r, const std::string& col) {
    for (std::size_t i = 0; i < t.n_rows(); ++i)
      if (std::abs(t.rows[i][0] - a) < 1e-9 && std::abs(t.rows[i][1] - r) < 1e-9)
        return t.rows[i][t.column(col)];
    ADD_FAILURE() << "no row at " << a << " deg, " << r << " mm";
    return 0.0;
  };
  std::size_t n_checked = 0;
  for (std::size_t i = 0; i < m.inboard_face_nodes.size(); ++i) {
    const double a = m.face_angle_deg[i], r = m.face_radius_mm[i];
    if (std::abs(a / 10 - std::round(a / 10)) > 1e-9)
      continue; // node angles 0, 10, 20, ... are file angles
    const double a_file = std::round(a);
    // At R_e the file has a ring; beyond the outermost (115 mm) and inside the innermost
    // (80 mm) measured radius the value is held.
    double r_file = -1;
    if (std::abs(r - 95.7) < 1e-9)
      r_file = 95.7;
    else if (r >= 115.0)
      r_file = 115.0;
    else if (r <= 80.0)
      r_file = 80.0;
    if (r_file < 0)
      continue;
    EXPECT_NEAR(m.inboard_runout_um(i), file_value(a_file, r_file, "inner_um"), 0.01);
    EXPECT_NEAR(m.outboard_runout_um(i), file_value(a_file, r_file, "outer_um"), 0.01);
    ++n_checked;
  }
  EXPECT_GT(n_checked, 100u);
  const auto report = mesher::MeshReport::make(g, runout, m);
  EXPECT_LT(report.max_face_error_um, 0.01);
  EXPECT_LT(report.max_dtv_error_um, 0.01);
  // The example is 2nd-order dominant, ~90 um peak-to-peak (noise and orders 1, 3 on top).
  EXPECT_NEAR(report.dtv_order_amplitude_um[2], 45.0, 1.0);
  EXPECT_NEAR(report.dtv_order_amplitude_um[1], 4.0, 1.0);
  EXPECT_NEAR(report.dtv_order_amplitude_um[3], 3.0, 1.0);
}

TEST(FaceRunoutInMesh, MorphBlendsLinearlyThroughTheRingAndLeavesTheHatUntouched) {
  const DiscGeometry g;
  const auto runout = FaceRunout::read_csv(example_csv);
  const auto m = mesher::build_disc_mesh(g, runout);
  std::set<std::uint32_t> hat_nodes;
  for (std::size_t c = 0; c < m.n_cells(); ++c)
    if (m.material[c] == mesh_ids::hat)
      hat_nodes.insert(m.cells[c].begin(), m.cells[c].end());
  for (auto n : hat_nodes)
    EXPECT_EQ(m.axial_shift[n], 0.0);
  for (const auto& q : m.boundary) {
    if (q.id != mesh_ids::mounting_face)
      continue;
    for (auto n : q.nodes)
      EXPECT_EQ(m.nodes[n][2], 0.5 * g.thickness + g.hat_height - g.flange_thickness);
  }
  // In the ring the shift is linear in z between the two face shifts.
  const double h = g.thickness;
  for (std::size_t n = 0; n < m.n_nodes(); ++n) {
    const double r = std::hypot(m.nodes[n][0], m.nodes[n][1]);
    const double z0 = m.nodes[n][2] - m.axial_shift[n];
    if (r < g.ring_inner_radius - 1e-12 || z0 < -h / 2 || z0 > h / 2)
      continue;
    const double phi = common::wrap_degrees(std::atan2(m.nodes[n][1], m.nodes[n][0]) * 180 / M_PI);
    const double u_in = -runout.inner_um(phi, r * 1e3) * 1e-6;
    const double u_out = runout.outer_um(phi, r * 1e3) * 1e-6;
    EXPECT_NEAR(m.axial_shift[n], u_in + (u_out - u_in) * (z0 + h / 2) / h, 1e-12);
  }
}

TEST(FaceRunoutInMesh, ExactFaceTableReadsBackAsTheSameRunout) {
  const DiscGeometry g = mesher_test::coarse_geometry();
  const auto runout = FaceRunout::read_csv(example_csv);
  const auto m = mesher::build_disc_mesh(g, runout);
  const auto dir = mesher_test::tmp_dir("face_table");
  mesher::write_face_runout_csv(m, dir / "face_runout.csv");
  const auto back = FaceRunout::read_csv(dir / "face_runout.csv");
  for (std::size_t i = 0; i < m.inboard_face_nodes.size(); ++i) {
    EXPECT_NEAR(back.inner_um(m.face_angle_deg[i], m.face_radius_mm[i]), m.inboard_runout_um(i),
                1e-8);
    EXPECT_NEAR(back.outer_um(m.face_angle_deg[i], m.face_radius_mm[i]), m.outboard_runout_um(i),
                1e-8);
  }
}

TEST(FaceRunoutInMesh, RunoutThatClosesTheDiscIsRejectedNamingTheSource) {
  DiscGeometry g; // 8 mm disc; both faces sink 4.5 mm at phi = 180 deg: negative thickness
  g.thickness = 0.008;
  g.inboard_plate_thickness = g.outboard_plate_thickness = 0.002;
  const auto runout = FaceRunout::from_harmonics(parse_harmonics("1:4500:0", "in"),
                                                 parse_harmonics("1:4500:0", "out"));
  mesher_test::expect_input_error([&] { mesher::build_disc_mesh(g, runout); },
                                  {"harmonics", "inverts the mesh", "scaled Jacobian"});
}
