# The `mmm` command line: its commands, one file each (commands.hpp), and the helpers only
# they use. The flags, argument parsing and message printing it shares with mmm-view are
# tools/common's mmm_tool_flags; the scene itself is mmm::scene (scene/).
find_package(nlohmann_json REQUIRED)
# pugixml reads the JUnit files `mmm golden merge` joins; cpp-httplib is `mmm golden review`'s
# local HTTP server (Debian builds it as a shared library, described by pkg-config; it is linked
# only into the mmm_review module, loaded by `golden review` alone). Both are C++
# libraries Debian builds against libstdc++, so a libc++ build (the clang-libcxx preset) leaves
# merge and review out by default: they then say so ([format-unavailable], exit 2).
if(CMAKE_CXX_FLAGS MATCHES "-stdlib=libc\\+\\+")
  set(merge_review_default OFF)
else()
  set(merge_review_default ON)
endif()
option(MMM_GOLDEN_MERGE_REVIEW "build mmm golden merge and review (pugixml, cpp-httplib)" ${merge_review_default})
if(MMM_GOLDEN_MERGE_REVIEW)
  find_package(pugixml REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
endif()
# Everything but main.cpp goes into a static library so the CLI tests can call the commands'
# helpers in-process.
file(GLOB MMM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MMM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(MMM_GOLDEN_MERGE_REVIEW)
  list(REMOVE_ITEM MMM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/golden_unavailable.cpp)
else()
  list(REMOVE_ITEM MMM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/golden_merge.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/golden_review.cpp ${CMAKE_CURRENT_SOURCE_DIR}/review_server.cpp)
endif()
add_library(mmm_cli STATIC ${MMM_CLI_SOURCES})
target_include_directories(mmm_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No OpenImageIO here: image files go through mmm::imageio, the one place that uses it.
target_link_libraries(mmm_cli PUBLIC mmm_tool_flags mmm::scene mmm::core mmm::imageio mmm::loaders mmm::morph
  mmm::raster mmm::imagediff mmm::selftest nlohmann_json::nlohmann_json PRIVATE mmm::build_flags)
if(MMM_GOLDEN_MERGE_REVIEW)
  # httplib is linked by the review module only (review_module/mmm_review.h says why).
  target_link_libraries(mmm_cli PRIVATE pugixml::pugixml)
  target_include_directories(mmm_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/review_module)
  add_subdirectory(review_module)
endif()
add_executable(mmm main.cpp)
target_link_libraries(mmm PRIVATE mmm_cli mmm::build_flags)
if(MMM_GOLDEN_MERGE_REVIEW)
  # mmm needs the module at run time only; building mmm builds it.
  add_dependencies(mmm mmm_review)
endif()
# Exported as mmm::mmm, for mmm_add_golden_test and any build that runs mmm.
install(TARGETS mmm EXPORT mmmTargets)
