# libFuzzer targets (KINSPH_FUZZ=ON, clang only): the TOML option reader and the checkpoint
# reader, built with ASan + UBSan. Run: ./fuzz_checkpoint -max_total_time=60 corpus/
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KINSPH_FUZZ=ON needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(tomlplusplus REQUIRED)
set(KINSPH_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

# The option table's defaults are the solvers' own (solver_factory.cpp), hence the library.
add_executable(fuzz_toml_options fuzz_toml_options.cpp ${PROJECT_SOURCE_DIR}/tools/options.cpp
               ${PROJECT_SOURCE_DIR}/tools/option_table.cpp ${PROJECT_SOURCE_DIR}/tools/value_checks.cpp
               ${PROJECT_SOURCE_DIR}/tools/solver_factory.cpp)
target_link_libraries(fuzz_toml_options PRIVATE tomlplusplus::tomlplusplus kinsph::kinsph)

# The reader's own sources only (no OpenMP/TBB/Eigen): a small, fast, fully instrumented target.
add_executable(fuzz_checkpoint fuzz_checkpoint.cpp ${PROJECT_SOURCE_DIR}/solvers/io/checkpoint_file.cpp
               ${PROJECT_SOURCE_DIR}/solvers/io/crc32.cpp)

foreach(t fuzz_toml_options fuzz_checkpoint)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR} ${KINSPH_BUILD_INCLUDE})
  target_compile_options(${t} PRIVATE ${KINSPH_FUZZ_FLAGS} -Wall -Wextra -Wpedantic -Werror)
  target_link_options(${t} PRIVATE ${KINSPH_FUZZ_FLAGS})
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
