# cmake -P script: install, configure the consumer against the install, build it, run it; then
# run the installed mmm on a TGA.
file(REMOVE_RECURSE ${MMM_SCRATCH})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${MMM_BUILD_DIR} --prefix ${MMM_SCRATCH}/prefix)
# The libraries of a sanitized tree (the debug preset) are instrumented static archives, so the
# consumer must link the ASan/UBSan runtimes too, as any user of such a build would.
set(consumer_flags "")
if(MMM_SANITIZE)
  set(consumer_flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
                     -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
set(update_golden ${MMM_SCRATCH}/update/expected.png)
file(MAKE_DIRECTORY ${MMM_SCRATCH}/update)
file(COPY_FILE ${MMM_OTHER_GOLDEN} ${update_golden})
run(${CMAKE_COMMAND} -S ${MMM_CONSUMER_SOURCE} -B ${MMM_SCRATCH}/build -G ${MMM_GENERATOR}
    -DCMAKE_PREFIX_PATH=${MMM_SCRATCH}/prefix -DCMAKE_BUILD_TYPE=Release -DMMM_GOLDEN_SCENE=${MMM_GOLDEN_SCENE}
    -DMMM_OTHER_GOLDEN=${MMM_OTHER_GOLDEN} -DMMM_UPDATE_GOLDEN=${update_golden} ${consumer_flags})
run(${CMAKE_COMMAND} --build ${MMM_SCRATCH}/build)
run(${MMM_SCRATCH}/build/consumer ${MMM_SCRATCH}/tri.obj ${MMM_GOLDEN_SCENE})
set(consumer_output "${last_output}")
# The tests mmm_add_golden_test added: they run the installed mmm (mmm::mmm); the render matches
# its golden, and the other golden is refused (that test is WILL_FAIL).
run(${CMAKE_COMMAND} -E env --unset=MMM_MODULE_DIR --unset=MMM_GOLDEN_UPDATE ${MMM_CTEST} --test-dir ${MMM_SCRATCH}/build
    --output-on-failure -V -LE update)
if(NOT last_output MATCHES "${MMM_SCRATCH}/prefix/bin/mmm render --scene" OR NOT last_output MATCHES "100% tests passed, 0 tests failed out of 2"
   OR NOT last_output MATCHES "differs from ${MMM_OTHER_GOLDEN}: mmm diff exit 1")
  message(FATAL_ERROR "the consumer's golden test did not run the installed mmm, pass and refuse:\n${last_output}")
endif()
# The refused test left its difference picture and report in the build tree, where it said.
set(evidence ${MMM_SCRATCH}/build/mmm_golden/golden_scene_other_golden)
foreach(file ${evidence}.png ${evidence}.diff.png ${evidence}.report.txt ${evidence}.report.json)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "the refused golden test left no ${file}:\n${last_output}")
  endif()
endforeach()
file(READ ${evidence}.report.txt report)
file(READ ${evidence}.report.json report_json)
if(NOT last_output MATCHES "difference image: ${evidence}.diff.png" OR NOT last_output MATCHES "report: ${evidence}.report.txt"
   OR NOT report MATCHES "expected: ${MMM_OTHER_GOLDEN}\n.*FAILURE" OR NOT report_json MATCHES "\"result\":\"fail\"")
  message(FATAL_ERROR "the refused golden test did not name its evidence, or its report is wrong:\n${last_output}\n${report}\n${report_json}")
endif()
set(consumer_output "${consumer_output}consumer: mmm_add_golden_test passed and refused with the installed mmm, the refusal left ${evidence}.diff.png and .report.txt\n")

# Update mode: the test fails against the wrong golden; MMM_GOLDEN_UPDATE=1 rewrites it (refused
# with CI set, the file untouched), and then it passes; a second update leaves the file alone.
function(update_ctest expect_rc)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=MMM_MODULE_DIR --unset=CI --unset=MMM_GOLDEN_UPDATE ${ARGN}
                          ${MMM_CTEST} --test-dir ${MMM_SCRATCH}/build --output-on-failure -V -L update
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if((expect_rc EQUAL 0 AND NOT rc EQUAL 0) OR (NOT expect_rc EQUAL 0 AND rc EQUAL 0))
    message(FATAL_ERROR "the golden update test's ctest ${ARGN} exited ${rc}, not as expected:\n${out}${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()
update_ctest(1)
file(SHA256 ${update_golden} before)
update_ctest(1 CI=true MMM_GOLDEN_UPDATE=1)
file(SHA256 ${update_golden} after_refusal)
if(NOT last_output MATCHES "MMM_GOLDEN_UPDATE refused with CI set" OR NOT after_refusal STREQUAL before)
  message(FATAL_ERROR "MMM_GOLDEN_UPDATE with CI set was not refused:\n${last_output}")
endif()
update_ctest(0 MMM_GOLDEN_UPDATE=1)
if(NOT last_output MATCHES "MMM_GOLDEN_UPDATE: wrote ${update_golden} from ")
  message(FATAL_ERROR "MMM_GOLDEN_UPDATE=1 did not rewrite the golden:\n${last_output}")
endif()
update_ctest(0)
update_ctest(0 MMM_GOLDEN_UPDATE=1)
if(NOT last_output MATCHES "MMM_GOLDEN_UPDATE: ${update_golden} unchanged")
  message(FATAL_ERROR "a second MMM_GOLDEN_UPDATE=1 did not leave the golden alone:\n${last_output}")
endif()
set(consumer_output "${consumer_output}consumer: MMM_GOLDEN_UPDATE=1 rewrote a wrong golden (refused with CI set), then it passed\n")
# The installed mmm finds the installed OpenImageIO module (lib/mmm, relative to its bin/), not
# the build tree's: it reads a TGA, which only the module decodes, with no MMM_MODULE_DIR set.
set(module ${MMM_SCRATCH}/prefix/${MMM_MODULE_SUBDIR}/mmm_oiio.so)
if(NOT EXISTS ${module})
  message(FATAL_ERROR "the install has no ${module}")
endif()
run(${CMAKE_COMMAND} -E env --unset=MMM_MODULE_DIR
    ${MMM_SCRATCH}/prefix/bin/mmm diff ${MMM_TGA} ${MMM_TGA})
if(NOT last_output MATCHES "PASS")
  message(FATAL_ERROR "the installed mmm did not read ${MMM_TGA}:\n${last_output}")
endif()
# The installed mmm finds the installed viewer (mmm-view next to it): without a display it
# answers with the viewer's own message, not "cannot run the viewer".
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                        ${MMM_SCRATCH}/prefix/bin/mmm view ${MMM_SCRATCH}/tri.obj
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err STREQUAL "mmm view: error: no display (set DISPLAY, or use mmm render) [viewer-unavailable]\n")
  message(FATAL_ERROR "the installed mmm view did not run the installed mmm-view (${rc}):\n${err}")
endif()
message("${consumer_output}")
message("installed mmm view ran the installed mmm-view")
message("installed mmm read a TGA through ${MMM_MODULE_SUBDIR}/mmm_oiio.so")
