# The Python module `kinsph` (pybind11), its pytest suite and the examples' small runs.
# NO_EXTRAS: no LTO (the hot loops are in the static libraries, built without it; LTO only made the
# link serial and slow) and no strip.
pybind11_add_module(kinsph_python MODULE NO_EXTRAS
  src/module.cpp src/errors.cpp src/flows.cpp src/options.cpp src/run_result.cpp src/solvers.cpp src/ensemble.cpp src/extrapolation.cpp
  src/accuracy.cpp)
# The module is imported as `kinsph`; in the build tree it sits alone in build/python, so
# PYTHONPATH=build/python is all an import needs.
set_target_properties(kinsph_python PROPERTIES OUTPUT_NAME kinsph
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(kinsph_python PRIVATE ${PROJECT_SOURCE_DIR})  # "python/src/..."
target_link_libraries(kinsph_python PRIVATE kinsph::kinsph kinsph_warnings)
install(TARGETS kinsph_python LIBRARY DESTINATION ${KINSPH_PYTHON_INSTALL_DIR} COMPONENT python)

if(KINSPH_BUILD_TESTS)
  # pytest is called by ctest beside the doctest suite; without pytest this test fails, saying so.
  set(python_test_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "OMP_NUM_THREADS=2"
      "KINSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1"
      "KINSPH_CMAKE=${CMAKE_COMMAND}" "KINSPH_BUILD_DIR=${PROJECT_BINARY_DIR}"
      "KINSPH_PYTHON_INSTALL_DIR=${KINSPH_PYTHON_INSTALL_DIR}")
  if(TARGET kinsph_cli)
    list(APPEND python_test_env "KINSPH_CLI=$<TARGET_FILE:kinsph_cli>")
  endif()
  add_test(NAME python_pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${python_test_env}" TIMEOUT 900)
endif()
