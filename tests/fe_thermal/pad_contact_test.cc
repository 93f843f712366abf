// Pad contact: rigid backplate on a unilateral Winkler lining. Exact solutions (flat face,
// rigid-body shapes, full-contact least-squares solution, off-centre load), equilibrium to
// round-off, contact opening, termination and bad input.
#include "pad_test_support.h"

#include "fe_thermal/material_properties.h"
#include "fe_thermal/pad_contact_model.h"

#include "common/errors.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

using namespace fe_thermal;

namespace {
constexpr double pi = 3.14159265358979323846;
// The paper's clamp force at 45 bar on a 1.96e-3 m^2 piston.
constexpr double clamp_force = 45e5 * 1.96e-3;
// Radial coordinate of the default pad face's area centroid, near R_e [m].
constexpr double pad_centroid_radius = 0.093;

PadContactModel default_pad(PadContactModel::Options o = {}) {
  return PadContactModel(o, MaterialProperties::paper_table2().lining);
}

template <typename F>
std::vector<double> protrusion(const PadContactModel& pad, F&& f) {
  std::vector<double> s(pad.n_stations());
  for (std::size_t j = 0; j < s.size(); ++j)
    s[j] = f(pad.station_radius(j), pad.station_angle(j));
  return s;
}

void expect_equilibrium(const PadContactModel& pad, const PadContactSolution& sol, double f) {
  const Eigen::Vector3d r = pad.resultant(sol);
  EXPECT_NEAR(r(0), f, 1e-10 * f);
  EXPECT_NEAR(r(1), 0.0, 1e-10 * f * 0.06);
  EXPECT_NEAR(r(2), 0.0, 1e-10 * f * 0.06);
  for (double p : sol.pressure_Pa)
    EXPECT_GE(p, 0.0);
}
} // namespace

TEST(PadContactModel, DefaultGeometryIsConsistentWithThePapersFrictionRadius) {
  const PadContactModel pad = default_pad();
  const double ri = 0.066, ro = 0.120, theta = 2.0 * 0.064 / 0.0957;
  EXPECT_NEAR(pad.area(), 0.5 * theta * (ro * ro - ri * ri), 1e-15);
  const double re = 2.0 / 3.0 * (ro * ro * ro - ri * ri * ri) / (ro * ro - ri * ri);
  EXPECT_NEAR(re, 0.0957, 0.0002);
  // The torque arm of a uniform pressure is the area-mean radius, exactly the sector's (the
  // stations sit at their radial cells' area centroids); the centroid's distance from the axis
  // is shorter by sin(a)/a of the half-angle a (0.927: the up-front heating estimates used it
  // until the sixth probe's session and were 7.3 % low).
  EXPECT_NEAR(pad.mean_radius_m(), re, 1e-15);
  const double a = theta / 2;
  EXPECT_NEAR(pad.centroid().radial_m, re * std::sin(a) / a, 1e-3 * re);
  EXPECT_NEAR(pad.swept_area_fraction(), theta / (2.0 * pi), 1e-15);
  // NOTES §3: E = 0.5 GPa over 10 mm is a 5e10 N/m^3 foundation.
  EXPECT_DOUBLE_EQ(pad.foundation_modulus(), 5e10);
  PadContactModel::Options o;
  o.foundation = PadContactModel::Foundation::constrained;
  EXPECT_NEAR(default_pad(o).foundation_modulus(), 6e10, 1.0);
}

TEST(PadContactModel, FlatDiscGivesUniformPressureEqualToClampForceOverArea) {
  const PadContactModel pad = default_pad();
  const PadContactSolution sol = pad.solve(std::vector<double>(pad.n_stations(), 0.0), clamp_force);
  const double expected = clamp_force / pad.area();
  for (double p : sol.pressure_Pa)
    EXPECT_NEAR(p, expected, 1e-10 * expected);
  EXPECT_DOUBLE_EQ(sol.contact_fraction, 1.0);
  EXPECT_NEAR(sol.approach_m, expected / pad.foundation_modulus(), 1e-18);
  expect_equilibrium(pad, sol, clamp_force);
}

