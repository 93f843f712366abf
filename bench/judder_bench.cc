// Speed of the judder model: the whole default stop (paper case, 45 bar, 1200 rpm -> standstill,
// 2 kHz output) on one core. Goal: < 1 s wall-clock in a Release build (docs/judder.md).
#include "common/parameters.h"
#include "judder/judder_parameters.h"
#include "judder/judder_simulation.h"

#include <benchmark/benchmark.h>

#include <deal.II/base/parameter_handler.h>

namespace {

judder::JudderRunParameters default_parameters() {
  dealii::ParameterHandler prm;
  judder::JudderRunParameters::declare(prm);
  auto p = judder::JudderRunParameters::parse(prm);
  p.quiet = true;
  return p;
}

void BM_DefaultStop(benchmark::State& state) {
  const auto p = default_parameters();
  const judder::JudderSimulation sim(p, judder::make_excitation(p));
  std::size_t steps = 0;
  double stop = 0;
  for (auto _ : state) {
    const auto run = sim.run();
    steps = run.n_steps;
    stop = run.stop_time_s;
    benchmark::DoNotOptimize(run.series.pressure_bar.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["stop_time_s"] = stop;
}
BENCHMARK(BM_DefaultStop)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ModelRhs(benchmark::State& state) {
  const auto p = default_parameters();
  const judder::JudderSimulation sim(p, judder::make_excitation(p));
  const auto x = sim.initial_state();
  judder::JudderModel::Vector f;
  for (auto _ : state) {
    sim.model().rhs(0.1, x, f);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_ModelRhs);

void BM_ModelJacobian(benchmark::State& state) {
  const auto p = default_parameters();
  const judder::JudderSimulation sim(p, judder::make_excitation(p));
  const auto x = sim.initial_state();
  judder::JudderModel::Matrix J;
  for (auto _ : state) {
    sim.model().jacobian(0.1, x, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_ModelJacobian);

} // namespace

BENCHMARK_MAIN();
