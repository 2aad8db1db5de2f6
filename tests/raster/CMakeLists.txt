# Tests of mmm::raster: every *_test.cpp here goes into one gtest executable. The tests see the
# library's internal headers (raster/src) so the shading and setup stages can be tested alone.
file(GLOB MMM_RASTER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(raster_tests ${MMM_RASTER_TEST_SOURCES})
target_include_directories(raster_tests PRIVATE ${PROJECT_SOURCE_DIR}/raster/src)
target_link_libraries(raster_tests PRIVATE mmm::raster mmm::build_flags GTest::gtest_main)
gtest_discover_tests(raster_tests)
