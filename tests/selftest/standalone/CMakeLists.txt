# mmm::morph, mmm::raster, mmm::selftest and mmm-selftest-runner alone, configured with any
# compiler and flags (build_and_run.cmake does, for the tests that a deviating build fails), or
# a cross toolchain (-DCMAKE_TOOLCHAIN_FILE=tests/determinism/aarch64-toolchain.cmake, then run
# bin/mmm-selftest-runner under qemu-aarch64):
#   cmake -S tests/selftest/standalone -B <dir> -G Ninja -DCMAKE_CXX_COMPILER=... \
#         -DCMAKE_CXX_FLAGS="-O3 -march=native" [-DMMM_SELFTEST_EXTRA_FLAGS="-ffp-contract=fast"]
cmake_minimum_required(VERSION 3.25)
project(mmm_selftest_standalone LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
get_filename_component(MMM_ROOT ${CMAKE_CURRENT_LIST_DIR}/../../.. ABSOLUTE)

# Flags appended *after* the project's -ffp-contract=off -fno-fast-math, so they win.
set(MMM_SELFTEST_EXTRA_FLAGS "" CACHE STRING "compile flags appended after the project's own")
option(MMM_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
option(MMM_SANITIZE "Build with sanitizers" OFF)

# ccache as in the main build: a rebuild with the same compiler and flags is a cache look-up.
find_program(MMM_CCACHE ccache)
if(MMM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${MMM_ROOT} CCACHE_NOHASHDIR=1 ${MMM_CCACHE})
endif()
include(GNUInstallDirs)
include(${MMM_ROOT}/cmake/MmmWarnings.cmake)
if(MMM_SELFTEST_EXTRA_FLAGS)
  separate_arguments(extra_flags UNIX_COMMAND "${MMM_SELFTEST_EXTRA_FLAGS}")
  target_compile_options(mmm_build_flags INTERFACE ${extra_flags})
endif()
if(CMAKE_CROSSCOMPILING)
  # GLM is header-only and the same for every CPU, but its package config points at the host's
  # /usr/include, which must not come before the cross compiler's own C library headers: expose
  # only the glm folder, through a link (as tests/determinism/matrix does).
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
add_subdirectory(${MMM_ROOT}/selftest selftest)
add_executable(mmm-selftest-runner ${CMAKE_CURRENT_LIST_DIR}/../runner.cpp)
target_link_libraries(mmm-selftest-runner PRIVATE mmm::selftest mmm::build_flags)