TEST(PadContactModel, RigidBodyTranslationAndTiltOfTheFaceAreAbsorbedByThePad) {
  // A face that is shifted and tilted (mean and linear part) loads the lining uniformly: the
  // backplate follows it.
  const PadContactModel pad = default_pad();
  const auto s = protrusion(pad, [](double r, double psi) {
    const PadPoint x = PadContactModel::to_pad_point(r, psi);
    return 30e-6 + 2e-4 * x.tangential_m - 1.5e-4 * (x.radial_m - 0.09);
  });
  const PadContactSolution sol = pad.solve(s, clamp_force);
  const double expected = clamp_force / pad.area();
  for (double p : sol.pressure_Pa)
    EXPECT_NEAR(p, expected, 1e-9 * expected);
  EXPECT_NEAR(sol.tilt_tangential, -2e-4, 1e-12);
  EXPECT_NEAR(sol.tilt_radial, 1.5e-4, 1e-12);
}

TEST(PadContactModel, FullContactSolutionIsTheFaceMinusItsLeastSquaresAffineFit) {
  // Independent derivation: with all stations in contact and the load at the centroid,
  // p = F/A + k_f (s - Pi s), Pi s the area-weighted least-squares affine fit of s over the face.
  const PadContactModel pad = default_pad();
  const auto s = protrusion(pad, [](double r, double psi) {
    return 4e-6 * std::cos(2.0 * (0.3 - psi)) + 2e-6 * std::sin(40.0 * (r - 0.066));
  });
  const PadContactSolution sol = pad.solve(s, clamp_force);
  ASSERT_DOUBLE_EQ(sol.contact_fraction, 1.0);
  const std::size_t n = pad.n_stations();
  const Eigen::Vector3d c = fe_thermal_test::affine_fit(pad, s);
  for (std::size_t j = 0; j < n; ++j) {
    const double fit = c(0) + c(1) * pad.station(j).tangential_m + c(2) * pad.station(j).radial_m;
    const double expected = clamp_force / pad.area() + pad.foundation_modulus() * (s[j] - fit);
    EXPECT_NEAR(sol.pressure_Pa[j], expected, 1e-8 * clamp_force / pad.area());
  }
}

TEST(PadContactModel, ThicknessBumpRaisesPressureOverItAndIntegratesToClampForce) {
  const PadContactModel pad = default_pad();
  const double r0 = 0.093, psi0 = 0.1, width = 0.012, height = 10e-6;
  const auto bump = [&](double r, double psi) {
    const PadPoint x = PadContactModel::to_pad_point(r, psi);
    const PadPoint c = PadContactModel::to_pad_point(r0, psi0);
    const double d2 =
        std::pow(x.tangential_m - c.tangential_m, 2) + std::pow(x.radial_m - c.radial_m, 2);
    return height * std::exp(-d2 / (width * width));
  };
  const auto s = protrusion(pad, bump);
  const PadContactSolution sol = pad.solve(s, clamp_force);
  expect_equilibrium(pad, sol, clamp_force);
  const double mean = clamp_force / pad.area();
  // The station nearest the bump's top carries the highest pressure, well above the mean.
  std::size_t top = 0, peak = 0;
  for (std::size_t j = 0; j < pad.n_stations(); ++j) {
    if (s[j] > s[top])
      top = j;
    if (sol.pressure_Pa[j] > sol.pressure_Pa[peak])
      peak = j;
  }
  EXPECT_EQ(peak, top);
  EXPECT_GT(sol.pressure_Pa[top], 1.2 * mean);
  // Far from the bump the lining is relieved below the flat-disc value.
  EXPECT_LT(sol.pressure_Pa[0], mean);
}

