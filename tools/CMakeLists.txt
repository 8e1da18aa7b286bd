file(GLOB KINSPH_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/reproduce/*.cpp)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)  # the command-line parser (tools/command_line.cpp)
add_executable(kinsph_cli ${KINSPH_TOOL_SOURCES})
set_target_properties(kinsph_cli PROPERTIES OUTPUT_NAME kinsph RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The command's own headers are included as "tools/...", from the source root.
target_include_directories(kinsph_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(kinsph_cli PRIVATE kinsph::kinsph kinsph_warnings tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS kinsph_cli RUNTIME DESTINATION bin)
