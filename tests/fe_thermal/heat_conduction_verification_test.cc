// Verification of the transient heat-conduction solver against exact solutions:
// semi-infinite body under constant and linearly decreasing flux, NAFEMS T3, and the observed
// convergence orders in h and dt on an exact decaying mode.
#include "fe_thermal/thermal_solver.h"

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace dealii;
using fe_thermal::ThermalMaterial;
using fe_thermal::ThermalSolver;

namespace {

const ThermalMaterial grey_iron{52.0, 7200.0, 535.0}; // paper Table 2, disc

// A bar along z of length L with n_z cells, 1 x 1 cell cross-section; cells graded
// geometrically from z = 0 (first size h0, ratio g) when g > 1. Boundary ids (colorize):
// 0/1 x-, x+; 2/3 y-, y+; 4 z = 0; 5 z = L.
void make_bar(Triangulation<3>& tria, double L, unsigned n_z, double g = 1.0, double width = 1e-3) {
  std::vector<double> dz(n_z);
  const double h0 = g > 1.0 ? L * (g - 1) / (std::pow(g, n_z) - 1) : L / n_z;
  for (unsigned i = 0; i < n_z; ++i)
    dz[i] = h0 * std::pow(g, i);
  GridGenerator::subdivided_hyper_rectangle(tria, {{width}, {width}, dz}, Point<3>(0, 0, 0),
                                            Point<3>(width, width, L), true);
  for (const auto& cell : tria.active_cell_iterators())
    cell->set_material_id(0); // colorize also numbers the cells; one material here
}

// The two ways the heat matrices are integrated (ThermalSolver::Settings::Quadrature): every
// verification runs with both, the consistent Galerkin matrices and the nodal (Gauss-Lobatto)
// ones of the default stop.
const std::vector<ThermalSolver::Settings::Quadrature> quadratures = {
    ThermalSolver::Settings::Quadrature::gauss, ThermalSolver::Settings::Quadrature::nodal};
const char* name(ThermalSolver::Settings::Quadrature q) {
  return q == ThermalSolver::Settings::Quadrature::gauss ? "gauss" : "nodal";
}
ThermalSolver::Settings settings_with(ThermalSolver::Settings::Quadrature q) {
  ThermalSolver::Settings s;
  s.quadrature = q;
  return s;
}

double value_at(const ThermalSolver& s, const Point<3>& p) {
  Vector<double> T(s.owned_temperature());
  return VectorTools::point_value(s.dof_handler(), T, p);
}

// Surface temperature rise of a semi-infinite body under a flux history, by the exact
// Duhamel integral for q(t) = q0 (1 - t / t_s):
//   dT(t) = q0 / (e sqrt(pi)) [2 sqrt(t) - 4/3 t^(3/2) / t_s],  e = sqrt(k rho c).
double semi_infinite_linear_flux(double q0, double t_s, double t, const ThermalMaterial& m) {
  const double e = std::sqrt(m.conductivity * m.density * m.specific_heat);
  return q0 / (e * std::sqrt(M_PI)) * (2 * std::sqrt(t) - 4.0 / 3.0 * std::pow(t, 1.5) / t_s);
}

} // namespace

