// The pad swept around a friction face: bilinear periodic evaluation, exact integration,
// conservation of the clamp force, uniform mode, and the NOTES §3 estimate of the
// pad-resolved pressure variation for the paper's 90 um 2nd-order DTV0.
#include "../support/harmonic.h"
#include "fe_thermal/material_properties.h"
#include "fe_thermal/pad_contact_model.h"
#include "fe_thermal/swept_pad_load.h"

#include "common/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace fe_thermal;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double clamp_force = 45e5 * 1.96e-3;

PadContactModel default_pad() {
  return PadContactModel(PadContactModel::Options{}, MaterialProperties::paper_table2().lining);
}

/// The mesh's 108 angles: 36 vent pitches of 3 + 3.5 + 3.5 degrees.
PolarGrid mesh_like_grid(double ri, double ro, std::size_t n_r) {
  PolarGrid g = PolarGrid::uniform(ri, ro, n_r, 3);
  g.angles_rad.clear();
  for (int v = 0; v < 36; ++v)
    for (double off : {0.0, 3.0, 6.5})
      g.angles_rad.push_back((10.0 * v + off) * pi / 180.0);
  return g;
}

using test_support::harmonic;
} // namespace

TEST(PolarField, BilinearEvaluationIsExactForFunctionsLinearInRadiusAndPiecewiseLinearInAngle) {
  const PolarGrid g = mesh_like_grid(0.06, 0.12, 5);
  const PolarField f = PolarField::sample(
      g, [](double r, double phi) { return (2.0 + 30.0 * r) * (1.0 + std::cos(phi)); });
  // At nodes: the sampled values.
  EXPECT_DOUBLE_EQ(f(0.075, g.angles_rad[7]),
                   (2.0 + 30.0 * 0.075) * (1.0 + std::cos(g.angles_rad[7])));
  // Between radii at a node angle: exactly linear in r.
  const double phi = g.angles_rad[20];
  EXPECT_NEAR(f(0.08, phi), (2.0 + 30.0 * 0.08) * (1.0 + std::cos(phi)), 1e-12);
  // Between angles: the chord of the node values; across 360 -> 0 periodically, also for
  // angles given outside [0, 2 pi).
  const double a = g.angles_rad.back(), b = g.angles_rad.front() + 2.0 * pi;
  const double mid = 0.5 * (a + b);
  const double expected = 0.5 * (f(0.09, a) + f(0.09, b));
  EXPECT_NEAR(f(0.09, mid), expected, 1e-12);
  EXPECT_NEAR(f(0.09, mid - 2.0 * pi), expected, 1e-12);
  EXPECT_NEAR(f(0.09, mid + 6.0 * pi), expected, 1e-12);
  // Outside the grid's radii the face is unloaded.
  EXPECT_EQ(f(0.05, 0.3), 0.0);
  EXPECT_EQ(f(0.13, 0.3), 0.0);
}

TEST(PolarField, IntegralIsExactForTheBilinearInterpolant) {
  // f = alpha + beta r, constant in angle: int f r dr dphi = 2 pi [alpha r^2/2 + beta r^3/3].
  const PolarGrid g = mesh_like_grid(0.066, 0.12, 4);
  const PolarField f = PolarField::sample(g, [](double r, double) { return 3.0 + 50.0 * r; });
  const auto prim = [](double r) { return 3.0 * r * r / 2.0 + 50.0 * r * r * r / 3.0; };
  EXPECT_NEAR(f.integral(), 2.0 * pi * (prim(0.12) - prim(0.066)), 1e-14);
  // A piecewise-linear angular hat on one node: its integral is (dphi_left + dphi_right)/2
  // times the radial integral of r.
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(g.n_radii(), g.n_angles());
  v.col(0).setOnes();
  const PolarField hat(g, v);
  const double gaps =
      (g.angles_rad[1] - g.angles_rad[0]) + (g.angles_rad[0] + 2.0 * pi - g.angles_rad.back());
  EXPECT_NEAR(hat.integral(), 0.5 * gaps * 0.5 * (0.12 * 0.12 - 0.066 * 0.066), 1e-15);
}

