// Speed of the thermo-mechanical FE stage (docs/fe_thermal.md, "Performance"):
//  - BM_DiscStopStep/<refinements>/<solver>: wall time per thermal step (T-M coupling, the
//    mechanics solved every step as in the default run) on the solid annular test disc
//    (108 x 6 x 4 cells) refined 0, 1, 2 times, with the direct (0) or CG + AMG (1) mechanics;
//    the counters give the number of unknowns, so the growth per unknown can be read off.
//  - BM_DefaultCase: the mesher's coarse paper disc, if BRAKE_THERMAL_BENCH_MESH names it,
//    over the full 6.15 s stop (615 output steps).
#include "fe_thermal/annular_disc.h"
#include "fe_thermal/thermal_problem.h"

#include <deal.II/base/parameter_handler.h>

#include "mpi_benchmark_main.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

using namespace fe_thermal;

namespace {

ThermalRunSummary
run(unsigned refinements, const std::string& solver, double end_time, const char* mesh) {
  dealii::ParameterHandler prm;
  ThermalProblem::declare_parameters(prm);
  prm.enter_subsection("Mesh");
  prm.set("Global refinements", std::to_string(refinements));
  prm.leave_subsection();
  prm.enter_subsection("Time stepping");
  prm.set("End time", end_time);
  prm.leave_subsection();
  prm.enter_subsection("Mechanics");
  prm.set("Solver", solver);
  prm.leave_subsection();
  prm.enter_subsection("Output");
  prm.set("ParaView interval", "0");
  prm.leave_subsection();
  ThermalProblem problem(prm, MPI_COMM_WORLD);
  if (mesh) {
    problem.set_mesh_file(mesh);
  } else {
    AnnularDiscGeometry g;
    g.inner_radius_m = 0.060;
    problem.set_mesh_builder([g](dealii::Triangulation<3>& t) { make_annular_disc(t, g); });
  }
  problem.set_output_folder(std::filesystem::temp_directory_path() / "bench_thermal");
  problem.set_quiet(true);
  return problem.run();
}

void BM_DiscStopStep(benchmark::State& state) {
  const unsigned refinements = static_cast<unsigned>(state.range(0));
  const std::string solver = state.range(1) == 0 ? "direct" : "cg-amg";
  const double end_time = 0.2; // 20 steps
  ThermalRunSummary s;
  for (auto _ : state)
    s = run(refinements, solver, end_time, nullptr);
  state.counters["thermal_dofs"] = s.n_thermal_dofs;
  state.counters["mechanical_dofs"] = s.n_mechanical_dofs;
  state.counters["s_per_step"] = s.wall_time_s / s.n_steps;
  state.counters["cpu_s_per_step"] = s.cpu_time_s / s.n_steps;
  // Where a step's time goes (wall, per step): swept pad contact, heat step, mechanics, rows.
  state.counters["sweep_s_per_step"] = s.pad_sweep_s / s.n_steps;
  state.counters["heat_s_per_step"] = s.heat_s / s.n_steps;
  state.counters["mechanics_s_per_step"] = s.mechanics_s / s.n_steps;
  state.counters["rows_s_per_step"] = s.rows_s / s.n_steps;
}
BENCHMARK(BM_DiscStopStep)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BM_DefaultCase(benchmark::State& state) {
  const char* mesh = std::getenv("BRAKE_THERMAL_BENCH_MESH");
  if (!mesh) {
    state.SkipWithError("set BRAKE_THERMAL_BENCH_MESH to the mesher's disc.msh");
    return;
  }
  ThermalRunSummary s;
  for (auto _ : state)
    s = run(0, "direct", 6.15, mesh);
  state.counters["thermal_dofs"] = s.n_thermal_dofs;
  state.counters["peak_T_C"] = s.peak_surface_temperature_C;
  state.counters["wall_s"] = s.wall_time_s;
  state.counters["cpu_s"] = s.cpu_time_s;
  state.counters["sweep_s"] = s.pad_sweep_s;
}
BENCHMARK(BM_DefaultCase)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace

BRAKE_MPI_BENCHMARK_MAIN()
