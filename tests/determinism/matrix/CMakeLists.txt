# One configuration of the determinism matrix: mmm::morph, mmm::raster and mmm-det-driver only
# (no loaders, no OpenImageIO), so it builds in about a minute with any compiler, any flags, or
# a cross compiler (see ../aarch64-toolchain.cmake). tools/determinism.sh configures it as
#   cmake -S tests/determinism/matrix -B <dir> -G Ninja -DCMAKE_CXX_COMPILER=... \
#         -DCMAKE_CXX_FLAGS="-O3 -march=native" [-DMMM_DET_EXTRA_FLAGS="..."]
cmake_minimum_required(VERSION 3.25)
project(mmm_determinism_matrix LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
get_filename_component(MMM_ROOT ${CMAKE_CURRENT_LIST_DIR}/../../.. ABSOLUTE)

# Flags appended *after* the project's -ffp-contract=off, so they win: the deliberate-FMA leg
# passes -ffp-contract=fast here to show that the matrix notices.
set(MMM_DET_EXTRA_FLAGS "" CACHE STRING "compile flags appended after the project's own")
option(MMM_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
option(MMM_SANITIZE "Build with sanitizers" OFF)

include(GNUInstallDirs)
include(${MMM_ROOT}/cmake/MmmWarnings.cmake)
if(MMM_DET_EXTRA_FLAGS)
  separate_arguments(extra_flags UNIX_COMMAND "${MMM_DET_EXTRA_FLAGS}")
  target_compile_options(mmm_build_flags INTERFACE ${extra_flags})
endif()

if(CMAKE_CROSSCOMPILING)
  # GLM is header-only and the same for every architecture, but its package config points at
  # the host's /usr/include, which must not come before the cross compiler's own C library
  # headers. Expose only the glm folder, through a link.
  find_path(MMM_GLM_INCLUDE glm/glm.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/glm-include)
  file(CREATE_LINK ${MMM_GLM_INCLUDE}/glm ${CMAKE_BINARY_DIR}/glm-include/glm SYMBOLIC)
  add_library(glm::glm INTERFACE IMPORTED)
  target_include_directories(glm::glm INTERFACE ${CMAKE_BINARY_DIR}/glm-include)
else()
  find_package(glm REQUIRED)
endif()
find_package(Threads REQUIRED)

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
