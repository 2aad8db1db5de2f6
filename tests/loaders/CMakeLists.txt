# Tests of mmm::loaders: every *_test.cpp here goes into one gtest executable. They see the
# library's internal headers (loaders/src) so the number parser and ear clipping are tested alone.
# Data files live in tests/data/loaders (copied from ../shared/models with their licenses) and
# tests/data/textures (written by make_textures.py there).
file(GLOB MMM_LOADERS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM MMM_LOADERS_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/assimp_module_test.cpp)  # mesh_module_tests, below
if(NOT TARGET mmm_assimp)  # a build without the assimp reader: it is not tested
  list(REMOVE_ITEM MMM_LOADERS_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/assimp_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/assimp_wire_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/collada_morph_test.cpp)
endif()
add_executable(loaders_tests ${MMM_LOADERS_TEST_SOURCES})
target_include_directories(loaders_tests PRIVATE ${PROJECT_SOURCE_DIR}/loaders/src ${PROJECT_SOURCE_DIR}/imageio/src
                           ${PROJECT_SOURCE_DIR}/loaders/assimp_module)
target_compile_definitions(loaders_tests PRIVATE
  MMM_LOADERS_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/loaders"
  MMM_TEXTURE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/textures"
  MMM_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
find_package(ZLIB REQUIRED)  # to build PNG files byte by byte (chunk CRCs, IDAT streams)
target_link_libraries(loaders_tests PRIVATE mmm::loaders mmm::build_flags GTest::gtest_main ZLIB::ZLIB)
# GCC 12's false -Wrestrict on `std::string + char` chains (GCC bug 105651; see loaders/): the
# tests build PNG files that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(loaders_tests PRIVATE -Wno-restrict)
endif()
find_package(tinyobjloader QUIET)
if(tinyobjloader_FOUND)
  target_link_libraries(loaders_tests PRIVATE tinyobjloader::tinyobjloader)
  target_compile_definitions(loaders_tests PRIVATE MMM_HAVE_TINYOBJLOADER=1)
endif()
gtest_discover_tests(loaders_tests DISCOVERY_TIMEOUT 60)


# Which processes map assimp: none of mmm's own. Its own executable, as it was when assimp was a
# dlopened module (loaders_tests reads 3DS files too, but those are read by mmm-assimp-read now).
if(TARGET mmm_assimp)
  add_executable(mesh_module_tests assimp_module_test.cpp)
  target_compile_definitions(mesh_module_tests PRIVATE
    MMM_ASSIMP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/assimp"
    MMM_LOADERS_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/loaders"
    MMM_GLTF_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/gltf")
  target_link_libraries(mesh_module_tests PRIVATE mmm_cli mmm::build_flags GTest::gtest_main)
  gtest_discover_tests(mesh_module_tests DISCOVERY_TIMEOUT 60)
  # The real executables (the dynamic loader's own account of every library it initialises):
  # `mmm --help` and `mmm info` of a .dae load no assimp; mmm-assimp-read, which reads the .dae
  # for mmm info, does (so the grep would see it if mmm loaded it).
  add_test(NAME loaders.assimp_not_loaded_by_help
    COMMAND sh -c "LD_DEBUG=libs \"$1\" --help 2>&1 >/dev/null | grep 'calling init' > \"$2\"; ! grep -q libassimp \"$2\" && grep -q libc.so \"$2\""
            sh $<TARGET_FILE:mmm> ${CMAKE_CURRENT_BINARY_DIR}/help_libs.txt)
  add_test(NAME loaders.assimp_not_loaded_by_info_dae
    COMMAND sh -c "LD_DEBUG=libs \"$1\" info \"$2\" 2>&1 >/dev/null | grep 'calling init' > \"$3\"; ! grep -q libassimp \"$3\" && grep -q libc.so \"$3\""
            sh $<TARGET_FILE:mmm> ${PROJECT_SOURCE_DIR}/tests/data/assimp/cube_triangulate.dae ${CMAKE_CURRENT_BINARY_DIR}/info_dae_libs.txt)
  add_test(NAME loaders.assimp_loaded_by_its_reader
    COMMAND sh -c "LD_DEBUG=libs \"$1\" --wire 2 --memory-bytes 4294967296 --cpu-seconds 20 --max-file-bytes 1048576 --max-vertices 1000 --max-triangles 1000 --max-materials 10 --root \"$(dirname \"$2\")\" \"$2\" 2>&1 >/dev/null | grep -q 'calling init: .*libassimp'"
            sh $<TARGET_FILE:mmm-assimp-read> ${PROJECT_SOURCE_DIR}/tests/data/assimp/cube_triangulate.dae)
endif()
