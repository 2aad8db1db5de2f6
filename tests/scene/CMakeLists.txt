# Tests of mmm::scene (scene/README.md). How a pair of meshes is loaded at once (pair_loading_test.cpp),
# the timeline of an animation (timeline_test.cpp, the
# library alone), and its playback by mmm sequence, the viewer's session and scene::Player frame by frame
# (playback_test.cpp, which runs the built mmm and drives the viewer's state without a window).
add_executable(mmm_scene_tests timeline_test.cpp pair_loading_test.cpp)
target_link_libraries(mmm_scene_tests PRIVATE mmm::scene mmm::build_flags GTest::gtest_main)
gtest_discover_tests(mmm_scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scene)

add_executable(mmm_playback_tests playback_test.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_mmm.cpp)
add_dependencies(mmm_playback_tests mmm)
target_include_directories(mmm_playback_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(mmm_playback_tests PRIVATE MMM_EXE="$<TARGET_FILE:mmm>"
  MMM_CLI_DATA="${PROJECT_SOURCE_DIR}/tests/data/cli" MMM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden")
target_link_libraries(mmm_playback_tests PRIVATE mmm_view mmm_cli mmm::build_flags GTest::gtest_main)
gtest_discover_tests(mmm_playback_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scene)

# scene_format_tests: the one table of enum names and the round trip of every golden scene
# through the writer and the reader.
add_executable(scene_format_tests scene_roundtrip_test.cpp scene_names_test.cpp)
target_compile_definitions(scene_format_tests PRIVATE MMM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden")
target_link_libraries(scene_format_tests PRIVATE mmm::scene mmm::build_flags GTest::gtest_main)
gtest_discover_tests(scene_format_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scene)

# scene_output_tests: render_to_file, which streams a PNG band by band, writes the very file
# render_scene + write_framebuffer write from the whole float frame.
add_executable(scene_output_tests render_to_file_test.cpp)
target_compile_definitions(scene_output_tests PRIVATE MMM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden")
target_link_libraries(scene_output_tests PRIVATE mmm::scene mmm::build_flags GTest::gtest_main)
gtest_discover_tests(scene_output_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scene)
