cmake_minimum_required(VERSION 3.25)
project(kinsph VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "SPH on the unit sphere for the Doi kinetic theory of rigid-rod polymers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(KINSPH_NATIVE "Compile for this machine's CPU (-march=native)" OFF)
option(KINSPH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(KINSPH_BUILD_TESTS "Build the doctest suite" ON)
option(KINSPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(KINSPH_BUILD_TOOLS "Build the kinsph command" ON)
option(KINSPH_FUZZ "Build the libFuzzer targets of tools/fuzz (clang only)" OFF)
option(KINSPH_MPI "Build the MPI layer (core/mpi, header-only: target kinsph::mpi) and its mpirun tests" OFF)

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
endif()

file(GLOB_RECURSE KINSPH_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/kernels/*.cpp ${PROJECT_SOURCE_DIR}/search/*.cpp)
add_library(kinsph STATIC ${KINSPH_SOURCES})
add_library(kinsph::kinsph ALIAS kinsph)
target_include_directories(kinsph PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/kinsph>)
target_link_libraries(kinsph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX TBB::tbb
                             PRIVATE $<BUILD_INTERFACE:kinsph_warnings>)
target_compile_features(kinsph PUBLIC cxx_std_20)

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

# ---- install and package export: find_package(kinsph) + kinsph::kinsph ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS kinsph EXPORT kinsphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY core kernels search DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsph
        FILES_MATCHING PATTERN "*.hpp")
install(FILES kinsph.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinsph)
install(EXPORT kinsphTargets NAMESPACE kinsph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinsph)
configure_package_config_file(cmake/kinsphConfig.cmake.in
  ${PROJECT_BINARY_DIR}/kinsphConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinsph)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/kinsphConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/kinsphConfig.cmake ${PROJECT_BINARY_DIR}/kinsphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kinsph)
