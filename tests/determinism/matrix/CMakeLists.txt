# One configuration of the determinism matrix: mmm::morph, mmm::raster and mmm-det-driver only
# (no loaders, no OpenImageIO), so it builds in about a minute with any compiler, any flags, or
# a cross compiler (see ../toolchains/). tools/determinism.sh configures it as
#   cmake -S tests/determinism/matrix -B <dir> -G Ninja -DCMAKE_CXX_COMPILER=... \
#         -DCMAKE_CXX_FLAGS="-O3 -march=native" [-DMMM_DET_EXTRA_FLAGS="..."]
# With -DMMM_DET_FROM_FILES=ON it also builds mmm::core, mmm::imageio (libpng and zlib, no
# OpenEXR, no OpenImageIO module), mmm::loaders, mmm::scene and mmm-det-dump, so a cross leg
# reads the OBJ/MTL, MD2 and glTF files and decodes the PNG, PIC and PCX textures itself: its
# dumps must be the host's, byte for byte.
cmake_minimum_required(VERSION 3.25)
project(mmm_determinism_matrix LANGUAGES CXX)

get_filename_component(MMM_ROOT ${CMAKE_CURRENT_LIST_DIR}/../../.. ABSOLUTE)

# Flags appended *after* the project's -ffp-contract=off, so they win: the deliberate-FMA leg
# passes -ffp-contract=fast here to show that the matrix notices.
set(MMM_DET_EXTRA_FLAGS "" CACHE STRING "compile flags appended after the project's own")
set(MMM_PARTIAL_EXTRA_FLAGS ${MMM_DET_EXTRA_FLAGS})
include(${MMM_ROOT}/cmake/MmmPartialBuild.cmake)

add_subdirectory(${MMM_ROOT}/morph morph)
add_subdirectory(${MMM_ROOT}/raster raster)
include(${CMAKE_CURRENT_LIST_DIR}/../driver.cmake)

# The dump's unit tests in this configuration too (host compilers only: GoogleTest is not
# installed for the cross target).
option(MMM_DET_UNIT_TESTS "Also build determinism_tests (needs GoogleTest)" OFF)
if(MMM_DET_UNIT_TESTS)
  find_package(GTest REQUIRED)
  file(GLOB MMM_DET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/../*_test.cpp)
  add_executable(determinism_tests ${MMM_DET_TEST_SOURCES})
  target_link_libraries(determinism_tests PRIVATE mmm_det_core mmm::build_flags GTest::gtest_main)
  target_compile_definitions(determinism_tests PRIVATE MMM_DET_DRIVER="$<TARGET_FILE:mmm-det-driver>")
  add_dependencies(determinism_tests mmm-det-driver)
endif()

option(MMM_DET_FROM_FILES "Also build the loaders, the scene library and mmm-det-dump" OFF)
if(MMM_DET_FROM_FILES)
  set(MMM_LOADERS_OPENEXR OFF CACHE BOOL "the matrix's legs read no OpenEXR file" FORCE)
  set(MMM_LOADERS_OIIO_MODULE OFF CACHE BOOL "the matrix's legs link statically" FORCE)
  set(MMM_LOADERS_ASSIMP_MODULE OFF CACHE BOOL "the matrix's legs link statically" FORCE)
  if(CMAKE_CROSSCOMPILING)
    # Static libraries only (the target's libpng and zlib are unpacked, not installed: their
    # shared objects are not there), and the header-only libraries through links, as GLM.
    set(CMAKE_FIND_LIBRARY_SUFFIXES .a)
    find_file(MMM_TINYGLTF_HEADER tiny_gltf.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
    find_path(MMM_JSON_INCLUDE nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
    set(header_links ${CMAKE_BINARY_DIR}/header-only-include)
    file(MAKE_DIRECTORY ${header_links})
    file(CREATE_LINK ${MMM_TINYGLTF_HEADER} ${header_links}/tiny_gltf.h SYMBOLIC)
    file(CREATE_LINK ${MMM_JSON_INCLUDE}/nlohmann ${header_links}/nlohmann SYMBOLIC)
    add_library(TinyGLTF::TinyGLTF INTERFACE IMPORTED)
    target_include_directories(TinyGLTF::TinyGLTF INTERFACE ${header_links})
    add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
    target_include_directories(nlohmann_json::nlohmann_json INTERFACE ${header_links})
    # fast_float, for a standard library without floating-point from_chars (emscripten's).
    find_path(MMM_FAST_FLOAT_INCLUDE fast_float/fast_float.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH)
    if(MMM_FAST_FLOAT_INCLUDE)
      file(CREATE_LINK ${MMM_FAST_FLOAT_INCLUDE}/fast_float ${header_links}/fast_float SYMBOLIC)
      add_library(FastFloat::fast_float INTERFACE IMPORTED)
      target_include_directories(FastFloat::fast_float INTERFACE ${header_links})
    endif()
  endif()
  add_subdirectory(${MMM_ROOT}/core core)
  add_subdirectory(${MMM_ROOT}/imageio imageio)
  add_subdirectory(${MMM_ROOT}/loaders loaders)
  add_subdirectory(${MMM_ROOT}/scene scene)
  # The host side of the matrix, built for this target: the demo's assets come from the CLI's
  # source file alone (the rest of the CLI needs CLI11 and more).
  add_library(mmm_det_host STATIC ${MMM_DET_DIR}/host_scenes.cpp ${MMM_ROOT}/tools/mmm/demo_assets.cpp)
  target_include_directories(mmm_det_host PUBLIC ${MMM_ROOT}/tools/mmm)
  target_link_libraries(mmm_det_host PUBLIC mmm_det_core mmm::scene PRIVATE mmm::build_flags)
  add_executable(mmm-det-dump ${MMM_DET_DIR}/det_dump.cpp)
  target_link_libraries(mmm-det-dump PRIVATE mmm_det_host mmm::build_flags)
endif()