TEST(SweptPadLoad, UniformModeSpreadsTheClampForceOverTheSweptAnnulus) {
  const PadContactModel pad = default_pad();
  const PolarField p = SweptPadLoad::uniform(pad, clamp_force);
  EXPECT_NEAR(p.integral(), clamp_force, 1e-10 * clamp_force);
  // Level = F / A_pad * A_pad / A_swept.
  EXPECT_NEAR(p(0.0957, 1.0), clamp_force / pad.area() * pad.swept_area_fraction(),
              1e-9 * clamp_force / pad.area());
  EXPECT_EQ(p(0.05, 1.0), 0.0);
}

TEST(SweptPadLoad, FlatDiscGivesTheUniformModePressureAndConservesTheClampForce) {
  const PadContactModel pad = default_pad();
  const PolarGrid g = PolarGrid::uniform(0.066, 0.120, 10, 360);
  const PolarField flat(g, Eigen::MatrixXd::Zero(10, 360));
  const SweptPadLoad sweep(pad, SweptPadLoad::Options{});
  const SweptPadLoad::Result res = sweep.compute(flat, clamp_force);
  EXPECT_NEAR(res.mean_pressure.integral(), clamp_force, 1e-10 * clamp_force);
  const double level = clamp_force / (pi * (0.12 * 0.12 - 0.066 * 0.066));
  for (double phi = 0.0; phi < 2.0 * pi; phi += 0.37)
    EXPECT_NEAR(res.mean_pressure(0.09, phi), level, 1e-9 * level);
  EXPECT_DOUBLE_EQ(res.min_contact_fraction, 1.0);
  // Pad-edge coverage is integrated exactly over each position's arc: nothing to correct.
  EXPECT_NEAR(res.force_correction, 1.0, 1e-12);
}

TEST(SweptPadLoad, UncorrectedAverageCarriesTheClampForceOnCoarseAndFineGrids) {
  // int pbar dA = F holds for the exact average; the discrete one differs by the stations'
  // quadrature of the equilibrium vs. the grid's bilinear integral of the pointwise pressure.
  // A face varying in radius and angle, on the mesh's non-uniform 108 angles and on 720.
  const PadContactModel pad = default_pad();
  const auto wave = [](double r, double phi) {
    return 20e-6 * std::cos(2.0 * phi) * (1.0 + 8.0 * (r - 0.093)) + 5e-6 * std::sin(7.0 * phi);
  };
  for (const PolarGrid& g :
       {mesh_like_grid(0.066, 0.120, 7), PolarGrid::uniform(0.066, 0.120, 13, 720)}) {
    SweptPadLoad::Options o;
    o.conserve_force = false;
    const SweptPadLoad::Result res =
        SweptPadLoad(pad, o).compute(PolarField::sample(g, wave), clamp_force);
    EXPECT_NEAR(res.mean_pressure.integral(), clamp_force, 2e-3 * clamp_force)
        << g.n_angles() << " angles";
    EXPECT_EQ(res.force_correction, 1.0);
  }
}

TEST(SweptPadLoad, EachInstantaneousPressureFieldCarriesTheClampForce) {
  const PadContactModel pad = default_pad();
  const PolarGrid g = PolarGrid::uniform(0.066, 0.120, 10, 108);
  const PolarField face =
      PolarField::sample(g, [](double r, double phi) { return 30e-6 * std::cos(2.0 * phi + r); });
  const SweptPadLoad sweep(pad, SweptPadLoad::Options{});
  const double a = 0.7;
  const PadContactSolution sol = sweep.solve_at(face, clamp_force, a);
  // Integrate the disc-frame field with a fine midpoint rule.
  const int n_r = 200, n_phi = 4000;
  double sum = 0.0;
  for (int i = 0; i < n_r; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const double r = 0.066 + (i + 0.5) * 0.054 / n_r, phi = (j + 0.5) * 2.0 * pi / n_phi;
      sum += sweep.instantaneous_pressure(face, sol, a, r, phi) * r * (0.054 / n_r) *
             (2.0 * pi / n_phi);
    }
  // Quadrature error of the pad edges (~1e-3) plus the stations' (~ few 1e-3).
  EXPECT_NEAR(sum, clamp_force, 0.01 * clamp_force);
  // Off the pad: zero.
  EXPECT_EQ(sweep.instantaneous_pressure(face, sol, a, 0.09, a + pi), 0.0);
}

