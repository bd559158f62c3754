# femxdem: the batch runner (run, render, report, prepare, bench, scenes, presets).
# One cmd_*.cpp per subcommand (commands.hpp), listed so a new one is added
# here as well as registered in main.cpp.
add_executable(femxdem
  main.cpp
  cmd_bench.cpp
  cmd_bench_floor.cpp
  cmd_bench_macro.cpp
  cmd_bench_relax.cpp
  cmd_bench_solver.cpp
  cmd_prepare.cpp
  cmd_presets.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_run_macro.cpp
  cmd_scenes.cpp
  frames.cpp
  frames_options.cpp
  newton_log.cpp
  progress.cpp
  render_replay.cpp
  cmd_keyframes.cpp
  report_ensemble.cpp
  report_solver.cpp
  run_folder.cpp
  scene_input.cpp)
target_link_libraries(femxdem PRIVATE femxdem_engine CLI11::CLI11)
femxdem_warnings(femxdem)
# MPI ranks (parallel/ranks.hpp): with MPI found, `mpirun -np N femxdem run`
# spreads the Gauss points' VEs over the ranks (femxdem_mpi, the only target
# that links MPI); without it, one process (ranks_serial.cpp). The engine
# knows only the interface (coupling/ve_distribution.hpp).
if(FEMXDEM_WITH_MPI)
  add_library(femxdem_mpi STATIC
    parallel/mpi/distribution.cpp
    parallel/mpi/partition.cpp
    parallel/mpi/ranks_mpi.cpp
    parallel/mpi/wire.cpp
    parallel/mpi/worker.cpp)
femxdem_warnings(femxdem_mpi)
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
