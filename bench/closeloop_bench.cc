// Wall-clock and CPU of `brake-judder close-loop` on the shipped example run
// closeloop/examples/synthetic-stop-45bar-1200rpm/ (the paper's 45 bar / 1200 rpm stop with the
// FE's T-M in the data, baseline without T-M; issue 6's benchmark: default resolution, target
// under 15 minutes on the 2-core machine, and the `--fast` screening mode). Every candidate of
// the library, as a user would run it; no figures (the Python plotting is not the loop's cost).
// Not a test: run it as bench/bench_closeloop (--benchmark_filter=Fast for the screening mode
// alone); docs/closeloop-example.md records the figures.
//
// Counters: judder runs of the forward model, the feature excess before / after, the fitted
// amplitude of thermo_mechanical_dtv (0 if not added), number of effects added; the label is
// the loop's verdict. CPU time is the process's (MeasureProcessCPUTime), wall time the real one.
#include "closeloop/close_loop_command.h"

#include "mpi_benchmark_main.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

static void run_close_loop(benchmark::State& state, bool fast) {
  const fs::path run =
      fs::path(BRAKE_SOURCE_DIR) / "closeloop" / "examples" / "synthetic-stop-45bar-1200rpm";
  const fs::path out = fs::temp_directory_path() / (fast ? "brake-judder-bench-close-loop-fast"
                                                         : "brake-judder-bench-close-loop");
  for (auto _ : state) {
    fs::remove_all(out);
    std::vector<std::string> args = {run.string(), "--output", out.string(),
                                     "--quiet",    "--set",    "Close loop/Plots=false"};
    if (fast)
      args.push_back("--fast");
    int status = 1;
    std::string error = "close-loop returned a non-zero status";
    try {
      status = closeloop::close_loop_command(args);
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (status != 0) {
      state.SkipWithError(error.c_str());
      break;
    }
    std::ifstream in(out / "summary.json");
    nlohmann::json j;
    in >> j;
    state.counters["judder runs"] = j["judder_runs"].get<double>();
    state.counters["excess before"] = j["excess_before"].get<double>();
    state.counters["excess after"] = j["excess_after"].get<double>();
    state.counters["effects added"] = static_cast<double>(j["added"].size());
    double amplitude = 0;
    for (const auto& e : j["added"])
      if (e["effect"] == "thermo_mechanical_dtv")
        amplitude = e["parameters"]["dtvT_2nd_order_amplitude"]["value"].get<double>();
    state.counters["A [um]"] = amplitude;
    state.SetLabel(j["verdict"].get<std::string>());
  }
}

static void BM_CloseLoopDefault(benchmark::State& state) {
  run_close_loop(state, false);
}
static void BM_CloseLoopFast(benchmark::State& state) {
  run_close_loop(state, true);
}

BENCHMARK(BM_CloseLoopFast)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_CloseLoopDefault)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

BRAKE_MPI_BENCHMARK_MAIN()
