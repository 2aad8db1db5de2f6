# mmm::loaders — OBJ/MTL reading and writing, image file I/O. PNG goes through libpng and OpenEXR
# through OpenEXR, directly; every other image format through OpenImageIO in the mmm_oiio module
# (oiio_module/), which the loaders open with dlopen only when such a file is met, so no program
# that links the loaders maps OpenImageIO's few hundred libraries before it needs them.
# The cross builds of the determinism matrix (tests/determinism/matrix) turn both off: their
# targets have libpng and zlib but no OpenEXR or OpenImageIO, and link statically. So does the
# clang-libcxx preset: Debian's OpenEXR and OpenImageIO are built against libstdc++ and their C++
# interfaces pass standard-library types, which code built against libc++ cannot call. Reading an EXR
# file or a format of the module is then a clear error (src/*_absent.cpp).
option(MMM_LOADERS_OPENEXR "Read and write OpenEXR files (needs OpenEXR 3)" ON)
option(MMM_LOADERS_OIIO_MODULE "Build and load the mmm_oiio module for other image formats" ON)
find_package(PNG REQUIRED)
file(GLOB MMM_LOADERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM MMM_LOADERS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/exr_codec_absent.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/oiio_module_absent.cpp)
if(MMM_LOADERS_OPENEXR)
  find_package(OpenEXR 3 REQUIRED CONFIG)
else()
  list(TRANSFORM MMM_LOADERS_SOURCES REPLACE "/exr_codec\\.cpp$" "/exr_codec_absent.cpp")
endif()
# Test only: the glTF accessor reader of a byte-order bug (src/gltf_accessor.cpp), for the
# determinism matrix's s390x byte-swap test.
option(MMM_LOADERS_BREAK_BYTE_ORDER "Test only: read glTF buffers in the CPU's byte order" OFF)
if(NOT MMM_LOADERS_OIIO_MODULE)
  list(TRANSFORM MMM_LOADERS_SOURCES REPLACE "/oiio_module\\.cpp$" "/oiio_module_absent.cpp")
endif()
add_library(mmm_loaders ${MMM_LOADERS_SOURCES})
add_library(mmm::loaders ALIAS mmm_loaders)
set_target_properties(mmm_loaders PROPERTIES EXPORT_NAME loaders)
target_include_directories(mmm_loaders PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(mmm_loaders PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/oiio_module)
# glTF: tinygltf (header-only; gltf_reader.cpp compiles its implementation) and nlohmann-json.
# Only their include folders are used, privately, so the installed static library names no
# imported target of theirs and the package needs no find_dependency for them.
# (A cross build that cannot use the host's package files defines both targets itself first.)
if(NOT TARGET TinyGLTF::TinyGLTF)
  find_package(TinyGLTF REQUIRED CONFIG)
endif()
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json REQUIRED)
endif()
get_target_property(mmm_tinygltf_include TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(mmm_json_include nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(mmm_loaders SYSTEM PRIVATE ${mmm_tinygltf_include} ${mmm_json_include})
target_link_libraries(mmm_loaders PUBLIC glm::glm Threads::Threads
  PRIVATE PNG::PNG $<$<BOOL:${MMM_LOADERS_OPENEXR}>:OpenEXR::OpenEXR> ${CMAKE_DL_LIBS} mmm::build_flags)
# Where the module is looked for besides MMM_MODULE_DIR and the executable's own folder: the
# install's module folder, relative to the executable's (bin/../lib/mmm) and absolute.
set(MMM_MODULE_INSTALL_SUBDIR ${CMAKE_INSTALL_LIBDIR}/mmm)
file(RELATIVE_PATH mmm_module_from_bindir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${MMM_MODULE_INSTALL_SUBDIR})
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/oiio_module.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MMM_MODULE_DIR_FROM_BINDIR="${mmm_module_from_bindir}"
  MMM_MODULE_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${MMM_MODULE_INSTALL_SUBDIR}")
if(MMM_LOADERS_BREAK_BYTE_ORDER)
  target_compile_definitions(mmm_loaders PRIVATE MMM_LOADERS_BREAK_BYTE_ORDER)
endif()
# Float parsing (mmm/loaders/float_chars.hpp): the standard library's std::from_chars where it has
# the floating-point overloads, else fast_float (header-only, used privately).
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("#include <version>
#ifndef __cpp_lib_to_chars
#error no floating-point from_chars
#endif
int main() {}" MMM_HAVE_FLOAT_FROM_CHARS)
if(NOT MMM_HAVE_FLOAT_FROM_CHARS)
  find_package(FastFloat CONFIG)
  if(NOT FastFloat_FOUND)
    message(FATAL_ERROR "This standard library has no floating-point std::from_chars; mmm then "
                        "parses floats with fast_float (Debian: libfast-float-dev), which was not found")
  endif()
  get_target_property(mmm_fast_float_include FastFloat::fast_float INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(mmm_loaders SYSTEM PRIVATE ${mmm_fast_float_include})
endif()
install(TARGETS mmm_loaders EXPORT mmmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# GCC 12 at -O3 reports a false -Wrestrict inside libstdc++ for `std::string + ...` chains
# (GCC bug 105651); the diagnostics messages are built that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mmm_loaders PRIVATE -Wno-restrict)
endif()
if(MMM_LOADERS_OIIO_MODULE)
  add_subdirectory(oiio_module)
endif()
