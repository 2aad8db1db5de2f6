# mmm::loaders — OBJ/MTL reading and writing, image file I/O (the one place OpenImageIO is used).
find_package(OpenImageIO REQUIRED GLOBAL)
# Debian 12's OpenImageIOTargets.cmake lists /usr/include/opencv4 even when OpenCV's headers are
# not installed, and CMake refuses to generate with a missing include path. Drop the missing
# paths once here; GLOBAL makes this fixed target the one every later find_package sees.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    set(existing)
    foreach(dir IN LISTS dirs)
      if(EXISTS "${dir}")
        list(APPEND existing "${dir}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${existing}")
  endif()
endforeach()
file(GLOB MMM_LOADERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmm_loaders ${MMM_LOADERS_SOURCES})
add_library(mmm::loaders ALIAS mmm_loaders)
set_target_properties(mmm_loaders PROPERTIES EXPORT_NAME loaders)
target_include_directories(mmm_loaders PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mmm_loaders PUBLIC glm::glm Threads::Threads PRIVATE OpenImageIO::OpenImageIO mmm::build_flags)
install(TARGETS mmm_loaders EXPORT mmmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# GCC 12 at -O3 reports a false -Wrestrict inside libstdc++ for `std::string + ...` chains
# (GCC bug 105651); the diagnostics messages are built that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mmm_loaders PRIVATE -Wno-restrict)
endif()
