# One executable per tests/test_*.cpp, all sharing one doctest main.
find_package(doctest REQUIRED)
add_library(kinsph_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(kinsph_doctest_main PUBLIC doctest::doctest)

file(GLOB KINSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS KINSPH_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE kinsph::kinsph kinsph_doctest_main kinsph_warnings)
  target_compile_definitions(${name} PRIVATE KINSPH_BINARY_DIR="${PROJECT_BINARY_DIR}"
                             KINSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" TIMEOUT 600)
endforeach()

# The installed package must be usable from an outside project.
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND} -DKINSPH_BUILD=${PROJECT_BINARY_DIR}
          -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600)

# The CLI tests run the kinsph binary itself.
foreach(cli_test test_cli test_couette_cli test_reproduce_cli test_reproduce_output test_kill_restart test_checkpoint)
  if(TARGET kinsph_cli AND TARGET ${cli_test})
    add_dependencies(${cli_test} kinsph_cli)
  endif()
endforeach()

# Distributed ensembles under mpirun (only with -DKINSPH_MPI=ON).
if(KINSPH_MPI)
  add_subdirectory(mpi)
endif()
