# The time-to-accuracy driver (not a Google Benchmark program: it times whole runs itself).
add_executable(time_to_accuracy time_to_accuracy.cpp)
target_link_libraries(time_to_accuracy PRIVATE kinsph::kinsph kinsph_warnings)
