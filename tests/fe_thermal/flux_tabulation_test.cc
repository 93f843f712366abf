// The heat solver's tabulated flux quadrature (ThermalSolver::Loads::flux_at_points, the fast
// path ThermalProblem uses) against the flux callback evaluated by the solver itself.
#include "fe_thermal/annular_disc.h"
#include "fe_thermal/thermal_solver.h"

#include "common/errors.h"
#include "common/mesh_ids.h"

#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace fe_thermal;
using namespace dealii;

namespace {

// A non-uniform flux that differs between the faces [W/m^2].
double flux(const Point<3>& x, types::boundary_id b) {
  const double r = std::hypot(x[0], x[1]);
  const double phi = std::atan2(x[1], x[0]);
  return (b == mesh_ids::inboard_friction_face ? 1.0e6 : 0.7e6) * (r / 0.1) *
         (1.0 + 0.3 * std::cos(2.0 * phi));
}

struct SmallDisc {
  Triangulation<3> tria;
  std::unique_ptr<ThermalSolver> solver;
  SmallDisc() {
    AnnularDiscGeometry g;
    g.n_radial = 3;
    g.n_circumferential = 24;
    g.n_axial = 2;
    make_annular_disc(tria, g);
    ThermalSolver::Boundaries b;
    b.flux = {mesh_ids::inboard_friction_face, mesh_ids::outboard_friction_face};
    solver = std::make_unique<ThermalSolver>(tria, MPI_COMM_WORLD,
                                             std::map<types::material_id, ThermalMaterial>{
                                                 {mesh_ids::inboard_plate, ThermalMaterial()},
                                                 {mesh_ids::outboard_plate, ThermalMaterial()}},
                                             b, ThermalSolver::Settings());
    solver->setup_system();
    solver->set_initial_temperature(50.0);
  }
};

} // namespace

TEST(FluxTabulation, FluxAtTheTabulatedPointsGivesTheCallbacksTemperatureAndHeatInput) {
  SmallDisc callback, tabulated;
  ThermalSolver::Loads by_callback;
  by_callback.flux = [](const Point<3>& x, types::boundary_id b, double) { return flux(x, b); };
  const std::vector<Point<3>>& points = tabulated.solver->flux_quadrature_points();
  const auto& ids = tabulated.solver->flux_quadrature_boundaries();
  ASSERT_EQ(points.size(), ids.size());
  // 2 faces x 24 x 3 cells, a 4 x 4 composite 2-point Gauss rule (64 points) on each.
  EXPECT_EQ(points.size(), 2u * 24u * 3u * 64u);
  std::vector<double> values(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    values[k] = flux(points[k], ids[k]);
  ThermalSolver::Loads by_table;
  by_table.flux_at_points = &values;
  for (unsigned n = 0; n < 3; ++n) {
    callback.solver->advance(n * 0.01, 0.01, by_callback);
    tabulated.solver->advance(n * 0.01, 0.01, by_table);
  }
  EXPECT_GT(callback.solver->energy().heat_in, 0.0);
  EXPECT_NEAR(tabulated.solver->energy().heat_in, callback.solver->energy().heat_in,
              1e-12 * callback.solver->energy().heat_in);
  EXPECT_NEAR(tabulated.solver->max_temperature(), callback.solver->max_temperature(), 1e-10);
  EXPECT_NEAR(tabulated.solver->min_temperature(), callback.solver->min_temperature(), 1e-10);
}

TEST(FluxTabulation, WrongNumberOfTabulatedValuesIsAnErrorNamingBothCounts) {
  SmallDisc s;
  const std::size_t n = s.solver->flux_quadrature_points().size();
  std::vector<double> values(n - 1, 1.0);
  ThermalSolver::Loads loads;
  loads.flux_at_points = &values;
  try {
    s.solver->advance(0.0, 0.01, loads);
    FAIL() << "expected an InputError";
  } catch (const common::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::to_string(n - 1) + " flux values"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(n) + " quadrature points"), std::string::npos) << what;
  }
}
