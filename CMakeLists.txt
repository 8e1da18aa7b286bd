cmake_minimum_required(VERSION 3.25)
project(kinsph VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "SPH on the unit sphere for the Doi kinetic theory of rigid-rod polymers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KINSPH_NATIVE "Compile for this machine's CPU (-march=native)" OFF)
option(KINSPH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(KINSPH_BUILD_TESTS "Build the doctest suite" ON)
option(KINSPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(KINSPH_BUILD_TOOLS "Build the kinsph command" ON)
option(KINSPH_FUZZ "Build the libFuzzer targets of tools/fuzz (clang only)" OFF)
option(KINSPH_MPI "Build the MPI layer (solvers/mpi, header-only: target kinsph::mpi) and its mpirun tests" OFF)
include(cmake/kinsph_python.cmake)  # KINSPH_PYTHON: on by default when pybind11 and Python are found

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(TBB REQUIRED)

# Flags for the project's own code only (never leaked to consumers).
add_library(kinsph_warnings INTERFACE)
target_compile_options(kinsph_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(KINSPH_NATIVE)
  target_compile_options(kinsph_warnings INTERFACE -march=native)
endif()
if(KINSPH_SANITIZE)
  target_compile_options(kinsph_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(kinsph_warnings INTERFACE -fsanitize=address,undefined)
  # Instrumented loops at -O1 often cannot take `omp simd`; clang says so as a -Werror warning.
  # Speed is not what a sanitized build is for.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(kinsph_warnings INTERFACE -Wno-pass-failed)
  endif()
endif()

# Release flags are CMake's own for the compiler (-O3 -DNDEBUG for GCC and Clang); the project's
# flags go on its targets through kinsph_warnings.

# Headers are included as "kinsph/<layer>/<file>.hpp" in the build tree as once installed, so a
# user's own core/flow.hpp can never be picked up instead. The build tree gets that prefix from
# links to the source folders, beside the generated version header.
set(KINSPH_LAYERS core search kernels solvers)
set(KINSPH_BUILD_INCLUDE ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${KINSPH_BUILD_INCLUDE}/kinsph)
foreach(layer IN LISTS KINSPH_LAYERS)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${layer} ${KINSPH_BUILD_INCLUDE}/kinsph/${layer} SYMBOLIC)
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/kinsph.hpp ${KINSPH_BUILD_INCLUDE}/kinsph/kinsph.hpp SYMBOLIC)
configure_file(cmake/version.hpp.in ${KINSPH_BUILD_INCLUDE}/kinsph/version.hpp @ONLY)

# One static library per layer, each linking only the one below: core <- search <- kernels <-
# solvers. tests/layering checks that no source includes a header of a layer above its own.
set(previous_layer "")
foreach(layer IN LISTS KINSPH_LAYERS)
  file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${layer}/*.cpp)
  add_library(kinsph_${layer} STATIC ${layer_sources})
  add_library(kinsph::${layer} ALIAS kinsph_${layer})
  set_target_properties(kinsph_${layer} PROPERTIES EXPORT_NAME ${layer})
  target_include_directories(kinsph_${layer} PUBLIC
    $<BUILD_INTERFACE:${KINSPH_BUILD_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(kinsph_${layer} PUBLIC cxx_std_20)
  target_link_libraries(kinsph_${layer} PRIVATE $<BUILD_INTERFACE:kinsph_warnings>)
  if(previous_layer)
    target_link_libraries(kinsph_${layer} PUBLIC kinsph_${previous_layer})
  endif()
  set(previous_layer ${layer})
endforeach()
target_link_libraries(kinsph_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX TBB::tbb)

add_library(kinsph INTERFACE)
add_library(kinsph::kinsph ALIAS kinsph)
target_link_libraries(kinsph INTERFACE kinsph_solvers)

# The MPI layer is header-only, so the core library itself never depends on MPI.
if(KINSPH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(kinsph_mpi INTERFACE)
  add_library(kinsph::mpi ALIAS kinsph_mpi)
  target_link_libraries(kinsph_mpi INTERFACE kinsph MPI::MPI_CXX)
endif()

if(KINSPH_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(KINSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KINSPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(KINSPH_FUZZ)
  add_subdirectory(tools/fuzz)
endif()
if(KINSPH_PYTHON)
  add_subdirectory(python)
endif()

# ---- install and package export: find_package(kinsph) + kinsph::kinsph ----
include(CMakePackageConfigHelpers)
install(TARGETS kinsph kinsph_core kinsph_search kinsph_kernels kinsph_solvers EXPORT kinsphTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Public headers only: those reachable by includes from the umbrella header (and the MPI layer's),
# so internals such as kernels/pair_sums_body.hpp stay out of the installed tree.
include(cmake/public_headers.cmake)
kinsph_public_headers(KINSPH_PUBLIC_HEADERS ${PROJECT_SOURCE_DIR} kinsph.hpp solvers/mpi/mpi_ensemble.hpp)
foreach(header IN LISTS KINSPH_PUBLIC_HEADERS)
  get_filename_component(header_dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsph/${header_dir})
endforeach()
install(FILES ${KINSPH_BUILD_INCLUDE}/kinsph/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsph)
install(EXPORT kinsphTargets NAMESPACE kinsph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinsph)
configure_package_config_file(cmake/kinsphConfig.cmake.in
  ${PROJECT_BINARY_DIR}/kinsphConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinsph)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/kinsphConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/kinsphConfig.cmake ${PROJECT_BINARY_DIR}/kinsphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinsph)