TEST(PadContactModel, LargeEnoughDipOpensTheContact) {
  // A 60 um deep trough across the middle of the pad, which the rigid backplate can neither
  // translate nor tilt into: closing it would need k_f * 60 um = 3 MPa of extra compression,
  // far above the mean 1.3 MPa, so the contact opens there.
  const PadContactModel pad = default_pad();
  const auto s =
      protrusion(pad, [](double, double psi) { return std::abs(psi) < 0.2 ? -60e-6 : 0.0; });
  const PadContactSolution sol = pad.solve(s, clamp_force);
  expect_equilibrium(pad, sol, clamp_force);
  EXPECT_LT(sol.contact_fraction, 1.0);
  EXPECT_GT(sol.contact_fraction, 0.3);
  std::size_t n_open = 0;
  for (std::size_t j = 0; j < pad.n_stations(); ++j) {
    const double d = sol.compression(s[j], pad.station(j));
    if (std::abs(pad.station_angle(j)) < 0.2) {
      EXPECT_EQ(sol.pressure_Pa[j], 0.0) << "station " << j;
      EXPECT_LE(d, 0.0);
      ++n_open;
    }
    // Complementarity: p = k_f max(0, compression).
    EXPECT_NEAR(sol.pressure_Pa[j], pad.foundation_modulus() * std::max(0.0, d), 1e-6);
  }
  EXPECT_GT(n_open, 0u);
}

TEST(PadContactModel, OffCentreLoadGivesTheLinearPressureOfBeamTheory) {
  // Flat face, load point e = 10 mm towards the trailing edge: p = F/A + F e dx_t / I_t
  // (I_t = sum A dx_t^2; the symmetric pad has no product of inertia), as long as p > 0.
  PadContactModel::Options o;
  o.load_offset_tangential_m = 0.010;
  const PadContactModel pad = default_pad(o);
  const PadContactSolution sol = pad.solve(std::vector<double>(pad.n_stations(), 0.0), clamp_force);
  expect_equilibrium(pad, sol, clamp_force);
  const PadPoint c = pad.centroid();
  double it = 0.0;
  for (std::size_t j = 0; j < pad.n_stations(); ++j)
    it += pad.station_area(j) * std::pow(pad.station(j).tangential_m - c.tangential_m, 2);
  for (std::size_t j = 0; j < pad.n_stations(); ++j) {
    const double expected =
        clamp_force / pad.area() +
        clamp_force * 0.010 * (pad.station(j).tangential_m - c.tangential_m) / it;
    EXPECT_NEAR(sol.pressure_Pa[j], expected, 1e-8 * clamp_force / pad.area());
  }
}

TEST(PadContactModel, LoadNearTheTrailingEdgeLiftsTheLeadingEdgeAndStaysInEquilibrium) {
  PadContactModel::Options o;
  o.load_offset_tangential_m = 0.045;
  const PadContactModel pad = default_pad(o);
  const PadContactSolution sol = pad.solve(std::vector<double>(pad.n_stations(), 0.0), clamp_force);
  expect_equilibrium(pad, sol, clamp_force);
  EXPECT_LT(sol.contact_fraction, 0.9);
  EXPECT_EQ(sol.pressure_Pa[0], 0.0); // first station: leading edge, inner radius
}

TEST(PadContactModel, SolutionDoesNotDependOnTheFacesAbsolutePosition) {
  const PadContactModel pad = default_pad();
  auto s = protrusion(pad, [](double, double psi) { return psi < 0.0 ? -40e-6 : 5e-6 * psi; });
  const PadContactSolution a = pad.solve(s, clamp_force);
  for (double& v : s)
    v += 1e-3; // a millimetre of axial run-out of the whole face
  const PadContactSolution b = pad.solve(s, clamp_force);
  for (std::size_t j = 0; j < pad.n_stations(); ++j)
    EXPECT_NEAR(a.pressure_Pa[j], b.pressure_Pa[j], 1e-6 * clamp_force / pad.area());
}

TEST(PadContactModel, AbsoluteFacePositionOfHalfTheDiscThicknessStillConverges) {
  // The FE stage passes face positions as meshed (z = +-11 mm for a 22 mm disc). A regression:
  // with an open contact and that offset the residual's round-off floor exceeded the tolerance
  // and the Newton iteration never met it (default disc, thermal step 199).
  const PadContactModel pad = default_pad();
  const auto shape = [](double, double psi) {
    return (std::abs(psi) < 0.2 ? -60e-6 : 0.0) + 3e-6 * std::cos(4 * psi);
  };
  const auto s0 = protrusion(pad, shape);
  const PadContactSolution a = pad.solve(s0, clamp_force);
  for (double offset : {1.1e-2, -1.1e-2, 0.25}) {
    auto s = s0;
    for (double& v : s)
      v += offset;
    const PadContactSolution b = pad.solve(s, clamp_force);
    expect_equilibrium(pad, b, clamp_force);
    EXPECT_NEAR(b.approach_m, a.approach_m - offset, 1e-12);
    for (std::size_t j = 0; j < pad.n_stations(); ++j)
      EXPECT_NEAR(a.pressure_Pa[j], b.pressure_Pa[j], 1e-6 * clamp_force / pad.area());
  }
}