TEST(HeatConduction, SemiInfiniteBodyUnderConstantFluxMatchesTwoQSqrtTOverPiOverE) {
  for (const auto quadrature : quadratures) {
    SCOPED_TRACE(name(quadrature));
    Triangulation<3> tria;
    make_bar(tria, 0.05, 80, 1.06); // first cell ~0.1 mm; 0.05 m >> sqrt(kappa t) = 5 mm
    ThermalSolver::Boundaries b;
    b.flux = {4};
    ThermalSolver solver(tria, MPI_COMM_WORLD, {{0, grey_iron}}, b, settings_with(quadrature));
    solver.setup_system();
    solver.set_initial_temperature(50.0);
    const double q = 2e6;
    ThermalSolver::Loads loads;
    loads.flux = [&](const Point<3>&, types::boundary_id, double) { return q; };
    const double dt = 0.01;
    const double e = std::sqrt(52.0 * 7200.0 * 535.0);
    for (unsigned n = 0; n < 200; ++n) {
      solver.advance(n * dt, dt, loads);
      const double t = (n + 1) * dt;
      if ((n + 1) % 50 == 0) {
        const double exact = 2 * q * std::sqrt(t / M_PI) / e;
        const double fe = value_at(solver, Point<3>(0.5e-3, 0.5e-3, 0.0)) - 50.0;
        EXPECT_NEAR(fe, exact, 0.02 * exact) << "t = " << t;
      }
    }
    // The heat that entered is q A t exactly, and it is all stored (adiabatic elsewhere).
    EXPECT_NEAR(solver.energy().heat_in, q * 1e-6 * 2.0, 1e-9 * q * 1e-6 * 2.0);
    EXPECT_NEAR(solver.energy().stored, solver.energy().heat_in, 1e-8 * solver.energy().heat_in);
  }
}

TEST(HeatConduction, LinearlyDecreasingFluxPeaksAtHalfStopWithTheDocumentedConstant) {
  // Constant deceleration: q = q0 (1 - t/t_s). The exact peak is at t_s/2 with value
  // (2 sqrt(2) / (3 sqrt(pi))) q0 sqrt(t_s) / e = 0.5319 q0 sqrt(t_s) / e (docs/fe_thermal.md).
  const double constant = 2 * std::sqrt(2.0) / (3 * std::sqrt(M_PI));
  ASSERT_NEAR(constant, 0.5319, 5e-5);
  for (const auto quadrature : quadratures) {
    SCOPED_TRACE(name(quadrature));
    Triangulation<3> tria;
    make_bar(tria, 0.05, 80, 1.06);
    ThermalSolver::Boundaries b;
    b.flux = {4};
    ThermalSolver solver(tria, MPI_COMM_WORLD, {{0, grey_iron}}, b, settings_with(quadrature));
    solver.setup_system();
    solver.set_initial_temperature(0.0);
    const double q0 = 3e6, t_s = 4.0, dt = 0.01;
    ThermalSolver::Loads loads;
    loads.flux = [&](const Point<3>&, types::boundary_id, double t) {
      return q0 * std::max(0.0, 1 - t / t_s);
    };
    double peak = 0, t_peak = 0;
    for (unsigned n = 0; n < 400; ++n) {
      solver.advance(n * dt, dt, loads);
      const double T = value_at(solver, Point<3>(0.5e-3, 0.5e-3, 0.0));
      if (T > peak) {
        peak = T;
        t_peak = (n + 1) * dt;
      }
    }
    const double e = std::sqrt(52.0 * 7200.0 * 535.0);
    const double exact_peak = constant * q0 * std::sqrt(t_s) / e;
    EXPECT_NEAR(peak, exact_peak, 0.02 * exact_peak);
    EXPECT_NEAR(peak, semi_infinite_linear_flux(q0, t_s, t_s / 2, grey_iron), 0.02 * exact_peak);
    EXPECT_NEAR(t_peak, t_s / 2, 0.1); // the maximum is flat: dT'' small near t_s / 2
  }
}

TEST(HeatConduction, NafemsT3RegressionGives36Point6CelsiusAtX0Point08AndT32Seconds) {
  // NAFEMS T3 (one-dimensional transient): bar 0.1 m, k = 35 W/mK, rho c = 7200 * 440.5,
  // T(0) = 0, T(0.1) = 100 sin(pi t / 40), T(x, 0) = 0. Target 36.60 C (exact series: 36.603 C).
  for (const auto quadrature : quadratures) {
    SCOPED_TRACE(name(quadrature));
    Triangulation<3> tria;
    make_bar(tria, 0.1, 40);
    ThermalSolver::Boundaries b;
    b.dirichlet = {4, 5};
    ThermalSolver solver(tria, MPI_COMM_WORLD, {{0, ThermalMaterial{35.0, 7200.0, 440.5}}}, b,
                         settings_with(quadrature));
    solver.setup_system();
    solver.set_initial_temperature(0.0);
    ThermalSolver::Loads loads;
    loads.dirichlet = [](const Point<3>& x, types::boundary_id, double t) {
      return x[2] > 0.05 ? 100 * std::sin(M_PI * t / 40) : 0.0;
    };
    const double dt = 0.1;
    for (unsigned n = 0; n < 320; ++n)
      solver.advance(n * dt, dt, loads);
    // 40 Q1 cells, dt = 0.1 s: discretisation error well below 0.05 C.
    EXPECT_NEAR(value_at(solver, Point<3>(0.5e-3, 0.5e-3, 0.08)), 36.603, 0.05);
  }
}

