# The determinism matrix: the same images on every compiler and ISA leg. See tools/determinism.sh and docs/determinism.md.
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
# run only relinks what changed. The legs of other CPUs and systems are the options below (see
# docs/determinism.md for what runs where and how long it takes).
set(MMM_DET_SCRIPT ${PROJECT_SOURCE_DIR}/tools/determinism.sh)
set(MMM_DET_ARGS --work ${CMAKE_CURRENT_BINARY_DIR}/matrix --results ${CMAKE_CURRENT_BINARY_DIR}/determinism-results.md
    --dump-tool $<TARGET_FILE:mmm-det-dump> --reference-driver $<TARGET_FILE:mmm-det-driver>)
# CI's tests leave out each leg's own self-test build (--no-selftest): the selftest.* tests build
# it natively with these compilers already, and CI's time stays what it was.
add_test(NAME determinism.matrix COMMAND bash ${MMM_DET_SCRIPT} --no-foreign --no-selftest ${MMM_DET_ARGS})
set_tests_properties(determinism.matrix PROPERTIES LABELS determinism TIMEOUT 1200 RUN_SERIAL ON)

# ... and it can fail: one driver built with -O3 -march=native -ffp-contract=fast must be reported
# with the scenes whose bits changed. The script prints "FMA build: N of M scenes changed".
add_test(NAME determinism.fma_build_is_caught COMMAND bash ${MMM_DET_SCRIPT} --break-with-fma --no-selftest ${MMM_DET_ARGS})
set_tests_properties(determinism.fma_build_is_caught PROPERTIES LABELS determinism TIMEOUT 600 RUN_SERIAL ON
  DEPENDS determinism.matrix PASS_REGULAR_EXPRESSION "FMA build: [1-9][0-9]* of [0-9]+ scenes changed"
  SKIP_REGULAR_EXPRESSION "FMA build: skipped")

# The foreign legs (cross g++ or emscripten, run under qemu-user, wine64 or node), each its own
# test with the labels determinism and foreign; off by default, for their time and their packages
# (MMM_WITH_CROSS="LEG..." bash tools/install-deps.sh). A test whose compiler or runner is
# missing is skipped, saying which.
#   MMM_DETERMINISM_S390X    the big-endian leg at reduced size (CI turns it on): s390x reads every
#                            scene file itself and replays the dumps with 1 thread; and the
#                            byte-swap test, a glTF reader that assumes the CPU's byte order, which
#                            that leg must catch
#   MMM_DETERMINISM_FOREIGN  every foreign leg at full size with 1, 2 and 7 threads, each with its own
#                            selftest, and the x87 and fast-math builds that must fail
#   MMM_DETERMINISM_AARCH64  the AArch64 leg alone
option(MMM_DETERMINISM_S390X "Run the s390x determinism leg (reduced) and its byte-swap test in CTest" OFF)
option(MMM_DETERMINISM_FOREIGN "Run every foreign determinism leg in CTest" OFF)
option(MMM_DETERMINISM_AARCH64 "Run the AArch64 determinism leg in CTest" OFF)
set(MMM_DET_FOREIGN_SKIP "skipped \\(| not installed \\(")
function(mmm_foreign_leg test_name)
  add_test(NAME ${test_name} COMMAND bash ${MMM_DET_SCRIPT} ${ARGN} ${MMM_DET_ARGS})
  set_tests_properties(${test_name} PROPERTIES LABELS "determinism;foreign" TIMEOUT 1800 RUN_SERIAL ON
    SKIP_REGULAR_EXPRESSION "${MMM_DET_FOREIGN_SKIP}")
endfunction()
if(MMM_DETERMINISM_S390X)
  # Reduced for CI's time: at most 96 pixels a side, one thread count.
  mmm_foreign_leg(determinism.s390x --only s390x-gcc-O2 --foreign-max-side 96 --threads 1 --no-selftest)
  mmm_foreign_leg(determinism.s390x_byteswap_is_caught --must-fail s390x-byteswap --foreign-max-side 96 --threads 1)
  set_tests_properties(determinism.s390x_byteswap_is_caught PROPERTIES DEPENDS determinism.s390x
    PASS_REGULAR_EXPRESSION "s390x-byteswap: [1-9][0-9]* of [0-9]+ scenes changed")
endif()
if(MMM_DETERMINISM_FOREIGN)
  foreach(leg s390x-gcc-O2 ppc64le-gcc-O2 i686-sse2-gcc-O2 riscv64-gcc-O2 mingw-gcc-O2 wasm-emcc-O2)
    string(REGEX REPLACE "-(gcc|emcc)-O2$" "" short ${leg})
    mmm_foreign_leg(determinism.foreign.${short} --only ${leg})
  endforeach()
  mmm_foreign_leg(determinism.x87_build_is_caught --must-fail i686-x87-gcc-O2)
  set_tests_properties(determinism.x87_build_is_caught PROPERTIES DEPENDS determinism.foreign.i686-sse2
    PASS_REGULAR_EXPRESSION "i686-x87-gcc-O2: [1-9][0-9]* of [0-9]+ scenes changed")
  # -ffast-math natively (not foreign, but with the foreign legs for its time): the script exits
  # 0 only when the replay and the build's own selftest both catch it.
  mmm_foreign_leg(determinism.fast_math_build_is_caught --must-fail gcc-O2-fast-math)
endif()
if(MMM_DETERMINISM_AARCH64 OR MMM_DETERMINISM_FOREIGN)
  mmm_foreign_leg(determinism.aarch64 --only aarch64-gcc-O2)
endif()
