# mmm::imageio — image files: PNG through libpng and OpenEXR through OpenEXR, directly; Softimage
# PIC and PCX by mmm's own decoders; every other format through OpenImageIO in the mmm_oiio
# module (oiio_module/), which is opened with dlopen only when such a file is met, so no program
# that links imageio maps OpenImageIO's few hundred libraries before it needs them.
# The cross builds of the determinism matrix (tests/determinism/matrix) turn both off: their
# targets have libpng and zlib but no OpenEXR or OpenImageIO, and link statically. So does the
# clang-libcxx preset: Debian's OpenEXR and OpenImageIO are built against libstdc++ and their C++
# interfaces pass standard-library types, which code built against libc++ cannot call. Reading an
# EXR file or a format of the module is then a clear error (src/*_absent.cpp).
option(MMM_LOADERS_OPENEXR "Read and write OpenEXR files (needs OpenEXR 3)" ON)
option(MMM_LOADERS_OIIO_MODULE "Build and load the mmm_oiio module for other image formats" ON)
# Without libpng (the matrix's legs for CPUs Debian ships no libpng for), PNG files are refused
# with `format-unavailable` too (src/png_codec_absent.cpp).
option(MMM_IMAGEIO_PNG "Read and write PNG files (needs libpng)" ON)
if(MMM_IMAGEIO_PNG)
  find_package(PNG REQUIRED)
endif()
file(GLOB MMM_IMAGEIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM MMM_IMAGEIO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/exr_codec_absent.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/oiio_module_absent.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/png_codec_absent.cpp)
if(NOT MMM_IMAGEIO_PNG)
  list(TRANSFORM MMM_IMAGEIO_SOURCES REPLACE "/png_codec\\.cpp$" "/png_codec_absent.cpp")
  list(REMOVE_ITEM MMM_IMAGEIO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/png_bands.cpp)
endif()
find_package(Threads REQUIRED)  # the PNG writer's second thread (src/png_bands.cpp)
if(MMM_LOADERS_OPENEXR)
  find_package(OpenEXR 3 REQUIRED CONFIG)
else()
  list(TRANSFORM MMM_IMAGEIO_SOURCES REPLACE "/exr_codec\\.cpp$" "/exr_codec_absent.cpp")
endif()
if(NOT MMM_LOADERS_OIIO_MODULE)
  list(TRANSFORM MMM_IMAGEIO_SOURCES REPLACE "/oiio_module\\.cpp$" "/oiio_module_absent.cpp")
endif()
add_library(mmm_imageio ${MMM_IMAGEIO_SOURCES})
add_library(mmm::imageio ALIAS mmm_imageio)
set_target_properties(mmm_imageio PROPERTIES EXPORT_NAME imageio)
target_include_directories(mmm_imageio PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(mmm_imageio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/oiio_module)
target_link_libraries(mmm_imageio PUBLIC mmm::core
  PRIVATE $<$<BOOL:${MMM_IMAGEIO_PNG}>:PNG::PNG> Threads::Threads $<$<BOOL:${MMM_LOADERS_OPENEXR}>:OpenEXR::OpenEXR> ${CMAKE_DL_LIBS} mmm::build_flags)
install(TARGETS mmm_imageio EXPORT mmmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mmm_imageio PRIVATE -Wno-restrict)
endif()
if(MMM_LOADERS_OIIO_MODULE)
  add_subdirectory(oiio_module)
endif()
