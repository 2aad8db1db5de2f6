# The test NAME that mmm_add_golden_test adds (cmake -P): render SCENE to OUTPUT with MMM, then compare
# GOLDEN with it; DIFF_FLAGS are `mmm diff` thresholds separated by "|". On a failure the
# difference picture (`mmm diff -o`) and the report (`mmm diff`'s text and JSON) are left beside
# OUTPUT, and the message says where. With MMM_GOLDEN_UPDATE=1 in the environment the render
# replaces GOLDEN instead, as `mmm golden update` does (refused when CI is set).
get_filename_component(output_dir ${OUTPUT} DIRECTORY)
get_filename_component(stem ${OUTPUT} NAME_WLE)
set(diff_image ${output_dir}/${stem}.diff.png)
set(report_text ${output_dir}/${stem}.report.txt)
set(report_json ${output_dir}/${stem}.report.json)
file(MAKE_DIRECTORY ${output_dir})
file(REMOVE ${diff_image} ${report_text} ${report_json})  # what an earlier failure left

message("${MMM} render --scene ${SCENE} -o ${OUTPUT}")
execute_process(COMMAND ${MMM} render --scene ${SCENE} -o ${OUTPUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mmm render --scene ${SCENE} failed (exit ${rc}):\n${out}${err}")
endif()

# Update mode. Same rule as `mmm golden update` and the pytest plugin's --mmm-generate: the CI
# variable set to anything but "", "false" or "0" refuses it.
if("$ENV{MMM_GOLDEN_UPDATE}" AND NOT "$ENV{MMM_GOLDEN_UPDATE}" STREQUAL "0")
  string(TOLOWER "$ENV{CI}" ci)
  if(NOT ci STREQUAL "" AND NOT ci STREQUAL "false" AND NOT ci STREQUAL "0")
    message(FATAL_ERROR "MMM_GOLDEN_UPDATE refused with CI set (CI=$ENV{CI}): goldens change only by an "
                        "explicit local command, reviewed in the commit")
  endif()
  set(same 1)
  if(EXISTS ${GOLDEN})
    # Unchanged pixels leave the file alone (git sees no change), as `mmm golden update` does.
    execute_process(COMMAND ${MMM} diff ${GOLDEN} ${OUTPUT} --quiet RESULT_VARIABLE same)
  endif()
  if(same EQUAL 0)
    message("MMM_GOLDEN_UPDATE: ${GOLDEN} unchanged")
  else()
    get_filename_component(golden_dir ${GOLDEN} DIRECTORY)
    get_filename_component(golden_name ${GOLDEN} NAME)
    # A copy beside the golden, then a rename: an interrupted update leaves the old file whole.
    file(COPY_FILE ${OUTPUT} ${golden_dir}/.${golden_name}.new)
    file(RENAME ${golden_dir}/.${golden_name}.new ${GOLDEN})
    message("MMM_GOLDEN_UPDATE: wrote ${GOLDEN} from ${OUTPUT}: look at it before you commit it")
  endif()
  return()
endif()

string(REPLACE "|" ";" diff_flags "${DIFF_FLAGS}")
execute_process(COMMAND ${MMM} diff ${GOLDEN} ${OUTPUT} ${diff_flags}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc EQUAL 0)
  return()
endif()
# The failure's evidence. The picture only exists when the images could be compared (exit 1).
execute_process(COMMAND ${MMM} diff ${GOLDEN} ${OUTPUT} ${diff_flags} -o ${diff_image} --quiet)
execute_process(COMMAND ${MMM} diff ${GOLDEN} ${OUTPUT} ${diff_flags} --json
                OUTPUT_FILE ${report_json} ERROR_QUIET)
string(REPLACE ";" " " shown_flags "${diff_flags}")
file(WRITE ${report_text} "expected: ${GOLDEN}\nactual:   ${OUTPUT}\nscene:    ${SCENE}\n"
                          "mmm diff flags: ${shown_flags}\nmmm diff exit: ${rc}\n\n${out}${err}")
set(evidence "report: ${report_text} (JSON: ${report_json})")
if(EXISTS ${diff_image})
  set(evidence "difference image: ${diff_image}\n${evidence}")
endif()
message("${OUTPUT} differs from ${GOLDEN}: mmm diff exit ${rc}\n${evidence}\n"
        "If the new picture is right, MMM_GOLDEN_UPDATE=1 ctest -R '^${NAME}$' writes it over the golden")
message(FATAL_ERROR "the render does not match its golden")
