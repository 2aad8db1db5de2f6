# `mmm view` (this folder): the state, script, session and command line always build; the
# window needs SDL2 and Dear ImGui (Debian: libsdl2-dev, libimgui-dev, whose static libimgui.a
# has the SDL2 platform backend; the SDL_Renderer drawing of ImGui is this folder's own).
# Without them `mmm view` says so and exits 1. The window is its own program, mmm-view, which
# `mmm view` runs (tools/mmm/view_launch.cpp): only it links SDL2, so no other command pays for
# SDL2's libraries. The flags are tools/common's (mmm_tool_flags), as mmm's are; nothing here
# includes tools/mmm.
add_library(mmm_view STATIC view_command.cpp view_state.cpp view_animation.cpp view_session.cpp view_inspect.cpp)
target_include_directories(mmm_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmm_view PUBLIC mmm_tool_flags mmm::scene PRIVATE mmm::build_flags)
find_package(SDL2 QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
endif()
if(SDL2_FOUND AND IMGUI_FOUND)
  target_sources(mmm_view PRIVATE view_window.cpp view_inspect_panel.cpp imgui_sdl_renderer.cpp)
  # imgui.pc names no include folder for the backends; they sit in its backends/ folder.
  target_include_directories(mmm_view SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS} ${IMGUI_INCLUDEDIR}/backends)
  target_link_libraries(mmm_view PRIVATE PkgConfig::IMGUI SDL2::SDL2)
  set(MMM_VIEW_WINDOW ON CACHE INTERNAL "mmm view has its window")
else()
  message(STATUS "mmm view: SDL2 or Dear ImGui not found, building it without its window")
  target_sources(mmm_view PRIVATE view_window_unavailable.cpp)
  set(MMM_VIEW_WINDOW OFF CACHE INTERNAL "mmm view has its window")
endif()
add_executable(mmm-view main.cpp)
target_link_libraries(mmm-view PRIVATE mmm_view mmm::build_flags)
add_dependencies(mmm mmm-view)  # `mmm view` needs it next to mmm
install(TARGETS mmm-view)
