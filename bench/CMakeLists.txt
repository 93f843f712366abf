# Benchmarks (Google Benchmark): speed goals are measured here, never in tests.
# Each bench/<name>_bench.cc becomes an executable bench_<name>; run scripts/bench.sh for JSON.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(_b ${_benches})
  get_filename_component(_n ${_b} NAME_WE)
  string(REPLACE "_bench" "" _n ${_n})
  add_executable(bench_${_n} ${_b})
  deal_ii_setup_target(bench_${_n})
  target_link_libraries(bench_${_n} pipeline benchmark::benchmark)
  target_compile_definitions(bench_${_n} PRIVATE BRAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(bench_${_n} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
