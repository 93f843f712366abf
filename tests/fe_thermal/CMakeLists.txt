brake_add_test_suite(fe_thermal_tests fe_thermal)
# The serial-vs-MPI test runs `mpiexec -np 2 brake-judder thermal`: locate mpiexec (the one
# deal.II was configured with when find_package(MPI) does not report it).
if(TARGET fe_thermal_tests)
  find_package(MPI QUIET COMPONENTS C)
  set(_mpiexec "${MPIEXEC_EXECUTABLE}")
  if(NOT _mpiexec)
    find_program(_mpiexec NAMES mpiexec mpirun)
  endif()
  if(_mpiexec)
    target_compile_definitions(fe_thermal_tests PRIVATE BRAKE_MPIEXEC="${_mpiexec}")
  endif()
endif()
