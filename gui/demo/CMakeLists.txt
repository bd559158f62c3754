# Test data for the renderer (see include/femxdem/demo/demo_data.hpp: not
# physics, used by the pixel tests) and the headless PNG demo tool.
add_library(femxdem_demo_data STATIC src/demo_data.cpp)
femxdem_warnings(femxdem_demo_data)
target_include_directories(femxdem_demo_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(femxdem_demo_data PUBLIC femxdem_engine)

add_executable(femxdem_render_demo render_demo.cpp)
femxdem_warnings(femxdem_render_demo)
target_link_libraries(femxdem_render_demo PRIVATE femxdem_demo_data femxdem_offscreen)
