# mmm_det_core (the scene dump and the hashed work) and mmm-det-driver. Included by
# tests/determinism/CMakeLists.txt in the normal build and by matrix/CMakeLists.txt in every
# matrix configuration; both need only mmm::raster, mmm::morph and mmm::build_flags.
set(MMM_DET_DIR ${CMAKE_CURRENT_LIST_DIR})
add_library(mmm_det_core STATIC ${MMM_DET_DIR}/scene_dump.cpp ${MMM_DET_DIR}/scene_hashes.cpp)
target_include_directories(mmm_det_core PUBLIC ${MMM_DET_DIR})
target_link_libraries(mmm_det_core PUBLIC mmm::raster mmm::morph PRIVATE mmm::build_flags)
add_executable(mmm-det-driver ${MMM_DET_DIR}/det_driver.cpp)
target_link_libraries(mmm-det-driver PRIVATE mmm_det_core mmm::build_flags)
