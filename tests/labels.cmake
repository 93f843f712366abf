# CTest labels of the discovered GoogleTest tests (read by CTest after each suite's discovered
# test list; tests/CMakeLists.txt appends it to TEST_INCLUDE_FILES). Expects _suite (e.g.
# judder_tests) and _tests (its test names).
#
#   ctest -L unit          one function or object, no whole command: the quick check
#   ctest -L verification  against an exact solution, a closed form, an observed order or a
#                          published/hand value (may overlap with unit)
#   ctest -L integration   a whole command (the executable, or a command function in-process)
#   ctest -L slow          >= 10 s on the 2-core reference machine (tests/slow_tests.txt)
#   ctest -L mpi           several MPI ranks
#   ctest -L <stage>       common, mesher, fe_thermal, judder, closeloop, pipeline
#
# A test is `unit` when it is none of integration, slow, mpi.
string(REGEX REPLACE "_tests$" "" _stage "${_suite}")
set(_integration_suites
  JudderCommand MeshCommand ThermalCommand SynthCommand PipelineRun PipelineSweep PipelineScripts
  Hardening HostileRuns Determinism CloseLoop CloseLoopBadInput CloseLoopThermal CloseLoopExample
  AnalysisCompareCommand AnalysisRunFigures Checkpoint CheckpointResume Monotonicity Interruption
  Children CommandLine CliInputChecks TeiCommand TeiExecutable StageApiRun ThermalParaView
  PipelineTwoWay PadExpansionStop MeasuredInputCommands Probe3Commands
  ThirdProbe ThirdProbeThermal Probe4Commands Probe5Commands SixthProbe HistoryStopSettings
  SeventhProbe Probe7Commands)
set(_verification_suites HeatConduction Thermoelasticity Rodas3)
set(_verification_words
  "Exact|Analytic|ClosedForm|Closed|Converges|ObservedOrder|Nafems|SemiInfinite|Matches|Reproduces|Conserv|FiniteDifferences|SecondOrderAccurate|HandValues|Formula")
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/slow_tests.txt" _slow REGEX "^[^#]")
foreach(_t IN LISTS _tests)
  set(_labels ${_stage})
  string(REGEX REPLACE "^([A-Za-z0-9_]+/)?([A-Za-z0-9_]+)\\..*" "\\2" _s "${_t}")
  set(_plain TRUE)
  # list(FIND), not if(IN_LIST): a CTest script runs without the project's policies
  list(FIND _integration_suites "${_s}" _i)
  list(FIND _slow "${_t}" _k)
  list(FIND _verification_suites "${_s}" _v)
  if(_i GREATER -1)
    list(APPEND _labels integration)
    set(_plain FALSE)
  endif()
  if(_k GREATER -1)
    list(APPEND _labels slow)
    set(_plain FALSE)
  endif()
  if(_t MATCHES "Mpi|MPI")
    list(APPEND _labels mpi)
    set(_plain FALSE)
  endif()
  if(_plain)
    list(APPEND _labels unit)
  endif()
  if(_v GREATER -1 OR _t MATCHES "${_verification_words}")
    list(APPEND _labels verification)
  endif()
  set_tests_properties("${_t}" PROPERTIES LABELS "${_labels}")
  # Its run folder is read by the Python tests (tests/CMakeLists.txt).
  if(_t STREQUAL "PipelineRun.WholeChainOnCoarseMeshAndShortStopWritesEveryStageWithPlausibleFigures")
    set_tests_properties("${_t}" PROPERTIES FIXTURES_SETUP pipeline_smoke_run)
  endif()
endforeach()
