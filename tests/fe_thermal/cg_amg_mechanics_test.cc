// The cg-amg mechanics (CG + ML smoothed-aggregation AMG with the rigid-body near null space and
// the projected initial guess) against the direct MUMPS solution on the mesher's default
// ventilated disc (thin plates, vanes, hat: the geometry where an AMG without the rotations or
// with a poor aggregation needs ~100x the iterations). The truth is the direct factorisation of
// the same matrices, so this proves the iterative path solves the same system to its tolerance
// (not the physics: thermoelastic_verification_test.cc does that against exact solutions).
#include "common/mesh_ids.h"
#include "fe_thermal/thermal_solver.h"
#include "fe_thermal/thermoelastic_solver.h"

#include <deal.II/base/function.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include <sys/wait.h>

using namespace dealii;
using namespace fe_thermal;
namespace fs = std::filesystem;

namespace {

// A hot band on both friction faces whose circumferential pattern rotates with k (a stop's
// temperature field seen at successive outputs), above a 50 C disc.
class BandTemperature : public Function<3> {
public:
  explicit BandTemperature(double k)
      : k_(k) {}
  double value(const Point<3>& p, unsigned) const override {
    const double r = std::hypot(p[0], p[1]), phi = std::atan2(p[1], p[0]);
    const double band = std::exp(-std::pow((r - 0.0957) / 0.02, 2));
    return 50.0 + 150.0 * band * (1.0 + 0.2 * std::cos(2 * phi - 0.3 * k_)) + 2000.0 * p[2] * p[2];
  }

private:
  double k_;
};

} // namespace

TEST(CgAmgMechanics, GivesTheDirectDisplacementOnTheVentilatedDiscWithinItsTolerance) {
  const fs::path dir = fs::path(BRAKE_TEST_TMP) / "cg_amg_mechanics";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = std::string(BRAKE_JUDDER_EXE) +
                          " mesh --quiet --set 'Face run-out/DTV harmonics=2:46:0' --output '" +
                          (dir / "mesh").string() + "' > '" + (dir / "mesh.log").string() +
                          "' 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;

  Triangulation<3> tria;
  GridIn<3> grid_in;
  grid_in.attach_triangulation(tria);
  std::ifstream msh(dir / "mesh" / "disc.msh");
  grid_in.read_msh(msh);
  std::map<types::material_id, ThermalMaterial> thermal_materials;
  std::map<types::material_id, ElasticMaterial> elastic_materials;
  for (const auto& cell : tria.active_cell_iterators()) {
    thermal_materials[cell->material_id()] = ThermalMaterial{};
    elastic_materials[cell->material_id()] = ElasticMaterial{};
  }
  ASSERT_EQ(elastic_materials.size(), 5u);
  ThermalSolver thermal(tria, MPI_COMM_WORLD, thermal_materials, {}, {});
  thermal.setup_system();
  ThermoelasticSolver::Supports supports;
  supports.fixed = {mesh_ids::mounting_face};
  ThermoelasticSolver::Settings direct_settings, amg_settings;
  direct_settings.solver = "direct";
  amg_settings.solver = "cg-amg";
  amg_settings.relative_tolerance = 1e-10; // the default Mechanics/Tolerance
  ThermoelasticSolver direct(thermal.dof_handler(), MPI_COMM_WORLD, elastic_materials, supports,
                             direct_settings, 50.0);
  ThermoelasticSolver amg(thermal.dof_handler(), MPI_COMM_WORLD, elastic_materials, supports,
                          amg_settings, 50.0);
  direct.setup_system();
  amg.setup_system();
  ASSERT_GT(amg.dof_handler().n_dofs(), 30000u);

  // Six successive temperature fields: the first solve starts from zero, the later ones from
  // the projection on the previous solutions.
  std::vector<unsigned long> iterations;
  for (unsigned k = 0; k < 6; ++k) {
    thermal.set_initial_temperature(BandTemperature(k));
    direct.solve(thermal.owned_temperature());
    const unsigned long before = amg.n_iterations();
    amg.solve(thermal.owned_temperature());
    iterations.push_back(amg.n_iterations() - before);
    TrilinosWrappers::MPI::Vector difference = amg.owned_displacement();
    difference -= direct.owned_displacement();
    const double scale = direct.owned_displacement().linfty_norm();
    ASSERT_GT(scale, 1e-6); // tens of um: a real load
    // Residual 1e-10 |b|: the error is below cond(K) 1e-10 |u|; measured ~1e-9 |u|.
    EXPECT_LT(difference.linfty_norm(), 1e-7 * scale) << "field " << k;
    std::cout << "field " << k << ": " << iterations.back() << " CG iterations, max |u_amg - "
              << "u_direct| / max |u_direct| = " << difference.linfty_norm() / scale << "\n";
  }
  // The AMG is a good one: from zero to 1e-10 in few iterations (41 measured; with the
  // translations only as the near null space it took ~100x as many), and the projected initial
  // guess saves iterations on every later field.
  EXPECT_LE(iterations[0], 60u);
  for (unsigned k = 1; k < iterations.size(); ++k)
    EXPECT_LT(iterations[k], iterations[0]) << "field " << k;
}
