# common: what mmm and mmm-view share (the render flags); mmm: the commands; view: mmm-view.
add_subdirectory(common)
add_subdirectory(mmm)
add_subdirectory(view)
if(MMM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# docs-figures: the pictures and trace listings of docs/walkthrough.md, drawn by mmm itself
# (tools/docs_figures.py writes docs/figures/ and the listings); `ctest -R docs.figures`
# renders them again and fails when they are no longer what mmm draws.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_custom_target(docs-figures
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs_figures.py --mmm $<TARGET_FILE:mmm> --write
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Drawing docs/figures and the listings of docs/walkthrough.md with mmm"
    VERBATIM)
  add_dependencies(docs-figures mmm)
endif()