TEST(PadContactModel, NewtonIterationTerminatesWithNumericalErrorWhenBoundTooTight) {
  PadContactModel::Options o;
  o.max_iterations = 1;
  const PadContactModel pad = default_pad(o);
  // Several active-set changes are needed (a strong 10th-order waviness); one iteration is not
  // enough, and the solver must say so rather than return a non-equilibrium.
  const auto s = protrusion(pad, [](double r, double psi) {
    return 40e-6 * std::cos(10.0 * psi) * (1.0 + 5.0 * (r - 0.066));
  });
  EXPECT_THROW(pad.solve(s, clamp_force), common::NumericalError);
}

TEST(PadContactModel, StrongWavinessConvergesInFewIterations) {
  // Many active-set changes: a 10th-order wave of 40 um on the face.
  const PadContactModel pad = default_pad();
  const auto s = protrusion(pad, [](double r, double psi) {
    return 40e-6 * std::cos(10.0 * psi) * (1.0 + 5.0 * (r - 0.066));
  });
  const PadContactSolution sol = pad.solve(s, clamp_force);
  expect_equilibrium(pad, sol, clamp_force);
  EXPECT_LT(sol.contact_fraction, 1.0);
  EXPECT_LE(sol.n_iterations, 30u);
}

TEST(PadContactModel, LoadPointOutsideThePadIsRejectedNamingIt) {
  PadContactModel::Options o;
  o.load_offset_tangential_m = 0.2;
  try {
    default_pad(o);
    FAIL() << "expected InputError";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("load point"), std::string::npos) << e.what();
  }
}

TEST(PadContactModel, NonPositiveClampForceIsRejectedNamingIt) {
  const PadContactModel pad = default_pad();
  try {
    pad.solve(std::vector<double>(pad.n_stations(), 0.0), -5.0);
    FAIL() << "expected InputError";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clamp force -5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pad.solve(std::vector<double>(3, 0.0), clamp_force), common::InputError);
  std::vector<double> bad(pad.n_stations(), 0.0);
  bad[5] = std::nan("");
  EXPECT_THROW(pad.solve(bad, clamp_force), common::InputError);
}

TEST(PadContactModel, ParametersGiveEachPadItsLoadPoint) {
  common::ParameterHandler prm;
  MaterialProperties::declare_parameters(prm);
  PadContactModel::declare_parameters(prm);
  prm.enter_subsection("Pad contact");
  prm.set("Outer pad load point", "5, -3");
  prm.set("Lining thickness", "12.5");
  prm.leave_subsection();
  const MaterialProperties m = MaterialProperties::from_parameters(prm);
  const PadContactModel inner = PadContactModel::from_parameters(prm, m.lining, PadSide::inner);
  const PadContactModel outer = PadContactModel::from_parameters(prm, m.lining, PadSide::outer);
  EXPECT_NEAR(inner.load_point().tangential_m, inner.centroid().tangential_m, 1e-15);
  EXPECT_NEAR(outer.load_point().tangential_m - outer.centroid().tangential_m, 0.005, 1e-15);
  EXPECT_NEAR(outer.load_point().radial_m - outer.centroid().radial_m, -0.003, 1e-15);
  EXPECT_DOUBLE_EQ(inner.foundation_modulus(), 0.5e9 / 0.0125);
  EXPECT_EQ(inner.n_stations(), 8u * 32u);
}

