# Installs the build tree into a scratch prefix, then configures and builds a tiny consumer with
# find_package(mmm CONFIG) and runs it: proves the exported package gives the five libraries (it
# draws a golden scene with mmm::scene and diffs it with mmm::imagediff) and that
# mmm_add_golden_test runs the installed mmm (mmm::mmm) in the consumer's own CTest. Then
# runs the installed mmm on a TGA: proves the OpenImageIO module is installed where it looks,
# and `mmm view` without a display: proves the installed mmm finds the installed mmm-view.
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND}
    -DMMM_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DMMM_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DMMM_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -DMMM_GENERATOR=${CMAKE_GENERATOR}
    -DMMM_SANITIZE=${MMM_SANITIZE}
    -DMMM_MODULE_SUBDIR=${CMAKE_INSTALL_LIBDIR}/mmm
    -DMMM_TGA=${PROJECT_SOURCE_DIR}/tests/data/textures/marker_rgb24.tga
    -DMMM_CTEST=${CMAKE_CTEST_COMMAND}
    -DMMM_GOLDEN_SCENE=${PROJECT_SOURCE_DIR}/golden/spot_dissolve_half
    -DMMM_OTHER_GOLDEN=${PROJECT_SOURCE_DIR}/golden/cube_t050/expected.png
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 600
  PASS_REGULAR_EXPRESSION "consumer: imagediff same matches, one pixel changed differs: 1 of 16 pixels over, max at \\(2, 1, 1\\)\nconsumer: scene spot_dissolve_half 256x256 matches its golden; one value changed: 1 pixel over, at \\(5, 3, 2\\)\nconsumer: loaded 1 triangle, morphed, drew [0-9]+ fragments, wrote tri.png: the same pixels read back\nconsumer: mmm_add_golden_test passed and refused with the installed mmm, the refusal left [^\n]*golden_scene_other_golden.diff.png and .report.txt\nconsumer: MMM_GOLDEN_UPDATE=1 rewrote a wrong golden \\(refused with CI set\\), then it passed\n.*installed mmm read a TGA")

# find_package(mmm) is clean: a project linking every installed library configures with the
# developer warnings on and prints no warning (run_find_package.cmake says what else it refuses).
add_test(NAME install.find_package_clean
  COMMAND ${CMAKE_COMMAND}
    -DMMM_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DMMM_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/find_package
    -DMMM_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch_find_package
    -DMMM_GENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_find_package.cmake)
set_tests_properties(install.find_package_clean PROPERTIES LABELS install TIMEOUT 300
  PASS_REGULAR_EXPRESSION "find_package\\(mmm\\) configured a project linking every library with no warning")
