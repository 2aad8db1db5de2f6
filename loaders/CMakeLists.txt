# mmm::loaders — OBJ/MTL reading and writing, image file I/O (the one place OpenImageIO is used).
find_package(OpenImageIO REQUIRED)
file(GLOB MMM_LOADERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmm_loaders ${MMM_LOADERS_SOURCES})
add_library(mmm::loaders ALIAS mmm_loaders)
set_target_properties(mmm_loaders PROPERTIES EXPORT_NAME loaders)
target_include_directories(mmm_loaders PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mmm_loaders PUBLIC glm::glm PRIVATE OpenImageIO::OpenImageIO mmm::build_flags)
install(TARGETS mmm_loaders EXPORT mmmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
