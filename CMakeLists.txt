cmake_minimum_required(VERSION 3.25)
project(femxdem VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O2 rather than CMake's default -O3 for Release: the project promises -O2.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")

option(FEMXDEM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FEMXDEM_BUILD_GUI "Build the desktop explorer (needs GLFW + Dear ImGui)" ON)
option(FEMXDEM_BUILD_OFFSCREEN
  "Build headless frames (femxdem render, run --frames, the report's figures) when OSMesa, EGL and the renderer's libraries are found"
  ON)
option(FEMXDEM_BUILD_TESTS "Build the Catch2 test suite" ON)

# Determinism: no fused multiply-add contraction, so results do not depend on
# how the compiler schedules arithmetic (same rule as Box2D v3).
add_compile_options(-ffp-contract=off)
# Warnings are set per target (femxdem_warnings(<target>), FEMXDEM_WERROR):
# ours only, not the third-party code some targets compile.
include(cmake/femxdem_warnings.cmake)
if(FEMXDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The browser build (gui/web/, scripts/build-web.sh: emcmake cmake -S . -B build-web):
# engine, renderer and explorer panels only, dependencies set up there.
if(EMSCRIPTEN)
  add_subdirectory(gui/web)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# MPI (OpenMPI: libopenmpi-dev) is optional: found, `femxdem run` spreads the
# VEs over mpirun's ranks (headless/parallel/); not found, or FEMXDEM_MPI=OFF,
# the same program on one process. Never in the browser build (above).
option(FEMXDEM_MPI "Build MPI ranks into femxdem when MPI is found" ON)
set(FEMXDEM_WITH_MPI OFF)
if(FEMXDEM_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(FEMXDEM_WITH_MPI ON)
  endif()
endif()
message(STATUS "femxdem: MPI ranks ${FEMXDEM_WITH_MPI}")

enable_testing()

add_subdirectory(engine)
# The renderer (gui/render) draws for the desktop explorer and for the CLI's
# headless frames alike, so it comes first and on its own: the headless GL
# context (headless/offscreen) and with it `femxdem render`, `run --frames`
# and the report's figures are built whenever their libraries are there,
# whether the desktop explorer is (FEMXDEM_BUILD_GUI) or not.
add_subdirectory(gui/render)
add_subdirectory(headless)
add_subdirectory(gui)
add_subdirectory(bench)
if(FEMXDEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
