# The explorer: its simulation side (no GL), the panels (shared by the
# desktop and browser shells), and the desktop shell femxdem-explorer
# (Dear ImGui + GLFW). The browser shell is gui/web/.
# GLFW loads libGL itself; we link no GL library (entry points come through
# glfwGetProcAddress), and never femxdem_offscreen (OSMesa) here.

# The source driving the coupled run and what drives it: SimDriver (the
# requests' meaning), SimStepper (stepped by the GUI loop) and, where there
# are threads, SimThread. A library so tests drive it without a window.
add_library(femxdem_explorer_core STATIC macro_source.cpp kept_states.cpp open_source.cpp run_dir_source.cpp sim_driver.cpp sim_stepper.cpp analysis_overlay.cpp)
femxdem_warnings(femxdem_explorer_core)
target_include_directories(femxdem_explorer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(femxdem_explorer_core PUBLIC femxdem_engine)
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
  target_sources(femxdem_explorer_core PRIVATE sim_thread.cpp)
  target_link_libraries(femxdem_explorer_core PUBLIC Threads::Threads)
elseif(FEMXDEM_WEB_THREADS)  # -pthread is set for the whole browser build (gui/web/CMakeLists.txt)
  target_sources(femxdem_explorer_core PRIVATE sim_thread.cpp)
endif()

# The four windows, over any SimControl.
add_library(femxdem_explorer_panels STATIC panels.cpp branch_controls.cpp open_dialog.cpp preset_selector.cpp analysis_controls.cpp timeline.cpp key_presses.cpp ui_font.cpp plot_fit.cpp plot_grid.cpp color_range.cpp view_navigation.cpp panel_export.cpp export_names.cpp window_pixels.cpp widget_rows.cpp flow_row.cpp frames_archive.cpp folder_browser.cpp frame_range.cpp)
femxdem_warnings(femxdem_explorer_panels)
target_link_libraries(femxdem_explorer_panels PUBLIC femxdem_explorer_core femxdem_render)

if(NOT EMSCRIPTEN)
  find_package(glfw3 3.3 REQUIRED)
  add_executable(femxdem-explorer main.cpp)
femxdem_warnings(femxdem-explorer)
  target_link_libraries(femxdem-explorer PRIVATE femxdem_explorer_panels glfw)
endif()
