# brake-judder: thermo-mechanical disc-brake judder simulation.
#
# The folders are the data's path: mesher -> fe_thermal -> judder -> pipeline. Each stage is a
# library of the same name; `common` holds only what two stages exchange (file formats, mesh ids,
# error types, parameter helpers). Dependencies point one way: pipeline uses the stages, no stage
# includes another stage's headers.
cmake_minimum_required(VERSION 3.18)

find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

project(brake_judder VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Hardening builds (docs/hardening.md). Both keep the Release optimisation and add debug info.
#  BRAKE_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every target of the project
#                  (scripts/test.sh --sanitize runs the whole suite so).
#  BRAKE_FUZZ:     clang only: the fuzz/ harnesses link against libFuzzer; the project's code is
#                  instrumented for coverage and built with both sanitizers (scripts/fuzz.sh).
option(BRAKE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(BRAKE_FUZZ "Build the fuzz harnesses against libFuzzer (clang)" OFF)
if(BRAKE_SANITIZE OR BRAKE_FUZZ)
  set(_san -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  if(BRAKE_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "BRAKE_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
    endif()
    list(APPEND _san -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${_san})
  add_link_options(-fsanitize=address,undefined)
endif()

# BUILD_TESTING=OFF builds only the tool and its libraries (no GoogleTest needed).
option(BUILD_TESTING "Build the test suite (needs GoogleTest)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()
find_package(benchmark QUIET)

include(GNUInstallDirs)
# Helper: a stage library made of every .cc in <dir>/src, public headers in <dir>/include;
# installed with its headers and exported as brake_judder::<name> (cmake/brake_judderConfig.cmake).
function(brake_add_stage_library name)
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
  add_library(${name} STATIC ${_src})
  add_library(brake_judder::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  deal_ii_setup_target(${name})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  install(TARGETS ${name} EXPORT brake_judderTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(common)
add_subdirectory(mesher)
add_subdirectory(fe_thermal)
add_subdirectory(judder)
add_subdirectory(closeloop)
add_subdirectory(pipeline)

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BUILD_TESTING OR BRAKE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()

# Installation: bin/brake-judder, the stage libraries and their headers, the python scripts the
# commands run (share/brake-judder, where the installed executable looks for them; beside them
# brake_judder_results.py, the pandas loader of a results folder for users), and a CMake
# package: find_package(brake_judder) gives brake_judder::{brake_common, mesher, fe_thermal,
# judder, closeloop, pipeline} to a user's own program (tests/consumer is such a program).
install(FILES judder/scripts/plot_judder.py closeloop/scripts/plot_close_loop.py
              pipeline/scripts/plot_report.py pipeline/scripts/render_views.py
              fe_thermal/scripts/plot_thermal_results.py scripts/brake_judder_results.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/brake-judder)
install(EXPORT brake_judderTargets NAMESPACE brake_judder::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brake_judder)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/brake_judderConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/brake_judderConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brake_judder)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/brake_judderConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/brake_judderConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/brake_judderConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brake_judder)
