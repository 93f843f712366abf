# One GoogleTest executable per stage: every *_test.cc in tests/<stage>/ (globbed, so that a new
# test file needs no CMake edit). Tests find shared inputs through BRAKE_SOURCE_DIR and the
# executable through BRAKE_JUDDER_EXE. Every test gets CTest labels (tests/labels.cmake): `ctest -L
# unit` is the quick check; integration, verification, slow, mpi and the stage's name select others.
include(GoogleTest)

function(brake_add_test_suite name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  if(NOT _src)
    return()
  endif()
  add_executable(${name} ${_src})
  deal_ii_setup_target(${name})
  target_link_libraries(${name} ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BRAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BRAKE_JUDDER_EXE="$<TARGET_FILE:brake-judder>"
    BRAKE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(${name} brake-judder)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  brake_label_test_suite(${name})
endfunction()

# Labels of a discovered suite, once CTest has read its names (after gtest's own include file).
function(brake_label_test_suite name)
  set(_labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${_labels_file}
       "set(_suite ${name})\nset(_tests \${${name}_TESTS})\ninclude(\"${PROJECT_SOURCE_DIR}/tests/labels.cmake\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_labels_file})
endfunction()

add_subdirectory(common)
add_subdirectory(mesher)
add_subdirectory(fe_thermal)
add_subdirectory(judder)
add_subdirectory(closeloop)
add_subdirectory(pipeline)

# The project as a library: install into a temporary prefix, build a user's program against the
# installed package, run it and the installed executable (tests/consumer).
add_test(NAME Install.UserProgramBuiltOnTheInstalledPackageMatchesTheSlabSolution
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tmp/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
# Under the sanitizers the install and the consumer's build take 6 min on an idle core (2 min
# plain); CTest's --timeout does not override a test's own TIMEOUT, so the sanitized build sets it.
if(BRAKE_SANITIZE)
  set(_install_timeout 3600)
else()
  set(_install_timeout 900)
endif()
set_tests_properties(Install.UserProgramBuiltOnTheInstalledPackageMatchesTheSlabSolution PROPERTIES
  LABELS "install;integration;slow" TIMEOUT ${_install_timeout}
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Python users (docs/formats.md): every CSV of the smoke run of `brake-judder run`
# (PipelineRun.WholeChain..., the fixture pipeline_smoke_run set in tests/labels.cmake) loads with
# pandas.read_csv and numpy.genfromtxt without arguments, as its sidecar describes; the loader
# scripts/brake_judder_results.py reads that folder, one stage's folder and the older layout.
# Exit status 77 (pandas missing) is a skip.
set(_smoke_run ${CMAKE_CURRENT_BINARY_DIR}/pipeline/tmp/smoke)
add_test(NAME Python.EveryCsvOfARunLoadsWithPandasAndNumpyAsItsSidecarSays
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_csv_loading.py
                 ${_smoke_run} --expect mesh/face_runout.csv judder/without_tm/timeseries.csv
                 judder/without_tm/analysis/signals.csv judder/without_tm/analysis/revolutions.csv
                 judder/without_tm/analysis/order_map_bpv.csv
                 judder/without_tm/analysis/waterfall_bpv.csv
                 judder/with_tm/timeseries.csv thermal/dtvT.csv thermal/face_displacement.csv
                 thermal/sensors.csv thermal/energy.csv compare/contribution_pressure.csv
                 compare/envelopes_pressure.csv)
add_test(NAME Python.ResultsLoaderReadsARunFolderAStageFolderAndTheOlderLayout
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_results_loader.py
                 ${_smoke_run} ${CMAKE_CURRENT_BINARY_DIR}/tmp/python-loader)
set_tests_properties(Python.EveryCsvOfARunLoadsWithPandasAndNumpyAsItsSidecarSays
                     Python.ResultsLoaderReadsARunFolderAStageFolderAndTheOlderLayout PROPERTIES
  LABELS "python;pipeline;integration" FIXTURES_REQUIRED pipeline_smoke_run SKIP_RETURN_CODE 77
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/scripts;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120)
