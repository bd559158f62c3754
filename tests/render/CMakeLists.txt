# Pixel tests of the renderer under a headless context, and the desktop
# end-to-end test under Xvfb. A separate executable: it links OSMesa/EGL
# (femxdem_offscreen), which the plain unit tests must not.
if(NOT TARGET femxdem_offscreen)
  message(STATUS "tests/render: no headless renderer (headless/CMakeLists.txt), pixel tests skipped")
  return()
endif()

file(GLOB FEMXDEM_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(femxdem_render_tests ${FEMXDEM_RENDER_TESTS})
femxdem_warnings(femxdem_render_tests)
target_link_libraries(femxdem_render_tests PRIVATE femxdem_offscreen femxdem_demo_data femxdem_catch_main)
target_compile_definitions(femxdem_render_tests PRIVATE
  FEMXDEM_REF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/ref"
  FEMXDEM_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/diff")
# llvmpipe pinned: softpipe rasterises differently and the references are llvmpipe's.
catch_discover_tests(femxdem_render_tests TEST_PREFIX "render."
  PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT 60 LABELS gl)

# The comparison of the pixel tests as a tool, for the shell tests.
add_executable(femxdem_image_compare image_compare.cpp)
femxdem_warnings(femxdem_image_compare)
target_link_libraries(femxdem_image_compare PRIVATE femxdem_render)

if(TARGET femxdem_explorer_core)
  # The explorer's simulation side (MacroSource, SimThread), no window, no GL.
  add_executable(femxdem_explorer_tests explorer_source.cpp)
femxdem_warnings(femxdem_explorer_tests)
  target_link_libraries(femxdem_explorer_tests PRIVATE femxdem_explorer_core femxdem_catch_main)
  catch_discover_tests(femxdem_explorer_tests TEST_PREFIX "render." PROPERTIES TIMEOUT 60 LABELS gl)
endif()

if(TARGET femxdem_explorer_panels)
  # The explorer's text size (ui_font.hpp): fonts and style, no window, no GL.
  add_executable(femxdem_explorer_ui_tests explorer_ui_font.cpp explorer_plot_grid.cpp explorer_widget_rows.cpp explorer_flow_row.cpp explorer_frames_archive.cpp)
  femxdem_warnings(femxdem_explorer_ui_tests)
  target_link_libraries(femxdem_explorer_ui_tests PRIVATE femxdem_explorer_panels femxdem_catch_main)
  catch_discover_tests(femxdem_explorer_ui_tests TEST_PREFIX "render." PROPERTIES TIMEOUT 60 LABELS gl)
endif()

if(TARGET femxdem-explorer)
  find_program(FEMXDEM_XVFB_RUN xvfb-run)
  find_program(FEMXDEM_XDOTOOL xdotool)
  if(FEMXDEM_XVFB_RUN AND FEMXDEM_XDOTOOL)
    # render.NAME runs NAME.sh with ARGS then its scratch folder, under Xvfb
    # with Mesa's llvmpipe (the scripts re-execute themselves in xvfb-run).
    # The scripts wait on the explorer's event log, never a fixed time, with
    # budgets that stretch on a loaded machine (lib/gui_harness.sh): the
    # timeout is an upper bound for a test that hangs, not its expected time.
    function(femxdem_gui_test name timeout)
      add_test(NAME render.${name}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${ARGN} ${CMAKE_CURRENT_BINARY_DIR}/${name})
      set_tests_properties(render.${name} PROPERTIES
        ENVIRONMENT "GALLIUM_DRIVER=llvmpipe" TIMEOUT ${timeout} LABELS gl)
    endfunction()
    # "lock range" keeps the colour bar's labels over steps.
    femxdem_gui_test(gui_color_lock 400 $<TARGET_FILE:femxdem-explorer>)
    # A real click selects a point and shows its VE.
    femxdem_gui_test(gui_click 300 $<TARGET_FILE:femxdem-explorer>)
    # The timeline: back to step 0 and forward with real key presses; side by side.
    femxdem_gui_test(gui_timeline 300 $<TARGET_FILE:femxdem-explorer>)
    # --open DIR: a run folder explored without recomputing, its VEs replayed.
    femxdem_gui_test(gui_open 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # A point never watched, clicked at a past step: its VE replayed and shown.
    femxdem_gui_test(gui_replay 300 $<TARGET_FILE:femxdem-explorer>)
    # Closing the window during a load step: gone within 1 s.
    femxdem_gui_test(gui_close 300 $<TARGET_FILE:femxdem-explorer>)
    # Continue from a past step (key B), the first run left as an overlay.
    femxdem_gui_test(gui_branch 300 $<TARGET_FILE:femxdem-explorer>)
    # --open DIR on a forged or damaged steps.bin: exit 2 and a message, no abort.
    femxdem_gui_test(gui_forged_journal 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # --open DIR --play on a run still being written follows it to its end.
    femxdem_gui_test(gui_follow 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Bad option values: exit 2 with a reason, before any window.
    femxdem_gui_test(gui_options 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # The GUI's macro view and `femxdem run --frames` of the same state agree.
    femxdem_gui_test(gui_pixels 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>
                     $<TARGET_FILE:femxdem_image_compare>)
    # Issue 35: a node field's hover read-out reads a node, not a Gauss index (docs/runs/cgm2).
    femxdem_gui_test(gui_readout 600 $<TARGET_FILE:femxdem-explorer> ${PROJECT_SOURCE_DIR})
    # Issue 35: the band text is the shown step's, angle and width visible (docs/runs/cgm2).
    femxdem_gui_test(gui_band 600 $<TARGET_FILE:femxdem-explorer> ${PROJECT_SOURCE_DIR})
    # Issue 35: Screenshot names files by the step shown and never replaces one.
    femxdem_gui_test(gui_screenshot 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35: --open hides the controls that cannot act; B says why.
    femxdem_gui_test(gui_opened_controls 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35, defect 2: after B (continue from this step) the VE and polar plot are shown.
    femxdem_gui_test(gui_branch_ve 300 $<TARGET_FILE:femxdem-explorer>)
    # Issue 35, defect 3: side by side at a past step, the compared point replayed.
    femxdem_gui_test(gui_compare_back 300 $<TARGET_FILE:femxdem-explorer>)
    # Issue 35, defect 6: one key press under a busy engine moves one step.
    femxdem_gui_test(gui_key_once 600 $<TARGET_FILE:femxdem-explorer>)
    # Issue 35, legibility: no plot title or axis label cut at 1280x800 and 1920x1080.
    femxdem_gui_test(gui_plot_labels 300 $<TARGET_FILE:femxdem-explorer>)
    # Issue 35, legibility: --ui-scale 2 and the UI-scale button scale the text.
    femxdem_gui_test(gui_ui_scale 300 $<TARGET_FILE:femxdem-explorer>
                     $<TARGET_FILE:femxdem_image_compare>)
    # Issue 35 item 4: the mesh field's history at both points, Export CSV = gauss.csv.
    femxdem_gui_test(gui_history_csv 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35 item 4: zoom and pan of the macro and VE views; picking and read-outs follow.
    femxdem_gui_test(gui_zoom_pan 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35 item 4: plot values under the cursor = macro.csv's and newton.csv's.
    femxdem_gui_test(gui_plot_readout 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35 item 4: a panel exported at W x H = the headless frame of that size.
    femxdem_gui_test(gui_panel_export 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>
                     $<TARGET_FILE:femxdem_image_compare>)
    # Issue 35 item 4: a plot exported at W x H: that size, drawn, its curve across it.
    femxdem_gui_test(gui_plot_export 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35 item 4: a step range as numbered frames from the GUI, with Cancel.
    femxdem_gui_test(gui_frames 600 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>
                     $<TARGET_FILE:femxdem_image_compare> ${PROJECT_SOURCE_DIR})
    # Issue 35 item 4: Export frames as a video through ffmpeg, or why not (no ffmpeg on the PATH).
    femxdem_gui_test(gui_frames_video 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35 item 4: a folder browser in Open (down, up, a run folder opened).
    femxdem_gui_test(gui_open_browse 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35 item 4: the disc and contact under the cursor in the VE view = the VE snapshot's.
    femxdem_gui_test(gui_ve_readout 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35: the localisation indicator's fields and band onset on the timeline.
    femxdem_gui_test(gui_onset 300 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>)
    # Issue 35 item 2: a run folder's replays show progress, cancel, run side
    # by side and start from keyframes (a copy of docs/runs/cgm2).
    femxdem_gui_test(gui_replay_progress 900 $<TARGET_FILE:femxdem-explorer> $<TARGET_FILE:femxdem>
                     ${PROJECT_SOURCE_DIR})
  else()
    message(STATUS "tests/render: xvfb-run or xdotool missing, GUI end-to-end test skipped")
  endif()
endif()
