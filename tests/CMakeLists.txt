# One executable per tests/test_*.cpp, all sharing one doctest main.
find_package(doctest REQUIRED)
add_library(kinsph_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(kinsph_doctest_main PUBLIC doctest::doctest)

# Each test links the highest layer its source (and the test headers it includes) reaches, so a
# build of a few tests compiles only the layers they need: the aarch64 job under qemu builds the
# kernel tests without the solvers (.ci/aarch64).
function(kinsph_test_library src out)
  file(READ ${src} text)
  string(REGEX MATCHALL "#include \"(tests/)?[a-z_]+\\.hpp\"" locals "${text}")
  foreach(inc IN LISTS locals)
    string(REGEX REPLACE "#include \"(tests/)?([a-z_]+\\.hpp)\"" "\\2" header "${inc}")
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${header})
      file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${header} more)
      string(APPEND text "${more}")
    endif()
  endforeach()
  if(text MATCHES "kinsph/solvers/|kinsph/kinsph\\.hpp|kinsph/version\\.hpp|\"tools/|\"python/")
    set(${out} kinsph::kinsph PARENT_SCOPE)
  elseif(text MATCHES "kinsph/kernels/")
    set(${out} kinsph_kernels PARENT_SCOPE)
  elseif(text MATCHES "kinsph/search/")
    set(${out} kinsph_search PARENT_SCOPE)
  else()
    set(${out} kinsph_core PARENT_SCOPE)
  endif()
endfunction()

file(GLOB KINSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS KINSPH_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  kinsph_test_library(${src} layer)
  target_link_libraries(${name} PRIVATE ${layer} kinsph_doctest_main kinsph_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # "tests/..." and "tools/..."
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
# The example of examples/find_package, built and run the way its README line says.
add_test(NAME example_find_package
  COMMAND ${CMAKE_COMMAND} -DKINSPH_BUILD=${PROJECT_BINARY_DIR}
          -DCONSUMER_SRC=${PROJECT_SOURCE_DIR}/examples/find_package -DCONSUMER_EXE=stress_series
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example_work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(example_find_package PROPERTIES TIMEOUT 600)

# The CLI tests run the kinsph binary itself.
foreach(cli_test test_cli test_cli_defaults test_cli_outputs test_cli_options test_cli_terminal test_couette_cli test_reproduce_cli test_reproduce_output test_kill_restart test_checkpoint
                 test_closure_cli test_cli_accuracy test_cli_extrapolate)
  if(TARGET kinsph_cli AND TARGET ${cli_test})
    add_dependencies(${cli_test} kinsph_cli)
  endif()
endforeach()

# Distributed ensembles under mpirun (only with -DKINSPH_MPI=ON).
if(KINSPH_MPI)
  add_subdirectory(mpi)
endif()

# The layering rule (core <- search <- kernels <- solvers) over every source, and a test of that
# test: a tree whose core includes a kernel header must be refused.
add_test(NAME layering_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.cmake)
add_test(NAME layering_refuses_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layering/upward_include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.cmake)
set_tests_properties(layering_refuses_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "includes \"kinsph/kernels/kernel_kind.hpp\", a header of layer kernels above core")
