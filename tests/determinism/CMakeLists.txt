# The determinism matrix (issue 7). See tools/determinism.sh and README.md ("the determinism
# promise and its limits").
#   mmm-det-dump    host tool: loads scenes with the normal code, writes scene dumps with the
#                   reference hashes of this (release) build
#   mmm-det-driver  links only mmm::raster and mmm::morph; rebuilt by the matrix with each
#                   compiler, optimisation level and CPU, it replays the dumps and compares
include(${CMAKE_CURRENT_SOURCE_DIR}/driver.cmake)

add_library(mmm_det_host STATIC host_scenes.cpp)
target_link_libraries(mmm_det_host PUBLIC mmm_det_core mmm_cli PRIVATE mmm::build_flags)
add_executable(mmm-det-dump det_dump.cpp)
target_link_libraries(mmm-det-dump PRIVATE mmm_det_host mmm::build_flags)

file(GLOB MMM_DET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(determinism_tests ${MMM_DET_TEST_SOURCES})
target_link_libraries(determinism_tests PRIVATE mmm_det_core mmm::build_flags GTest::gtest_main)
target_compile_definitions(determinism_tests PRIVATE MMM_DET_DRIVER="$<TARGET_FILE:mmm-det-driver>")
add_dependencies(determinism_tests mmm-det-driver)
gtest_discover_tests(determinism_tests PROPERTIES LABELS determinism)

# The matrix itself: GCC -O0, GCC -O3 -march=native, Clang -O2, each with 1, 2 and 7 threads,
# on every golden scene and the built-in scenes. Its builds live in this build tree, so a second
# run only relinks what changed. AArch64 under qemu is left to `tools/determinism.sh` (see
# README.md for what runs where and how long it takes).
set(MMM_DET_SCRIPT ${PROJECT_SOURCE_DIR}/tools/determinism.sh)
add_test(NAME determinism.matrix
  COMMAND bash ${MMM_DET_SCRIPT} --no-aarch64 --work ${CMAKE_CURRENT_BINARY_DIR}/matrix
          --dump-tool $<TARGET_FILE:mmm-det-dump> --reference-driver $<TARGET_FILE:mmm-det-driver>)
set_tests_properties(determinism.matrix PROPERTIES LABELS determinism TIMEOUT 1200 RUN_SERIAL ON)

# ... and it can fail: one driver built with -O3 -march=native -ffp-contract=fast must be reported
# with the scenes whose bits changed. The script prints "FMA build: N of M scenes changed".
add_test(NAME determinism.fma_build_is_caught
  COMMAND bash ${MMM_DET_SCRIPT} --break-with-fma --work ${CMAKE_CURRENT_BINARY_DIR}/matrix
          --dump-tool $<TARGET_FILE:mmm-det-dump> --reference-driver $<TARGET_FILE:mmm-det-driver>)
set_tests_properties(determinism.fma_build_is_caught PROPERTIES LABELS determinism TIMEOUT 600 RUN_SERIAL ON
  DEPENDS determinism.matrix PASS_REGULAR_EXPRESSION "FMA build: [1-9][0-9]* of [0-9]+ scenes changed"
  SKIP_REGULAR_EXPRESSION "FMA build: skipped")

# The AArch64 leg (cross g++ + qemu-aarch64) as its own test; off by default to keep CI's time
# (see README.md: tools/determinism.sh runs it). Measured: 89 s for the cross build and the
# three qemu runs (determinism.matrix: 172 s, determinism.fma_build_is_caught: 55 s).
option(MMM_DETERMINISM_AARCH64 "Also run the AArch64 determinism leg under qemu in CTest" OFF)
find_program(MMM_AARCH64_CXX aarch64-linux-gnu-g++)
find_program(MMM_QEMU_AARCH64 qemu-aarch64)
if(MMM_DETERMINISM_AARCH64 AND MMM_AARCH64_CXX AND MMM_QEMU_AARCH64)
  add_test(NAME determinism.aarch64
    COMMAND bash ${MMM_DET_SCRIPT} --only aarch64-gcc-O2 --work ${CMAKE_CURRENT_BINARY_DIR}/matrix
            --dump-tool $<TARGET_FILE:mmm-det-dump> --reference-driver $<TARGET_FILE:mmm-det-driver>)
  set_tests_properties(determinism.aarch64 PROPERTIES LABELS determinism TIMEOUT 900 RUN_SERIAL ON)
endif()
