// Speed and peak memory of the mesher: build the default (paper) disc and its 4x-refined version
// (64x the cells), with the measured example run-out, and write the MSH file.
//   build-*/bench/bench_mesher [--benchmark_format=json]
// Peak memory is the process's maximum resident set size after the run (getrusage), reported
// as the counter peak_rss_MB; run one benchmark per process (--benchmark_filter) for a clean
// per-case figure, since the maximum only grows.
#include "common/face_runout.h"
#include "mesher/disc_geometry.h"
#include "mesher/disc_mesh_builder.h"
#include "mesher/mesh_writers.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <filesystem>

namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0; // Linux: kilobytes
}

void BM_BuildDiscMesh(benchmark::State& state) {
  mesher::DiscGeometry g;
  g.refinement = static_cast<int>(state.range(0));
  const auto runout =
      common::FaceRunout::read_csv(std::string(BRAKE_SOURCE_DIR) + "/meshes/dtv0-example.csv");
  std::size_t n_cells = 0;
  for (auto _ : state) {
    const auto mesh = mesher::build_disc_mesh(g, runout);
    n_cells = mesh.n_cells();
    benchmark::DoNotOptimize(mesh.nodes.data());
  }
  state.counters["cells"] = static_cast<double>(n_cells);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

void BM_BuildAndWriteMsh(benchmark::State& state) {
  mesher::DiscGeometry g;
  g.refinement = static_cast<int>(state.range(0));
  const auto runout =
      common::FaceRunout::read_csv(std::string(BRAKE_SOURCE_DIR) + "/meshes/dtv0-example.csv");
  const auto dir = std::filesystem::temp_directory_path() / "bench_mesher";
  std::filesystem::create_directories(dir);
  for (auto _ : state) {
    const auto mesh = mesher::build_disc_mesh(g, runout);
    mesher::write_msh(mesh, dir / "disc.msh");
  }
  state.counters["peak_rss_MB"] = peak_rss_mb();
  std::filesystem::remove_all(dir);
}

} // namespace

BENCHMARK(BM_BuildDiscMesh)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildAndWriteMsh)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
