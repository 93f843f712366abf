// Wall-clock and CPU of `brake-judder close-loop` on data its own model did not make (issue 15's
// benchmark): a 600 rpm / 45 bar stop from a discrepant rig (Discrepant truth/Seed=3: friction
// law read against another velocity, stiffness, mass and inertia spread) with an undeclared
// 2nd-order T-M DTV growth of 15 um, and a 3-run campaign of one discrepant rig (seed 5) with
// friction fade 1.2e-3 /K (stops at 300 and 450 rpm from 50 C and at 300 rpm from 150 C). Every
// candidate of the library, as a user would run it, default resolution and `--fast`; no figures.
// The runs are made by `brake-judder synth` once per process (not timed). Not a test: run
// bench/bench_closeloop (--benchmark_filter=Fast for the screening mode alone);
// docs/closeloop.md ("Cost") records the figures. Target (issue 15): default <= 10 min, --fast
// <= 2 min on the 2-core machine.
//
// Counters: judder runs and wall seconds per phase (calibration, screening, validation, final
// fit), the feature excess of the default, calibrated and final model, effects added; the label
// is the loop's verdict. CPU time is the process's (MeasureProcessCPUTime).
#include "closeloop/close_loop_command.h"
#include "closeloop/synth_command.h"

#include "mpi_benchmark_main.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path work = fs::temp_directory_path() / "brake-judder-bench-close-loop";

// A synthetic run folder (made once per process).
fs::path synth(const std::string& name, const std::vector<std::string>& settings) {
  const fs::path dir = work / name;
  if (fs::exists(dir / "run.json"))
    return dir;
  std::vector<std::string> args = {"--output", dir.string(), "--quiet", "--set",
                                   "Measured run/Name=" + name};
  for (const auto& s : settings)
    args.push_back("--set"), args.push_back(s);
  if (closeloop::synth_command(args) != 0)
    throw std::runtime_error("synth failed for " + name);
  return dir;
}

std::vector<fs::path> single_run() {
  return {synth("discrepant-tm", {"Discrepant truth/Seed=3", "Stop/Initial speed=600",
                                  "Measured run/Tail after standstill=0.2",
                                  "Effects/Thermo-mechanical DTV/Amplitude=15"})};
}

std::vector<fs::path> campaign() {
  const std::vector<std::string> common = {"Discrepant truth/Seed=5",
                                           "Measured run/Tail after standstill=0.2",
                                           "Effects/Friction fade/Coefficient=1.2e-3"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), common.begin(), common.end());
    return extra;
  };
  return {
      synth("fade-300", with({"Stop/Initial speed=300"})),
      synth("fade-450", with({"Stop/Initial speed=450"})),
      synth("fade-300-hot", with({"Stop/Initial speed=300", "Stop/Initial disc temperature=150"}))};
}

void run_close_loop(benchmark::State& state,
                    const std::vector<fs::path>& runs,
                    bool fast,
                    const std::string& tag) {
  const fs::path out = work / (tag + (fast ? "-fast" : "-default"));
  for (auto _ : state) {
    fs::remove_all(out);
    std::vector<std::string> args;
    for (const auto& r : runs)
      args.push_back(r.string());
    // (a std::vector<std::string>: a const char* of out.string() would dangle)
    for (const std::string& a : std::vector<std::string>{"--output", out.string(), "--quiet",
                                                         "--set", "Close loop/Plots=false"})
      args.push_back(a);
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
    for (const char* phase : {"calibration", "screening", "validation", "final_fit"}) {
      state.counters[std::string(phase) + " runs"] = j["cost"][phase]["judder_runs"].get<double>();
      state.counters[std::string(phase) + " s"] = j["cost"][phase]["wall_time_s"].get<double>();
    }
    state.counters["excess default"] = j["excess_default"].get<double>();
    state.counters["excess before"] = j["excess_before"].get<double>();
    state.counters["excess after"] = j["excess_after"].get<double>();
    state.counters["effects added"] = static_cast<double>(j["added"].size());
    state.SetLabel(j["verdict"].get<std::string>().substr(0, 120));
  }
}

void BM_DiscrepantRunFast(benchmark::State& state) {
  run_close_loop(state, single_run(), true, "single");
}
void BM_DiscrepantRunDefault(benchmark::State& state) {
  run_close_loop(state, single_run(), false, "single");
}
void BM_CampaignFast(benchmark::State& state) {
  run_close_loop(state, campaign(), true, "campaign");
}
void BM_CampaignDefault(benchmark::State& state) {
  run_close_loop(state, campaign(), false, "campaign");
}

} // namespace

BENCHMARK(BM_DiscrepantRunFast)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_CampaignFast)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_DiscrepantRunDefault)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_CampaignDefault)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

BRAKE_MPI_BENCHMARK_MAIN()
