# Tests of mmm::imageio: the codecs value for value, the limits of each container, the module.
# They see the library's internal headers (imageio/src) so each decoder is tested alone. Data
# files live in tests/data/textures (written by make_textures.py there).
file(GLOB MMM_IMAGEIO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM MMM_IMAGEIO_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/oiio_module_test.cpp)
add_executable(imageio_tests ${MMM_IMAGEIO_TEST_SOURCES})
target_include_directories(imageio_tests PRIVATE ${PROJECT_SOURCE_DIR}/imageio/src ${PROJECT_SOURCE_DIR}/imageio/oiio_module)
target_compile_definitions(imageio_tests PRIVATE
  MMM_TEXTURE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/textures"
  MMM_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus"
  MMM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden")
find_package(ZLIB REQUIRED)  # to build PNG files byte by byte (chunk CRCs, IDAT streams)
target_link_libraries(imageio_tests PRIVATE mmm::imageio mmm::build_flags GTest::gtest_main ZLIB::ZLIB)
# GCC 12's false -Wrestrict on `std::string + char` chains (GCC bug 105651): the tests build PNG
# files that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(imageio_tests PRIVATE -Wno-restrict)
endif()
gtest_discover_tests(imageio_tests DISCOVERY_TIMEOUT 60)

# Which processes map OpenImageIO (through the mmm_oiio module) and which never do: its own
# executable, because imageio_tests reads TGA files and so maps it. It runs renders in-process.
add_executable(image_module_tests oiio_module_test.cpp)
target_compile_definitions(image_module_tests PRIVATE
  MMM_TEXTURE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/textures"
  MMM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden")
target_link_libraries(image_module_tests PRIVATE mmm_cli mmm::build_flags GTest::gtest_main)
gtest_discover_tests(image_module_tests DISCOVERY_TIMEOUT 60)
