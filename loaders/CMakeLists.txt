# mmm::loaders — the mesh formats: OBJ + MTL (src/obj), MD2 (src/md2), glTF 2.0 (src/gltf), and
# what they share (src/io: text scanning, float parsing, the asset path policy, JSON bounds).
# Textures are decoded by mmm::imageio.
file(GLOB MMM_LOADERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
# Other mesh formats (3DS, Collada, FBX, ...) through assimp, which runs in a process of its own,
# mmm-assimp-read (assimp_module/), started when such a file is read: no program that links the
# loaders maps libassimp. Built only where assimp is found; without it those files are a clear
# format-unavailable error (src/assimp/assimp_process_absent.cpp).
option(MMM_LOADERS_ASSIMP_MODULE "Build mmm-assimp-read, the reader of other mesh formats (needs assimp)" ON)
if(MMM_LOADERS_ASSIMP_MODULE)
  find_package(assimp CONFIG QUIET)
  if(NOT assimp_FOUND)
    message(STATUS "assimp not found: mmm_assimp (3DS, Collada, FBX, ... meshes) is not built")
  endif()
endif()
if(MMM_LOADERS_ASSIMP_MODULE AND assimp_FOUND)
  list(REMOVE_ITEM MMM_LOADERS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/assimp/assimp_process_absent.cpp)
  list(APPEND MMM_LOADERS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/assimp_module/assimp_wire.cpp)
  set(mmm_build_assimp_module ON)
else()
  list(REMOVE_ITEM MMM_LOADERS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/assimp/assimp_process.cpp)
  set(mmm_build_assimp_module OFF)
endif()
# Test only: the glTF accessor reader of a byte-order bug (src/gltf/gltf_accessor.cpp), for the
# determinism matrix's s390x byte-swap test.
option(MMM_LOADERS_BREAK_BYTE_ORDER "Test only: read glTF buffers in the CPU's byte order" OFF)
add_library(mmm_loaders ${MMM_LOADERS_SOURCES})
add_library(mmm::loaders ALIAS mmm_loaders)
set_target_properties(mmm_loaders PROPERTIES EXPORT_NAME loaders)
target_include_directories(mmm_loaders PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(mmm_loaders PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/assimp_module)
# glTF: tinygltf (header-only; gltf/gltf_reader.cpp compiles its implementation) and nlohmann-json.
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
target_link_libraries(mmm_loaders PUBLIC mmm::core mmm::imageio glm::glm Threads::Threads PRIVATE ${CMAKE_DL_LIBS} mmm::build_flags)
if(mmm_build_assimp_module)
  # mmm-assimp-read is looked for where the modules are (core::module_folders).
  add_subdirectory(assimp_module)
endif()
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
# Float output (float_to_chars): std::to_chars where the standard library has it.
check_cxx_source_compiles("#include <charconv>
int main() { char t[32]; return std::to_chars(t, t + 32, 1.5f).ptr == t; }" MMM_HAVE_FLOAT_TO_CHARS)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/io/float_chars.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MMM_HAVE_FLOAT_TO_CHARS=$<BOOL:${MMM_HAVE_FLOAT_TO_CHARS}>)
if(NOT MMM_HAVE_FLOAT_FROM_CHARS)
  if(NOT TARGET FastFloat::fast_float)  # a cross build may define it (tests/determinism/matrix)
    find_package(FastFloat CONFIG)
  endif()
  if(NOT TARGET FastFloat::fast_float)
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
