// Verification of the quasi-static thermoelastic solver: free uniform heating must give the
// exact stress-free field u = alpha dT x (thickness change alpha dT h, radial growth alpha dT r).
#include "fe_thermal/thermal_solver.h"
#include "fe_thermal/thermoelastic_solver.h"

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace dealii;
using namespace fe_thermal;

namespace {

void free_heating_check(const std::string& solver_name, unsigned degree) {
  // A block 40 x 30 x 11 mm (a piece of friction ring), roller supports on x = 0, y = 0, z = 0
  // (symmetry planes): heating it uniformly leaves it stress-free.
  Triangulation<3> tria;
  GridGenerator::subdivided_hyper_rectangle(tria, {4, 3, 2}, Point<3>(0, 0, 0),
                                            Point<3>(0.04, 0.03, 0.011), true);
  for (const auto& cell : tria.active_cell_iterators())
    cell->set_material_id(0);
  ThermalSolver::Boundaries tb;
  ThermalSolver::Settings ts;
  ts.degree = degree;
  ThermalSolver thermal(tria, MPI_COMM_WORLD, {{0, ThermalMaterial{}}}, tb, ts);
  thermal.setup_system();
  const double T_ref = 50.0, dT = 150.0;
  thermal.set_initial_temperature(T_ref + dT);

  ThermoelasticSolver::Supports supports;
  supports.rollers = {{0, 0}, {2, 1}, {4, 2}};
  ThermoelasticSolver::Settings ms;
  ms.degree = degree;
  ms.solver = solver_name;
  ms.relative_tolerance = 1e-12;
  const ElasticMaterial iron; // E 120 GPa, nu 0.27, alpha 12e-6 (Table 2)
  ThermoelasticSolver mech(thermal.dof_handler(), MPI_COMM_WORLD, {{0, iron}}, supports, ms, T_ref);
  mech.setup_system();
  mech.solve(thermal.owned_temperature());

  Vector<double> u(mech.displacement());
  const double a = iron.expansion * dT;
  Vector<double> value(3);
  for (const Point<3> p : {Point<3>(0.04, 0.03, 0.011), Point<3>(0.02, 0.015, 0.011),
                           Point<3>(0.04, 0.0, 0.0055), Point<3>(0.013, 0.027, 0.004)}) {
    VectorTools::point_value(mech.dof_handler(), u, p, value);
    for (unsigned k = 0; k < 3; ++k)
      EXPECT_NEAR(value(k), a * p[k], 1e-9 * a * 0.04) << solver_name << " at " << p;
    // Radial growth alpha dT r and thickness change alpha dT h.
    const double r = std::hypot(p[0], p[1]);
    if (r > 0) {
      EXPECT_NEAR((value(0) * p[0] + value(1) * p[1]) / r, a * r, 1e-9 * a * 0.04);
    }
  }
  VectorTools::point_value(mech.dof_handler(), u, Point<3>(0.03, 0.01, 0.011), value);
  EXPECT_NEAR(value(2), a * 0.011, 1e-9 * a * 0.011); // thickness change of the 11 mm block

  // Stress-free: von Mises ~ 0 against the fully constrained thermal stress E alpha dT/(1-2nu).
  const double scale = iron.youngs_modulus * a / (1 - 2 * iron.poisson_ratio);
  EXPECT_LT(mech.max_von_mises(thermal.temperature()), 1e-8 * scale);
}

} // namespace

TEST(Thermoelasticity, FreeUniformHeatingIsStressFreeAndExactWithTheDirectSolver) {
  free_heating_check("direct", 1);
}

TEST(Thermoelasticity, FreeUniformHeatingIsStressFreeAndExactWithCgAmg) {
  free_heating_check("cg-amg", 1);
}

TEST(Thermoelasticity, FreeUniformHeatingIsExactWithQuadraticElements) {
  free_heating_check("direct", 2);
}

TEST(Thermoelasticity, FullyRestrainedBlockDoesNotMoveUnderUniformHeating) {
  // Rollers on all six faces: the exact solution is u = 0 (the stress is the hydrostatic
  // -(3 lambda + 2 mu) alpha dT I); the discrete load must be balanced by the supports alone.
  Triangulation<3> tria;
  GridGenerator::subdivided_hyper_rectangle(tria, {2, 2, 2}, Point<3>(0, 0, 0),
                                            Point<3>(0.02, 0.02, 0.01), true);
  for (const auto& cell : tria.active_cell_iterators())
    cell->set_material_id(0);
  ThermalSolver thermal(tria, MPI_COMM_WORLD, {{0, ThermalMaterial{}}}, {}, {});
  thermal.setup_system();
  thermal.set_initial_temperature(150.0);
  ThermoelasticSolver::Supports supports;
  supports.rollers = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  ThermoelasticSolver mech(thermal.dof_handler(), MPI_COMM_WORLD, {{0, ElasticMaterial{}}},
                           supports, {}, 50.0);
  mech.setup_system();
  mech.solve(thermal.owned_temperature());
  EXPECT_LT(mech.displacement().linfty_norm(), 1e-14);
}

TEST(Thermoelasticity, MissingSupportBoundaryIsAnInputErrorNamingTheId) {
  Triangulation<3> tria;
  GridGenerator::hyper_cube(tria, 0, 0.01, true);
  for (const auto& cell : tria.active_cell_iterators())
    cell->set_material_id(0);
  ThermalSolver thermal(tria, MPI_COMM_WORLD, {{0, ThermalMaterial{}}}, {}, {});
  thermal.setup_system();
  ThermoelasticSolver::Supports supports;
  supports.fixed = {16};
  ThermoelasticSolver mech(thermal.dof_handler(), MPI_COMM_WORLD, {{0, ElasticMaterial{}}},
                           supports, {}, 50.0);
  try {
    mech.setup_system();
    FAIL() << "expected an InputError";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("16"), std::string::npos) << e.what();
  }
}
