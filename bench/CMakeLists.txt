# One Google Benchmark program per bench/bench_*.cpp.
find_package(benchmark REQUIRED)
file(GLOB KINSPH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
# bench_highway (Google Highway against the hand-written pair sums) only where libhwy-dev is
# installed: the library does not use Highway (docs/benchmarks.md says why).
find_path(KINSPH_HWY_INCLUDE hwy/highway.h)
find_library(KINSPH_HWY_LIBRARY hwy)
foreach(src IN LISTS KINSPH_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "bench_highway" AND NOT (KINSPH_HWY_INCLUDE AND KINSPH_HWY_LIBRARY))
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE kinsph::kinsph kinsph_warnings benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
if(TARGET bench_highway)
  target_include_directories(bench_highway SYSTEM PRIVATE ${KINSPH_HWY_INCLUDE})
  target_link_libraries(bench_highway PRIVATE ${KINSPH_HWY_LIBRARY})
endif()

# The time-to-accuracy driver of docs/benchmarks.md (a plain program that times whole runs).
add_subdirectory(time_to_accuracy)
# The measurement of the --accuracy preset's error-model constants (docs/accuracy.md).
add_subdirectory(accuracy_model)
