# femxdem-explorer: Dear ImGui + GLFW shell around the shared renderer.
# GLFW loads libGL itself; we link no GL library (entry points come through
# glfwGetProcAddress), and never femxdem_offscreen (OSMesa) here.
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
# The simulation side of the explorer (no GL): the source driving the coupled
# run and the simulation thread. A library so tests drive it without a window.
add_library(femxdem_explorer_core STATIC macro_source.cpp sim_thread.cpp analysis_overlay.cpp)
target_include_directories(femxdem_explorer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(femxdem_explorer_core PUBLIC femxdem_engine Threads::Threads)
add_executable(femxdem-explorer main.cpp analysis_controls.cpp)
target_link_libraries(femxdem-explorer PRIVATE femxdem_explorer_core femxdem_render glfw)