TEST(SweptPadLoad, ProtrudingRegionsGetMorePressureInTheRevolutionAverage) {
  const PadContactModel pad = default_pad();
  const PolarGrid g = mesh_like_grid(0.066, 0.120, 10);
  const PolarField face =
      PolarField::sample(g, [](double, double phi) { return 22.5e-6 * std::cos(2.0 * phi); });
  const SweptPadLoad::Result res =
      SweptPadLoad(pad, SweptPadLoad::Options{}).compute(face, clamp_force);
  EXPECT_NEAR(res.mean_pressure.integral(), clamp_force, 1e-10 * clamp_force);
  EXPECT_GT(res.mean_pressure(0.0957, 0.0), res.mean_pressure(0.0957, 0.5 * pi));
  EXPECT_GT(res.mean_pressure(0.0957, pi), res.mean_pressure(0.0957, 1.5 * pi));
  EXPECT_EQ(res.weights.size(), 108u);
}

TEST(SweptPadLoad, FaceGridNotCoveringThePadBandIsRejectedNamingTheRadii) {
  const PadContactModel pad = default_pad();
  const PolarGrid g = PolarGrid::uniform(0.080, 0.120, 5, 36);
  const PolarField face(g, Eigen::MatrixXd::Zero(5, 36));
  try {
    SweptPadLoad(pad, SweptPadLoad::Options{}).compute(face, clamp_force);
    FAIL() << "expected InputError";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radii [80"), std::string::npos) << e.what();
  }
}

TEST(SweptPadLoad, Notes3EstimateOfThePadResolvedSecondOrderPressureVariation) {
  // NOTES §3: 90 um peak-to-peak 2nd-order DTV0 split evenly between the faces (each face
  // protrudes 22.5 um cos 2 phi towards its pad), the default pad, F = 45 bar * 1.96e-3 m^2.
  // The revolution-averaged pressure at R_e = 95.7 mm, its 2nd harmonic relative to its mean.
  const PadContactModel pad = default_pad();
  const auto variation = [&](std::size_t n_r, std::size_t n_phi, double amplitude) {
    const PolarGrid g = PolarGrid::uniform(0.066, 0.120, n_r, n_phi);
    const PolarField face =
        PolarField::sample(g, [&](double, double phi) { return amplitude * std::cos(2.0 * phi); });
    const SweptPadLoad::Result res =
        SweptPadLoad(pad, SweptPadLoad::Options{}).compute(face, clamp_force);
    std::vector<double> p(720);
    double mean = 0.0, lo = 1e300, hi = -1e300;
    for (std::size_t j = 0; j < p.size(); ++j) {
      p[j] = res.mean_pressure(0.0957, 2.0 * pi * j / p.size());
      mean += p[j] / p.size();
      lo = std::min(lo, p[j]);
      hi = std::max(hi, p[j]);
    }
    const auto [amp, phase] = harmonic(p, 2);
    return std::make_tuple(amp / mean, phase, (hi - lo) / mean, res.min_contact_fraction);
  };
  const auto [rel, phase, ptp, contact] = variation(19, 360, 22.5e-6);
  std::cout << "[ NOTES §3 ] 2nd-order amplitude of the revolution-averaged pressure at R_e: "
            << 100.0 * rel << " % of its mean (peak-to-peak " << 100.0 * ptp
            << " %), minimum contact fraction " << contact << "\n";
  // In phase with the protrusion (peaks at phi = 0 and 180 deg).
  EXPECT_NEAR(phase, 0.0, 0.02);
  // Converged in the grid: a finer face grid changes it by less than 1 % of itself.
  const auto [rel_fine, phase_fine, ptp_fine, contact_fine] = variation(37, 720, 22.5e-6);
  EXPECT_NEAR(rel_fine, rel, 0.01 * rel);
  // Linear while the contact stays closed: a 10x smaller DTV0 gives a 10x smaller variation.
  const auto [rel_small, phase_small, ptp_small, contact_small] = variation(19, 360, 2.25e-6);
  if (contact == 1.0)
    EXPECT_NEAR(rel_small, 0.1 * rel, 1e-3 * rel);
  else
    EXPECT_GT(rel_small, 0.1 * rel); // opening limits the large-amplitude response
  EXPECT_DOUBLE_EQ(contact_small, 1.0);
}
