# mmm::selftest — the built-in scenes and their expected hashes (`mmm selftest`). Needs only
# mmm::raster and mmm::morph (no files), so any compiler, flags or CPU can rebuild and run it.
file(GLOB MMM_SELFTEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmm_selftest STATIC ${MMM_SELFTEST_SOURCES})
add_library(mmm::selftest ALIAS mmm_selftest)
target_include_directories(mmm_selftest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  # FNV-1a 64, header-only: the same hash the determinism matrix uses.
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tests/determinism)
target_link_libraries(mmm_selftest PUBLIC mmm::raster mmm::morph PRIVATE mmm::build_flags)
