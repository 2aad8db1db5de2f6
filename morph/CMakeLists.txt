# mmm::morph — the morph kernel. No I/O, no images.
file(GLOB MMM_MORPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmm_morph ${MMM_MORPH_SOURCES})
add_library(mmm::morph ALIAS mmm_morph)
set_target_properties(mmm_morph PROPERTIES EXPORT_NAME morph)
target_include_directories(mmm_morph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mmm_morph PUBLIC glm::glm Threads::Threads PRIVATE mmm::build_flags)
install(TARGETS mmm_morph EXPORT mmmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Two flags for the hot loops, neither of which changes a result:
# - sqrt only ever sees n·n ≥ 0, so errno is irrelevant; without -fno-math-errno GCC keeps a
#   libm call per normal and the renormalisation loop cannot vectorise.
# - GCC 12 at -O2 vectorises only with its "very cheap" cost model, which refuses loops that need
#   an alias check or a remainder loop; the morph loops need both.
# They are source properties because those come after the target's flags on the command line,
# and mmm::build_flags' -fno-fast-math would otherwise switch math-errno back on.
set_property(SOURCE ${MMM_MORPH_SOURCES} APPEND PROPERTY COMPILE_OPTIONS -fno-math-errno
  $<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>)
