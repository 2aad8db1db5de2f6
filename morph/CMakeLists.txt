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
# sqrt only ever sees n·n ≥ 0, so errno is irrelevant; without this GCC keeps a libm call per
# normal and the renormalisation loop cannot vectorise. It changes no result.
target_compile_options(mmm_morph PRIVATE -fno-math-errno)
# GCC 12 at -O2 vectorises only with its "very cheap" cost model, which refuses loops that need
# an alias check or a remainder loop; the morph loops need both. Vectorising them changes no bit.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(mmm_morph PRIVATE -fvect-cost-model=dynamic)
endif()
