# femxdem: the batch runner (run, prepare, bench; later render and report).
file(GLOB FEMXDEM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(femxdem ${FEMXDEM_CLI_SOURCES})
# femxdem_tradeoff: `bench tradeoff` (bench/tradeoff/).
target_link_libraries(femxdem PRIVATE femxdem_engine femxdem_tradeoff CLI11::CLI11)
# Headless frames (`run --frames`, `render`) use the shared renderer through an
# offscreen GL context (OSMesa or EGL surfaceless); built with the GUI part.
if(FEMXDEM_BUILD_GUI)
  target_link_libraries(femxdem PRIVATE femxdem_offscreen)
  target_compile_definitions(femxdem PRIVATE FEMXDEM_HAVE_OFFSCREEN=1)
endif()
