# femxdem: the batch runner (run, render, report, prepare, bench, scenes, presets).
file(GLOB FEMXDEM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(femxdem ${FEMXDEM_CLI_SOURCES})
# femxdem_tradeoff: `bench tradeoff` (bench/tradeoff/).
target_link_libraries(femxdem PRIVATE femxdem_engine femxdem_tradeoff CLI11::CLI11)
# Headless frames (`run --frames`, `render`, the report's figures) draw with
# the shared renderer through an offscreen GL context (offscreen/: OSMesa, or
# EGL surfaceless): built whenever the renderer is (../gui/render) and OSMesa
# and EGL are found, whatever FEMXDEM_BUILD_GUI says. Without them femxdem
# still builds, and says it has no renderer when asked for a frame.
if(FEMXDEM_BUILD_OFFSCREEN AND TARGET femxdem_render)
  add_subdirectory(offscreen)
endif()
if(TARGET femxdem_offscreen)
  target_link_libraries(femxdem PRIVATE femxdem_offscreen)
  target_compile_definitions(femxdem PRIVATE FEMXDEM_HAVE_OFFSCREEN=1)
endif()
