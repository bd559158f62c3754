# femxdem-explorer: Dear ImGui + GLFW shell around the shared renderer.
# GLFW loads libGL itself; we link no GL library (entry points come through
# glfwGetProcAddress), and never femxdem_offscreen (OSMesa) here.
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
add_executable(femxdem-explorer main.cpp demo_source.cpp sim_thread.cpp)
target_link_libraries(femxdem-explorer PRIVATE femxdem_render femxdem_demo_data glfw Threads::Threads)
