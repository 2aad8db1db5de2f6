# Tests of `mmm view` (tools/view): the real binary in its own Xvfb (view_test.sh says what each
# checks). Skipped (exit 77) without Xvfb, xwd or ImageMagick, or when mmm has no window.
foreach(mode no-display bad-script saved-frame quad-warning settings keyframe-playback model-playback inspect)
  add_test(NAME view.${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh ${mode} $<TARGET_FILE:mmm> ${PROJECT_SOURCE_DIR}/golden
            ${CMAKE_CURRENT_BINARY_DIR}/${mode})
  set_tests_properties(view.${mode} PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS view)
endforeach()

# A drag and drop as a file manager does it (XDND, tests/view/xdnd_drop.cpp, an Xlib client), and
# clicks as a mouse makes them.
find_package(X11 QUIET)
if(X11_FOUND AND MMM_VIEW_WINDOW)
  add_executable(xdnd_drop xdnd_drop.cpp)
  target_link_libraries(xdnd_drop PRIVATE X11::X11 mmm::build_flags)
  add_test(NAME view.xdnd-drop
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh xdnd-drop $<TARGET_FILE:mmm> ${PROJECT_SOURCE_DIR}/golden
            ${CMAKE_CURRENT_BINARY_DIR}/xdnd-drop $<TARGET_FILE:xdnd_drop>)
  set_tests_properties(view.xdnd-drop PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS view)
  # Clicks on the picture in inspect mode (tests/view/x_click.cpp, an Xlib client).
  add_executable(x_click x_click.cpp)
  target_link_libraries(x_click PRIVATE X11::X11 mmm::build_flags)
  add_test(NAME view.inspect-click
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh inspect-click $<TARGET_FILE:mmm> ${PROJECT_SOURCE_DIR}/golden
            ${CMAKE_CURRENT_BINARY_DIR}/inspect-click $<TARGET_FILE:x_click>)
  set_tests_properties(view.inspect-click PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS view)
else()
  message(STATUS "view.xdnd-drop, view.inspect-click: Xlib (libx11-dev) or the viewer's window missing, not built")
endif()

# In-process: the display frames of animations, the scene writer against the reader, the
# script's state changes, the conversion of the frame into the window's texture against
# Framebuffer::to_rgba8, the session's glTF playback from the file read once, and the pixel
# inspector's trace against mmm trace's of the same scene.
add_executable(view_tests animation_view_test.cpp inspect_test.cpp scene_writer_test.cpp script_test.cpp
                          view_session_test.cpp write_rgba8_test.cpp)
target_compile_definitions(view_tests PRIVATE MMM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/golden")
target_link_libraries(view_tests PRIVATE mmm_view mmm::build_flags GTest::gtest_main)
gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS view)

# Only mmm-view links SDL2 (and with it X11, Wayland and the audio libraries): mmm itself must
# not, or every command would load them at start-up.
add_test(NAME view.mmm-links-no-sdl
  COMMAND sh -c "readelf -d \"$1\" | grep NEEDED && ! readelf -d \"$1\" | grep -q 'libSDL2'" sh $<TARGET_FILE:mmm>)
set_tests_properties(view.mmm-links-no-sdl PROPERTIES LABELS view)
