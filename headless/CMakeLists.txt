# femxdem: the batch runner (run, render, report, prepare, bench, scenes, presets).
file(GLOB FEMXDEM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(femxdem ${FEMXDEM_CLI_SOURCES})
# femxdem_tradeoff: `bench tradeoff` (bench/tradeoff/).
target_link_libraries(femxdem PRIVATE femxdem_engine femxdem_tradeoff CLI11::CLI11)
# MPI ranks (parallel/ranks.hpp): with MPI found, `mpirun -np N femxdem run`
# spreads the Gauss points' VEs over the ranks (femxdem_mpi, the only target
# that links MPI); without it, one process (ranks_serial.cpp). The engine
# knows only the interface (coupling/ve_distribution.hpp).
if(FEMXDEM_WITH_MPI)
  file(GLOB FEMXDEM_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/mpi/*.cpp)
  add_library(femxdem_mpi STATIC ${FEMXDEM_MPI_SOURCES})
  target_link_libraries(femxdem_mpi PUBLIC femxdem_engine MPI::MPI_CXX)
  target_link_libraries(femxdem PRIVATE femxdem_mpi)
  target_compile_definitions(femxdem PRIVATE FEMXDEM_HAVE_MPI=1)
else()
  target_sources(femxdem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/parallel/ranks_serial.cpp)
endif()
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
