# Tests of mmm::selftest (`mmm selftest`): the table, the reporting, the scenes' coverage, and
# that builds which break the determinism promise fail it.
add_executable(selftest_tests selftest_test.cpp)
# The scene builders (selftest/src) for the coverage tests; tools/mmm for the pixel contract
# version and the demo's OBJ text, through mmm_cli.
target_include_directories(selftest_tests PRIVATE ${PROJECT_SOURCE_DIR}/selftest/src)
target_compile_definitions(selftest_tests PRIVATE
  MMM_SELFTEST_TABLE_FILE="${PROJECT_SOURCE_DIR}/selftest/src/expected_hashes.cpp")
target_link_libraries(selftest_tests PRIVATE mmm::selftest mmm_cli mmm::build_flags GTest::gtest_main)
gtest_discover_tests(selftest_tests PROPERTIES LABELS selftest)

# A build with other flags or another compiler: mmm::morph, mmm::raster and mmm::selftest alone
# (standalone/), built in this build tree and run by mmm-selftest-runner. Two must be caught (the
# self-test FAILs), the others must pass: among them the FMA build's twin without FMA, so that
# what the FMA build fails is FMA's doing. Each is mostly its build.
set(MMM_SELFTEST_LEGS ${CMAKE_CURRENT_BINARY_DIR}/legs)
function(mmm_selftest_build name cxx flags extra expect)
  add_test(NAME selftest.${name}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DCXX=${cxx} -DFLAGS=${flags} -DEXTRA=${extra} -DEXPECT=${expect}
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/standalone -DWORK=${MMM_SELFTEST_LEGS}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/build_and_run.cmake)
  set_tests_properties(selftest.${name} PROPERTIES LABELS "selftest;selftest-builds" TIMEOUT 900 RUN_SERIAL ON)
endfunction()
# FMA contraction (GCC fuses a*b+c once -march=native offers FMA): must fail. Skipped on a CPU
# without FMA, where -march=native has nothing to fuse with.
set(fma_skip "")
if(CMAKE_HOST_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  file(READ /proc/cpuinfo cpuinfo)
  if(NOT cpuinfo MATCHES "[ \t]fma[ \n]")
    set(fma_skip "this CPU has no FMA instructions")
  endif()
endif()
if(fma_skip)
  add_test(NAME selftest.fma_build_is_caught COMMAND ${CMAKE_COMMAND} -E echo "selftest.fma_build_is_caught skipped: ${fma_skip}")
  set_tests_properties(selftest.fma_build_is_caught PROPERTIES LABELS "selftest;selftest-builds" SKIP_REGULAR_EXPRESSION "skipped: ")
else()
  mmm_selftest_build(native_build_passes ${CMAKE_CXX_COMPILER} "-O3 -march=native" "" pass)
  mmm_selftest_build(fma_build_is_caught ${CMAKE_CXX_COMPILER} "-O3 -march=native" "-ffp-contract=fast" fail)
endif()
mmm_selftest_build(fast_math_build_is_caught ${CMAKE_CXX_COMPILER} "-O2" "-ffast-math" fail)
mmm_selftest_build(O0_build_passes ${CMAKE_CXX_COMPILER} "-O0" "" pass)
find_program(MMM_SELFTEST_CLANG NAMES clang++ clang++-16 clang++-14)
if(MMM_SELFTEST_CLANG)
  mmm_selftest_build(clang_build_passes ${MMM_SELFTEST_CLANG} "-O2" "" pass)
endif()
