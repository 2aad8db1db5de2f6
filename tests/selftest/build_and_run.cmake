# Builds tests/selftest/standalone with one compiler and set of flags, runs mmm-selftest-runner
# and checks the outcome the test expects:
#   cmake -DNAME=fma -DCXX=g++ -DFLAGS="-O3 -march=native" -DEXTRA="-ffp-contract=fast" \
#         -DEXPECT=fail -DSOURCE=<repo>/tests/selftest/standalone -DWORK=<dir> -P build_and_run.cmake
# EXPECT=pass: every scene must pass. EXPECT=fail: the runner must exit 1 with at least one FAIL
# line (a crash or a build error is not a catch). The last line printed is what CTest matches.
foreach(var NAME CXX FLAGS EXPECT SOURCE WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "build_and_run.cmake: -D${var}=... is missing")
  endif()
endforeach()
if(NOT DEFINED EXTRA)
  set(EXTRA "")
endif()
set(dir ${WORK}/${NAME})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${dir} -G Ninja -DCMAKE_BUILD_TYPE=
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_CXX_FLAGS=${FLAGS} -DMMM_SELFTEST_EXTRA_FLAGS=${EXTRA}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "selftest build ${NAME}: configure failed:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${dir} --target mmm-selftest-runner
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "selftest build ${NAME}: build failed:\n${out}")
endif()
execute_process(COMMAND ${dir}/bin/mmm-selftest-runner --threads 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
string(REGEX MATCHALL "\nFAIL [^\n]*" fails "\n${out}")
list(LENGTH fails failed)
string(REGEX MATCHALL "\n(PASS|FAIL) [^\n]*" lines "\n${out}")
list(LENGTH lines total)
set(what "${CXX} ${FLAGS} ${EXTRA}")
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0 OR failed GREATER 0 OR total EQUAL 0)
    message(FATAL_ERROR "selftest build ${NAME} (${what}): exit ${rc}, ${failed} of ${total} scenes FAIL; expected all to pass")
  endif()
  message("selftest build ${NAME} (${what}): all ${total} scenes pass")
else()
  if(NOT rc EQUAL 1 OR failed EQUAL 0)
    message(FATAL_ERROR "selftest build ${NAME} (${what}): exit ${rc}, ${failed} of ${total} scenes FAIL; expected the self-test to catch this build")
  endif()
  message("selftest build ${NAME} (${what}): caught, ${failed} of ${total} scenes FAIL")
endif()
