// Speed and memory of the thermo-mechanical FE stage (docs/fe_thermal.md, "Large meshes"):
//
//  - BM_StopStep/<2 x refinement>/<solver>: wall time per step of the T-M stop on the default
//    disc (the mesher's defaults, the pipeline's calibrated DTV0) at the refinement factor
//    arg0 / 2 (2 = the default mesh; 3, 4, 6 = 1.5, 2, 3 times every division count), with the
//    mechanics solved every step (10 ms rows, as the default run) by the direct MUMPS solver
//    (solver 0) or CG + ML AMG (1). The per-step figure is the difference of a 30-step and a
//    10-step run divided by 20: set-up, factorisation and the first solves (no history for the
//    CG initial guess) are excluded. Counters: unknowns, s per step and per phase, CG iterations
//    per mechanics solve, peak resident memory summed over the ranks, MPI ranks.
//  - BM_DefaultStop: the whole default stop (6.15 s, 615 rows) on the default mesh.
//
// MPI: run under `mpiexec -np N`; rank 0 reports (the other ranks run silently).
// bench/thermal_bench.sh runs every size in its own process (the memory counter is a peak)
// and writes the JSON that docs/fe_thermal.md quotes.
#include "common/face_runout.h"
#include "fe_thermal/thermal_problem.h"
#include "mesher/disc_geometry.h"
#include "mesher/disc_mesh_builder.h"
#include "mesher/mesh_writers.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <sys/resource.h>

using namespace fe_thermal;
namespace fs = std::filesystem;

namespace {

// The default disc at a refinement factor, written once per process (rank 0) as MSH.
fs::path default_disc(double refinement) {
  static std::map<double, fs::path> files;
  auto it = files.find(refinement);
  if (it != files.end())
    return it->second;
  const fs::path file = fs::temp_directory_path() / "bench_thermal" /
                        ("disc_r" + std::to_string(refinement) + ".msh");
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0) {
    fs::create_directories(file.parent_path());
    mesher::DiscGeometry g;
    g.refinement = refinement;
    const auto runout =
        common::FaceRunout::from_dtv_harmonics(common::parse_harmonics("2:46:0", "DTV0"));
    mesher::write_msh(mesher::build_disc_mesh(g, runout), file);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  files[refinement] = file;
  return file;
}

ThermalRunSummary run(const fs::path& mesh, const std::string& solver, double end_time) {
  dealii::ParameterHandler prm;
  ThermalProblem::declare_parameters(prm);
  prm.enter_subsection("Time stepping");
  prm.set("End time", end_time);
  prm.leave_subsection();
  prm.enter_subsection("Mechanics");
  prm.set("Solver", solver);
  prm.leave_subsection();
  prm.enter_subsection("Output");
  prm.set("ParaView interval", "0");
  prm.leave_subsection();
  prm.enter_subsection("Checkpoint");
  prm.set("Interval", "0");
  prm.leave_subsection();
  ThermalProblem problem(prm, MPI_COMM_WORLD);
  problem.set_mesh_file(mesh);
  problem.set_output_folder(fs::temp_directory_path() / "bench_thermal" / "out");
  problem.set_quiet(true);
  return problem.run();
}

double peak_memory_MB_all_ranks() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return dealii::Utilities::MPI::sum(u.ru_maxrss / 1024.0, MPI_COMM_WORLD);
}

void BM_StopStep(benchmark::State& state) {
  const double refinement = state.range(0) / 2.0;
  const std::string solver = state.range(1) == 0 ? "direct" : "cg-amg";
  const fs::path mesh = default_disc(refinement);
  ThermalRunSummary s10, s30;
  for (auto _ : state) {
    s10 = run(mesh, solver, 0.10);
    s30 = run(mesh, solver, 0.30);
  }
  const double n = s30.n_steps - s10.n_steps;
  const auto per_step = [&](double a30, double a10) { return (a30 - a10) / n; };
  state.counters["refinement"] = refinement;
  state.counters["thermal_dofs"] = s30.n_thermal_dofs;
  state.counters["mechanical_dofs"] = s30.n_mechanical_dofs;
  state.counters["dofs"] = s30.n_thermal_dofs + s30.n_mechanical_dofs;
  state.counters["mpi_ranks"] = s30.n_mpi_ranks;
  const double wall10 = s10.wall_time_s - s10.setup_s, wall30 = s30.wall_time_s - s30.setup_s;
  state.counters["s_per_step"] = per_step(wall30, wall10);
  state.counters["heat_s_per_step"] = per_step(s30.heat_s, s10.heat_s);
  state.counters["mechanics_s_per_step"] = per_step(s30.mechanics_s, s10.mechanics_s);
  state.counters["sweep_s_per_step"] = per_step(s30.pad_sweep_s, s10.pad_sweep_s);
  state.counters["rows_s_per_step"] = per_step(s30.rows_s, s10.rows_s);
  state.counters["setup_s"] = s30.setup_s;
  state.counters["cg_iterations_per_mechanics_solve"] =
      double(s30.n_mechanics_iterations - s10.n_mechanics_iterations) /
      double(s30.n_mechanics_solves - s10.n_mechanics_solves);
  state.counters["heat_iterations_per_step"] =
      double(s30.n_heat_iterations - s10.n_heat_iterations) / n;
  state.counters["peak_memory_MB"] = peak_memory_MB_all_ranks();
}
BENCHMARK(BM_StopStep)
    ->ArgNames({"refinement_x2", "cg_amg"})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({3, 0})
    ->Args({3, 1})
    ->Args({4, 0})
    ->Args({4, 1})
    ->Args({6, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BM_DefaultStop(benchmark::State& state) {
  const fs::path mesh = default_disc(1.0);
  ThermalRunSummary s;
  for (auto _ : state)
    s = run(mesh, "direct", 6.15);
  state.counters["thermal_dofs"] = s.n_thermal_dofs;
  state.counters["mechanical_dofs"] = s.n_mechanical_dofs;
  state.counters["peak_T_C"] = s.peak_surface_temperature_C;
  state.counters["wall_s"] = s.wall_time_s;
  state.counters["cpu_s"] = s.cpu_time_s;
  state.counters["setup_s"] = s.setup_s;
  state.counters["heat_s"] = s.heat_s;
  state.counters["mechanics_s"] = s.mechanics_s;
  state.counters["sweep_s"] = s.pad_sweep_s;
  state.counters["peak_memory_MB"] = peak_memory_MB_all_ranks();
}
BENCHMARK(BM_DefaultStop)->Unit(benchmark::kSecond)->Iterations(1);

// Rank 0 reports; the other ranks run the same benchmarks (collective FE work) silently.
class SilentReporter : public benchmark::BenchmarkReporter {
public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>&) override {}
};

} // namespace

int main(int argc, char** argv) {
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Only rank 0 may open --benchmark_out (another rank would truncate the file rank 0 writes).
  std::vector<char*> args(argv, argv + argc);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    args.erase(std::remove_if(
                   args.begin() + 1, args.end(),
                   [](const char* a) { return std::string(a).rfind("--benchmark_out", 0) == 0; }),
               args.end());
  int n_args = static_cast<int>(args.size());
  benchmark::Initialize(&n_args, args.data());
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    SilentReporter silent;
    benchmark::RunSpecifiedBenchmarks(&silent, &silent);
  }
  benchmark::Shutdown();
  return 0;
}
