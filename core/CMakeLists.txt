# mmm::core — the bottom of the house, what every library and program shares: diagnostics (codes,
# the one message form), the in-memory Image, the readers' limits, whole-file input, atomic
# output, byte order, finding mmm's loadable modules, and the version and pixel-contract number.
# Depends on the standard library (and the system's dlopen) only, so that a user of mmm::imagediff or mmm::raster's results gets no codec with it.
file(GLOB MMM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmm_core ${MMM_CORE_SOURCES})
add_library(mmm::core ALIAS mmm_core)
set_target_properties(mmm_core PROPERTIES EXPORT_NAME core)
# version.hpp is written into the build tree from the project's version (one number for
# `mmm --version`, the Python module and the installed headers).
# A build of some libraries alone (the determinism matrix's legs) has no mmm project version.
set(MMM_CORE_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/include)
set(MMM_VERSION_TEXT "${mmm_VERSION}")
if(NOT MMM_VERSION_TEXT)
  set(MMM_VERSION_TEXT unknown)
endif()
configure_file(include/mmm/core/version.hpp.in ${MMM_CORE_GENERATED}/mmm/core/version.hpp @ONLY)
target_include_directories(mmm_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${MMM_CORE_GENERATED}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mmm_core PRIVATE ${CMAKE_DL_LIBS} mmm::build_flags)
# Where modules are looked for besides MMM_MODULE_DIR and the executable's own folder
# (module.hpp): the install's module folder, relative to the executable (bin/../lib/mmm) and
# absolute. Every module (imageio's, loaders', the review server) is installed there.
set(MMM_MODULE_INSTALL_SUBDIR ${CMAKE_INSTALL_LIBDIR}/mmm CACHE INTERNAL "where mmm's modules are installed")
file(RELATIVE_PATH mmm_module_from_bindir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${MMM_MODULE_INSTALL_SUBDIR})
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/module.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MMM_MODULE_DIR_FROM_BINDIR="${mmm_module_from_bindir}"
  MMM_MODULE_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${MMM_MODULE_INSTALL_SUBDIR}")
install(TARGETS mmm_core EXPORT mmmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
install(DIRECTORY ${MMM_CORE_GENERATED}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# GCC 12 at -O3 reports a false -Wrestrict inside libstdc++ for `std::string + ...` chains
# (GCC bug 105651); the diagnostics messages are built that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mmm_core PRIVATE -Wno-restrict)
endif()
