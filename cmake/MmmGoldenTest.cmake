# mmm_add_golden_test(NAME <name> SCENE <scene.json> GOLDEN <image>
#                     [FAIL <threshold>] [FAIL_PERCENT <percent>] [HARD_FAIL <threshold>]
#                     [WARN <threshold>] [WARN_PERCENT <percent>] [HARD_WARN <threshold>])
#
# Adds the CTest test <name>: the installed `mmm` (the imported target mmm::mmm) renders
# <scene.json> to <build dir>/mmm_golden/<name>.<the golden's extension>, then `mmm diff`
# compares <image> with it. The test passes when the render succeeds and the comparison passes
# or warns (the thresholds are `mmm diff`'s flags of the same names; none given: an exact
# match, idiff's defaults). Relative SCENE and GOLDEN paths are taken from the current source
# directory. Shipped with the package: find_package(mmm) makes it available.
#
# A failure leaves <name>.diff.png (`mmm diff -o`'s difference picture, when the sizes match),
# <name>.report.txt and <name>.report.json (`mmm diff`'s report and its --json) beside the
# render, and its message names them. Update mode: with the environment variable
# MMM_GOLDEN_UPDATE=1 (`MMM_GOLDEN_UPDATE=1 ctest -R <name>`) the test writes the render over
# <image> instead of comparing, as `mmm golden update` does: a golden with the same pixels is
# left alone, and CI set (to anything but "", "false", "0") refuses it.
set(_mmm_golden_test_script ${CMAKE_CURRENT_LIST_DIR}/MmmGoldenTestRun.cmake)

function(mmm_add_golden_test)
  set(thresholds FAIL FAIL_PERCENT HARD_FAIL WARN WARN_PERCENT HARD_WARN)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;SCENE;GOLDEN;${thresholds}" "")
  foreach(required NAME SCENE GOLDEN)
    if(NOT arg_${required})
      message(FATAL_ERROR "mmm_add_golden_test: ${required} is required")
    endif()
  endforeach()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mmm_add_golden_test(${arg_NAME}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT TARGET mmm::mmm)
    message(FATAL_ERROR "mmm_add_golden_test: the package has no mmm::mmm executable")
  endif()
  get_filename_component(scene ${arg_SCENE} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  get_filename_component(golden ${arg_GOLDEN} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  get_filename_component(extension ${golden} LAST_EXT)
  set(diff_flags "")
  foreach(threshold IN LISTS thresholds)
    if(DEFINED arg_${threshold})
      string(TOLOWER ${threshold} flag)
      string(REPLACE "_" "-" flag ${flag})
      list(APPEND diff_flags --${flag} ${arg_${threshold}})
    endif()
  endforeach()
  string(REPLACE ";" "|" diff_flags "${diff_flags}")
  add_test(NAME ${arg_NAME}
    COMMAND ${CMAKE_COMMAND} -DNAME=${arg_NAME} -DMMM=$<TARGET_FILE:mmm::mmm> -DSCENE=${scene} -DGOLDEN=${golden}
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/mmm_golden/${arg_NAME}${extension} -DDIFF_FLAGS=${diff_flags}
            -P ${_mmm_golden_test_script})
endfunction()
