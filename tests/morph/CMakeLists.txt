# Tests of mmm::morph. The real meshes they read are copied under tests/data/morph/.
file(GLOB MMM_MORPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(mmm_morph_tests ${MMM_MORPH_TEST_SOURCES})
target_link_libraries(mmm_morph_tests PRIVATE mmm::morph mmm::build_flags GTest::gtest_main)
# dispatch_test sees the kernel table (morph/src) to test the choice of instruction set alone.
target_include_directories(mmm_morph_tests PRIVATE ${PROJECT_SOURCE_DIR}/morph/src)
target_compile_definitions(mmm_morph_tests PRIVATE
  MMM_MORPH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data/morph")
gtest_discover_tests(mmm_morph_tests DISCOVERY_TIMEOUT 60)
