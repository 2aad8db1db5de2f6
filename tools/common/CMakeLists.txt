# mmm_tool_flags: what the two command-line programs, mmm (tools/mmm) and mmm-view (tools/view),
# share: CLI11 argument parsing with mmm's usage errors, the render flags over a SceneSpec, flag
# values, the message form on stderr, the text of --json, the memory cap and the check of standard output. Its own
# target rather than part of mmm::scene, because it needs CLI11 and prints, and the scene
# library does neither (an engine linking mmm::scene gets no command line).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(mmm_tool_flags STATIC
  arguments.cpp flag_values.cpp json_output.cpp memory_limit.cpp messages.cpp render_flags.cpp standard_output.cpp)
target_include_directories(mmm_tool_flags PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmm_tool_flags PUBLIC mmm::scene mmm::loaders CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE mmm::build_flags)