namespace {
// Exact decaying mode T = exp(-kappa (pi/L)^2 t) sin(pi z / L) with T = 0 at z = 0, L.
class DecayingMode : public Function<3> {
public:
  DecayingMode(double L, double kappa)
      : L_(L)
      , kappa_(kappa) {}
  double value(const Point<3>& p, unsigned) const override {
    return std::exp(-kappa_ * std::pow(M_PI / L_, 2) * get_time()) * std::sin(M_PI * p[2] / L_);
  }

private:
  double L_, kappa_;
};

double decaying_mode_error(
    unsigned n_z,
    unsigned degree,
    double dt,
    double t_end,
    ThermalSolver::Settings::Quadrature quadrature = ThermalSolver::Settings::Quadrature::gauss) {
  const double L = 0.01;
  const double kappa = 52.0 / (7200.0 * 535.0);
  Triangulation<3> tria;
  make_bar(tria, L, n_z);
  ThermalSolver::Boundaries b;
  b.dirichlet = {4, 5};
  ThermalSolver::Settings settings;
  settings.degree = degree;
  settings.relative_tolerance = 1e-13;
  settings.quadrature = quadrature;
  ThermalSolver solver(tria, MPI_COMM_WORLD, {{0, grey_iron}}, b, settings);
  solver.setup_system();
  DecayingMode exact(L, kappa);
  solver.set_initial_temperature(exact);
  ThermalSolver::Loads loads;
  loads.dirichlet = [](const Point<3>&, types::boundary_id, double) { return 0.0; };
  const unsigned n_steps = static_cast<unsigned>(std::lround(t_end / dt));
  for (unsigned n = 0; n < n_steps; ++n)
    solver.advance(n * dt, dt, loads);
  exact.set_time(n_steps * dt);
  Vector<double> T(solver.owned_temperature());
  Vector<float> cell_error(tria.n_active_cells());
  VectorTools::integrate_difference(solver.dof_handler(), T, exact, cell_error,
                                    QGauss<3>(degree + 3), VectorTools::L2_norm);
  return VectorTools::compute_global_error(tria, cell_error, VectorTools::L2_norm);
}
} // namespace

TEST(HeatConduction, ObservedOrderInMeshSizeIsTwoForLinearAndThreeForQuadraticElements) {
  for (const auto quadrature : quadratures)
    for (unsigned degree : {1u, 2u}) {
      const double e1 = decaying_mode_error(8, degree, 2e-3, 0.4, quadrature);
      const double e2 = decaying_mode_error(16, degree, 2e-3, 0.4, quadrature);
      const double order = std::log2(e1 / e2);
      EXPECT_NEAR(order, degree + 1.0, 0.15)
          << name(quadrature) << ", degree " << degree << ": " << e1 << " " << e2;
    }
}

TEST(HeatConduction, ObservedOrderInTimeStepIsTwoForCrankNicolson) {
  for (const auto quadrature : quadratures) {
    const double e1 = decaying_mode_error(48, 2, 0.2, 1.2, quadrature);
    const double e2 = decaying_mode_error(48, 2, 0.1, 1.2, quadrature);
    const double e3 = decaying_mode_error(48, 2, 0.05, 1.2, quadrature);
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.2) << name(quadrature) << ": " << e1 << " " << e2;
    EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.2) << name(quadrature) << ": " << e2 << " " << e3;
  }
}
