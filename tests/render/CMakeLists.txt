# Pixel tests of the renderer under a headless context, and the desktop
# end-to-end test under Xvfb. A separate executable: it links OSMesa/EGL
# (femxdem_offscreen), which the plain unit tests must not.
if(NOT TARGET femxdem_offscreen)
  message(STATUS "tests/render: no headless renderer (headless/CMakeLists.txt), pixel tests skipped")
  return()
endif()

file(GLOB FEMXDEM_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(femxdem_render_tests ${FEMXDEM_RENDER_TESTS})
target_link_libraries(femxdem_render_tests PRIVATE femxdem_offscreen femxdem_demo_data femxdem_catch_main)
target_compile_definitions(femxdem_render_tests PRIVATE
  FEMXDEM_REF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/ref"
  FEMXDEM_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/diff")
# llvmpipe pinned: softpipe rasterises differently and the references are llvmpipe's.
catch_discover_tests(femxdem_render_tests TEST_PREFIX "render."
  PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT 60 LABELS gl)

# The comparison of the pixel tests as a tool, for the shell tests.
add_executable(femxdem_image_compare image_compare.cpp)
target_link_libraries(femxdem_image_compare PRIVATE femxdem_render)

if(TARGET femxdem_explorer_core)
  # The explorer's simulation side (MacroSource, SimThread), no window, no GL.
  add_executable(femxdem_explorer_tests explorer_source.cpp)
  target_link_libraries(femxdem_explorer_tests PRIVATE femxdem_explorer_core femxdem_catch_main)
  catch_discover_tests(femxdem_explorer_tests TEST_PREFIX "render." PROPERTIES TIMEOUT 60)
endif()

if(TARGET femxdem-explorer)
  find_program(FEMXDEM_XVFB_RUN xvfb-run)
  find_program(FEMXDEM_XDOTOOL xdotool)
  if(FEMXDEM_XVFB_RUN AND FEMXDEM_XDOTOOL)
    add_test(NAME render.gui_click
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_click.sh $<TARGET_FILE:femxdem-explorer>
              ${CMAKE_CURRENT_BINARY_DIR}/gui_click)
    set_tests_properties(render.gui_click PROPERTIES
      ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT 60 LABELS gl)
    # The timeline: back to step 0 and forward with real key presses.
    add_test(NAME render.gui_timeline
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_timeline.sh $<TARGET_FILE:femxdem-explorer>
              ${CMAKE_CURRENT_BINARY_DIR}/gui_timeline)
    set_tests_properties(render.gui_timeline PROPERTIES
      ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT 90 LABELS gl)
    # --open DIR: a run folder explored without recomputing, its VEs replayed.
    add_test(NAME render.gui_open
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_open.sh $<TARGET_FILE:femxdem-explorer>
              $<TARGET_FILE:femxdem> ${CMAKE_CURRENT_BINARY_DIR}/gui_open)
    set_tests_properties(render.gui_open PROPERTIES
      ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT 120 LABELS gl)
    # A point never watched, clicked at a past step: its VE replayed and shown.
    add_test(NAME render.gui_replay
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_replay.sh $<TARGET_FILE:femxdem-explorer>
              ${CMAKE_CURRENT_BINARY_DIR}/gui_replay)
    set_tests_properties(render.gui_replay PROPERTIES
      ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT 90 LABELS gl)
    # The GUI's macro view and `femxdem run --frames` of the same state agree.
    add_test(NAME render.gui_pixels
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_pixels.sh $<TARGET_FILE:femxdem-explorer>
              $<TARGET_FILE:femxdem> $<TARGET_FILE:femxdem_image_compare>
              ${CMAKE_CURRENT_BINARY_DIR}/gui_pixels)
    set_tests_properties(render.gui_pixels PROPERTIES
      ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT 60 LABELS gl)
  else()
    message(STATUS "tests/render: xvfb-run or xdotool missing, GUI end-to-end test skipped")
  endif()
endif()