TEST(PadContactModel, SaddleShapedFaceTouchingAtTwoOppositeEdgesConverges) {
  // Contact only near the middle of the leading and trailing edges: the active stations lie
  // nearly on one line through the load point, so the radial tilt is barely constrained on
  // the pieces the iteration crosses (near-singular generalised Hessian).
  const PadContactModel pad = default_pad();
  for (double c : {0.2, 1.0, 5.0, 20.0, 100.0}) {
    const auto s = protrusion(pad, [c](double r, double psi) {
      const PadPoint x = PadContactModel::to_pad_point(r, psi);
      const double dr = x.radial_m - pad_centroid_radius;
      return c * (x.tangential_m * x.tangential_m - 4.0 * dr * dr);
    });
    SCOPED_TRACE(c);
    const PadContactSolution sol = pad.solve(s, clamp_force);
    expect_equilibrium(pad, sol, clamp_force);
    EXPECT_LT(sol.contact_fraction, 0.6);
    EXPECT_LE(sol.n_iterations, 30u);
  }
}

TEST(PadContactModel, ThousandsOfRandomFaceShapesAllReachEquilibriumInFewIterations) {
  // Random superpositions of what the FE stage produces: a 2nd-order wave (DTV) of up to
  // 300 um, radial coning, saddles and bowls from thermal distortion, a tangential ridge,
  // station noise; clamp forces 100 N .. 30 kN; face positions at the disc's half thickness.
  const PadContactModel pad = default_pad();
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  unsigned max_iterations = 0;
  for (int k = 0; k < 3000; ++k) {
    const double wave = 300e-6 * u(rng), phase = 2.0 * pi * u(rng);
    const double cone = 200e-6 * (u(rng) - 0.5);
    const double saddle = u(rng) < 0.5 ? 0.1 * u(rng) : 0.0;
    const double bowl = u(rng) < 0.5 ? -0.1 * u(rng) : 0.0;
    const double ridge = u(rng) < 0.3 ? 1e-2 * u(rng) : 0.0, x0 = 0.1 * (u(rng) - 0.5);
    const double noise = u(rng) < 0.3 ? 20e-6 * u(rng) : 0.0;
    const double force = std::pow(10.0, 2.0 + 2.5 * u(rng));
    std::vector<double> s(pad.n_stations());
    for (std::size_t j = 0; j < s.size(); ++j) {
      const double r = pad.station_radius(j), psi = pad.station_angle(j);
      const PadPoint x = pad.station(j);
      const double dr = x.radial_m - pad_centroid_radius;
      s[j] = 0.011 + wave * std::cos(2.0 * psi + phase) + cone * (r - 0.093) / 0.027 -
             ridge * std::abs(x.tangential_m - x0) +
             saddle * (x.tangential_m * x.tangential_m - dr * dr) + bowl * dr * dr +
             noise * (u(rng) - 0.5);
    }
    SCOPED_TRACE(k);
    const PadContactSolution sol = pad.solve(s, force);
    expect_equilibrium(pad, sol, force);
    max_iterations = std::max(max_iterations, sol.n_iterations);
  }
  EXPECT_LE(max_iterations, 20u);
}

TEST(PadContactModel, FaceOfTheDefaultDiscAtTheEndOfTheStopConverges) {
  // Regression: this input (written by the FE stage on the default paper disc just after
  // t = 6.15 s) stalled the earlier undamped semismooth Newton iteration with Armijo
  // backtracking for 2000 iterations; the pad is built from the parameter defaults, as the FE
  // stage builds it.
  std::ifstream in(std::string(BRAKE_SOURCE_DIR) +
                   "/tests/fe_thermal/data/pad_contact_default_disc_end_of_stop.txt");
  ASSERT_TRUE(in.good());
  std::string line;
  std::vector<double> values;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream fields(line);
    for (double v; fields >> v;)
      values.push_back(v);
  }
  common::ParameterHandler prm;
  PadContactModel::declare_parameters(prm);
  const PadContactModel pad = PadContactModel::from_parameters(
      prm, MaterialProperties::paper_table2().lining, PadSide::inner);
  ASSERT_EQ(values.size(), 3 + pad.n_stations());
  const double force = values[0];
  EXPECT_NEAR(values[2], pad.load_point().radial_m, 1e-12);
  const std::vector<double> s(values.begin() + 3, values.end());
  const PadContactSolution sol = pad.solve(s, force);
  expect_equilibrium(pad, sol, force);
  EXPECT_GT(sol.contact_fraction, 0.9);
  EXPECT_LE(sol.n_iterations, 10u);
}
