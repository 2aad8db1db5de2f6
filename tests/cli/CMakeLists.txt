# Tests of the `mmm` command line. The *_test.cpp files run the built binary as a user does
# (run_mmm: exit code, stdout and stderr checked exactly, files checked by decoded pixel hash);
# the scene loader and the GIF encoder are also tested in-process through mmm_cli.
file(GLOB MMM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT TARGET mmm_assimp)  # a build without the assimp module reads none of its formats
  list(REMOVE_ITEM MMM_CLI_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/assimp_cli_test.cpp)
endif()
add_executable(cli_tests ${MMM_CLI_TEST_SOURCES} run_mmm.cpp)
add_dependencies(cli_tests mmm)
target_compile_definitions(cli_tests PRIVATE
  MMM_EXE="$<TARGET_FILE:mmm>"
  MMM_CLI_DATA="${PROJECT_SOURCE_DIR}/tests/data/cli"
  MMM_PROJECT_VERSION="${PROJECT_VERSION}"
  MMM_SELFTEST_TABLE_FILE="${PROJECT_SOURCE_DIR}/selftest/src/expected_hashes.cpp")
target_link_libraries(cli_tests PRIVATE mmm_cli mmm::build_flags GTest::gtest_main)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# One message form (docs/commands.md, "Messages"): the CLI tests are run once more with their stderr
# logged, and every error/warning line is checked against the form and the list of codes. The
# CLI tests' own verdicts are theirs to report; this test judges only the lines.
add_executable(message_form_check message_form_check.cpp)
target_link_libraries(message_form_check PRIVATE mmm::loaders mmm::build_flags)
add_test(NAME cli.message_form
  COMMAND sh -c "rm -f \"$3\" && MMM_TEST_STDERR_LOG=\"$3\" \"$1\" --gtest_brief=1 >\"$3.out\" 2>&1; \"$2\" \"$3\" 300"
          sh $<TARGET_FILE:cli_tests> $<TARGET_FILE:message_form_check> ${CMAKE_CURRENT_BINARY_DIR}/message_form.log)
set_tests_properties(cli.message_form PROPERTIES LABELS cli TIMEOUT 1500)
# The check itself: of a log with one good line, one without a code, one with a code that does
# not exist and one in a library's own form, it must refuse exactly the three.
add_test(NAME cli.message_form_check_refuses
  COMMAND message_form_check ${PROJECT_SOURCE_DIR}/tests/data/cli/message_form_bad.log 1)
set_tests_properties(cli.message_form_check_refuses PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "4 error/warning lines checked, 3 not in the form")
