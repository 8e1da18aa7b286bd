# One doctest program, run under mpirun with 1 and with 2 ranks; each run compares the distributed
# result with the whole ensemble computed in one process, bitwise.
add_executable(test_mpi_ensemble test_mpi_ensemble.cpp)
target_link_libraries(test_mpi_ensemble PRIVATE kinsph::mpi doctest::doctest kinsph_warnings)
foreach(np 1 2)
  add_test(NAME mpi_ensemble_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --allow-run-as-root --oversubscribe
                   ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_mpi_ensemble> ${MPIEXEC_POSTFLAGS})
  # One thread per rank: two ranks already fill a 2-core machine.
  set_tests_properties(mpi_ensemble_np${np} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 300)
endforeach()
