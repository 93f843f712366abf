#pragma once
// main() of the benchmarks whose stages use MPI (the thermal FE, the whole chain, the close-loop
// through the chain's libraries): MPI initialised once around Google Benchmark's runner, which
// BENCHMARK_MAIN() does not do. Use: BRAKE_MPI_BENCHMARK_MAIN() at the end of the file.
#include <benchmark/benchmark.h>
#include <deal.II/base/mpi.h>

#define BRAKE_MPI_BENCHMARK_MAIN()                                                                 \
  int main(int argc, char** argv) {                                                                \
    dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);                                   \
    benchmark::Initialize(&argc, argv);                                                            \
    benchmark::RunSpecifiedBenchmarks();                                                           \
    benchmark::Shutdown();                                                                         \
    return 0;                                                                                      \
  }
