# Tests of the `mmm` command line. The *_test.cpp files run the built binary as a user does
# (run_mmm: exit code, stdout and stderr checked exactly, files checked by decoded pixel hash);
# the scene loader and the GIF encoder are also tested in-process through mmm_cli.
file(GLOB MMM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(cli_tests ${MMM_CLI_TEST_SOURCES} run_mmm.cpp)
add_dependencies(cli_tests mmm)
target_compile_definitions(cli_tests PRIVATE
  MMM_EXE="$<TARGET_FILE:mmm>"
  MMM_CLI_DATA="${PROJECT_SOURCE_DIR}/tests/data/cli"
  MMM_PROJECT_VERSION="${PROJECT_VERSION}"
  MMM_SELFTEST_TABLE_FILE="${PROJECT_SOURCE_DIR}/selftest/src/expected_hashes.cpp")
target_link_libraries(cli_tests PRIVATE mmm_cli mmm::build_flags GTest::gtest_main)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
