# The golden suite and the tools that compare images.
#
#  golden.<scene>   one CTest per folder golden/<scene>/ holding a scene.json: `mmm golden check
#                   <scene>` renders it and compares with its references exactly. On failure the
#                   HTML report is in <build>/golden-report/<scene>/index.html.
#  golden_tests     gtest: the comparison maths (imagediff_test), `mmm diff` against OpenImageIO's
#                   idiff (idiff_agreement_test), `mmm golden` and its report in headless Chromium
#                   (report_test). idiff and chromium are optional: their tests skip, saying so.
file(GLOB MMM_GOLDEN_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/golden/*/scene.json)
foreach(scene_file IN LISTS MMM_GOLDEN_SCENE_FILES)
  get_filename_component(scene_dir ${scene_file} DIRECTORY)
  get_filename_component(scene ${scene_dir} NAME)
  add_test(NAME golden.${scene}
    COMMAND mmm golden check ${scene} --golden-dir ${PROJECT_SOURCE_DIR}/golden
            --report-dir ${CMAKE_BINARY_DIR}/golden-report/${scene})
  set_tests_properties(golden.${scene} PROPERTIES LABELS golden TIMEOUT 120)
endforeach()

# The pixels never depend on the thread count: the same references must match with 1 thread and
# with an odd count that splits the 64x64 tiles unevenly (scenes with many small triangles,
# clipping and texturing).
foreach(threads 1 7)
  add_test(NAME golden.threads_${threads}
    COMMAND mmm golden check fill_rule_fan near_plane_corridor spot_dissolve_half smpl_man_to_woman
            --threads ${threads} --golden-dir ${PROJECT_SOURCE_DIR}/golden
            --report-dir ${CMAKE_BINARY_DIR}/golden-report/threads_${threads})
  set_tests_properties(golden.threads_${threads} PROPERTIES LABELS golden TIMEOUT 120)
endforeach()

find_program(MMM_IDIFF_EXECUTABLE idiff)
find_program(MMM_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(NOT MMM_IDIFF_EXECUTABLE)
  set(MMM_IDIFF_EXECUTABLE "")
endif()
if(NOT MMM_CHROMIUM_EXECUTABLE)
  set(MMM_CHROMIUM_EXECUTABLE "")
endif()

file(GLOB MMM_GOLDEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT MMM_GOLDEN_MERGE_REVIEW)
  list(REMOVE_ITEM MMM_GOLDEN_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/review_test.cpp)
endif()
add_executable(golden_tests ${MMM_GOLDEN_TEST_SOURCES})
target_link_libraries(golden_tests PRIVATE mmm_cli mmm::imagediff mmm::loaders mmm::build_flags GTest::gtest_main)
target_compile_definitions(golden_tests PRIVATE
  MMM_EXE="$<TARGET_FILE:mmm>"
  MMM_IDIFF="${MMM_IDIFF_EXECUTABLE}"
  MMM_CHROMIUM="${MMM_CHROMIUM_EXECUTABLE}"
  MMM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(golden_tests mmm)
# The browser and idiff tests start processes (OpenImageIO's start-up alone is about a second).
gtest_discover_tests(golden_tests PROPERTIES LABELS golden TIMEOUT 300)

# The review server's library (cpp-httplib, and the OpenSSL and brotli it links) is loaded by
# `mmm golden review` alone, through its module: `mmm --help` initialises none of them (the
# dynamic loader's own account), and a review run does (so the first check can fail).
if(MMM_GOLDEN_MERGE_REVIEW)
  add_test(NAME golden.review_server_not_loaded_by_help
    COMMAND sh -c "LD_DEBUG=libs \"$1\" --help 2>&1 >/dev/null | grep 'calling init' > \"$2\"; ! grep -q -e libcpp-httplib -e libssl -e libcrypto -e libbrotli \"$2\" && grep -q libc.so \"$2\""
            sh $<TARGET_FILE:mmm> ${CMAKE_CURRENT_BINARY_DIR}/help_libs.txt)
  set_tests_properties(golden.review_server_not_loaded_by_help PROPERTIES LABELS golden)
endif()

# `mmm golden check --shard K/3` as three processes, merged by `mmm golden merge`: exact counts,
# the merged JUnit equal to an unsharded run's, the empty-shard warning, refused inputs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME golden.shard_merge
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge_test.py $<TARGET_FILE:mmm>
          ${CMAKE_CURRENT_BINARY_DIR}/shard_merge)
set_tests_properties(golden.shard_merge PROPERTIES LABELS golden TIMEOUT 120)

# `mmm golden review` in headless Chromium through puppeteer-core (npm, installed by
# tools/install-deps.sh into MMM_TEST_TOOLS); skips (77) saying why when either is missing.
find_program(MMM_NODE_EXECUTABLE node)
set(MMM_TEST_TOOLS "$ENV{MMM_TEST_TOOLS}")
if(NOT MMM_TEST_TOOLS)
  set(MMM_TEST_TOOLS /opt/mmm-test-tools)
endif()
if(MMM_NODE_EXECUTABLE)
  add_test(NAME golden.review_browser
    COMMAND ${MMM_NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/review_browser_test.mjs $<TARGET_FILE:mmm>
            "${MMM_CHROMIUM_EXECUTABLE}" ${MMM_TEST_TOOLS}/node_modules ${CMAKE_CURRENT_BINARY_DIR}/review_browser)
  set_tests_properties(golden.review_browser PROPERTIES LABELS golden TIMEOUT 180 SKIP_RETURN_CODE 77)
else()
  add_test(NAME golden.review_browser COMMAND ${CMAKE_COMMAND} -E echo "golden.review_browser skipped: no node")
endif()

# `mmm morph` output against golden/morph/*.obj (cases in golden/morph/cases.cmake).
include(${PROJECT_SOURCE_DIR}/golden/morph/cases.cmake)
foreach(case IN LISTS MMM_MORPH_GOLDEN_CASES)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 a)
  list(GET fields 2 b)
  list(GET fields 3 t)
  add_test(NAME golden.morph.${name}
    COMMAND ${CMAKE_COMMAND} -DMMM=$<TARGET_FILE:mmm>
      -DA=${PROJECT_SOURCE_DIR}/golden/assets/${a} -DB=${PROJECT_SOURCE_DIR}/golden/assets/${b} -DT=${t}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/morph_${name}.obj
      -DREFERENCE=${PROJECT_SOURCE_DIR}/golden/morph/${name}.obj
      -P ${PROJECT_SOURCE_DIR}/golden/morph/check_morph.cmake)
  set_tests_properties(golden.morph.${name} PROPERTIES LABELS golden TIMEOUT 60
    PASS_REGULAR_EXPRESSION "matches")
endforeach()
