cmake_minimum_required(VERSION 3.25)
project(mmm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mmm CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE mmm::core mmm::imageio mmm::loaders mmm::morph mmm::raster mmm::imagediff mmm::scene)
# The package's helper: the installed mmm renders a golden scene, mmm diff compares it exactly.
# MMM_GOLDEN_SCENE is a folder holding scene.json and expected.png; MMM_OTHER_GOLDEN an image of
# the same size with other pixels, which the second test must be refused against.
enable_testing()
mmm_add_golden_test(NAME golden_scene SCENE ${MMM_GOLDEN_SCENE}/scene.json GOLDEN ${MMM_GOLDEN_SCENE}/expected.png)
mmm_add_golden_test(NAME golden_scene_other_golden SCENE ${MMM_GOLDEN_SCENE}/scene.json GOLDEN ${MMM_OTHER_GOLDEN}
                    FAIL 0.004 FAIL_PERCENT 2)
set_tests_properties(golden_scene_other_golden PROPERTIES WILL_FAIL TRUE)
# MMM_UPDATE_GOLDEN: a scratch copy of MMM_OTHER_GOLDEN that run_consumer.cmake lets
# MMM_GOLDEN_UPDATE=1 rewrite with the render (label "update", run only by that script's steps).
if(MMM_UPDATE_GOLDEN)
  mmm_add_golden_test(NAME golden_scene_update SCENE ${MMM_GOLDEN_SCENE}/scene.json GOLDEN ${MMM_UPDATE_GOLDEN})
  set_tests_properties(golden_scene_update PROPERTIES LABELS update)
endif()
