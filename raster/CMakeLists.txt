# mmm::raster — the fixed-function pipeline. Knows nothing of files.
file(GLOB MMM_RASTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmm_raster ${MMM_RASTER_SOURCES})
add_library(mmm::raster ALIAS mmm_raster)
set_target_properties(mmm_raster PROPERTIES EXPORT_NAME raster)
target_include_directories(mmm_raster PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mmm_raster PUBLIC glm::glm Threads::Threads PRIVATE mmm::build_flags)
install(TARGETS mmm_raster EXPORT mmmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
