# The `mmm` command line: its commands, one file each (commands.hpp), and the helpers only
# they use. The flags, argument parsing and message printing it shares with mmm-view are
# tools/common's mmm_tool_flags; the scene itself is mmm::scene (scene/).
find_package(nlohmann_json REQUIRED)
# pugixml reads the JUnit files `mmm golden merge` joins; cpp-httplib is `mmm golden review`'s
# local HTTP server (Debian builds it as a shared library, described by pkg-config).
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# Everything but main.cpp goes into a static library so the CLI tests can call the commands'
# helpers in-process.
file(GLOB MMM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MMM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(mmm_cli STATIC ${MMM_CLI_SOURCES})
target_include_directories(mmm_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No OpenImageIO here: image files go through mmm::imageio, the one place that uses it.
target_link_libraries(mmm_cli PUBLIC mmm_tool_flags mmm::scene mmm::core mmm::imageio mmm::loaders mmm::morph
  mmm::raster mmm::imagediff mmm::selftest nlohmann_json::nlohmann_json
  PRIVATE pugixml::pugixml PkgConfig::CPP_HTTPLIB mmm::build_flags)
add_executable(mmm main.cpp)
target_link_libraries(mmm PRIVATE mmm_cli mmm::build_flags)
# Exported as mmm::mmm, for mmm_add_golden_test and any build that runs mmm.
install(TARGETS mmm EXPORT mmmTargets)
