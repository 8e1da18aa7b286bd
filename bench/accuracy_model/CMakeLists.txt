# Measures the constants of the Brownian-dynamics error model (docs/accuracy.md).
add_executable(fit_bd_error_model fit_bd_error_model.cpp)
target_link_libraries(fit_bd_error_model PRIVATE kinsph::kinsph kinsph_warnings)

# Measures the rate and the estimate's ratio to the true error of the SPH preset's pilot.
add_executable(fit_sph_error_model fit_sph_error_model.cpp)
target_link_libraries(fit_sph_error_model PRIVATE kinsph::kinsph kinsph_warnings)
