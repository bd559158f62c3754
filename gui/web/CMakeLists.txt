# The browser build: the engine, the renderer and the explorer's panels,
# compiled by Emscripten to WebAssembly + WebGL2 (scripts/build-web.sh runs
# `emcmake cmake -S . -B build-web`; the top-level CMakeLists.txt comes here
# when EMSCRIPTEN is set and builds nothing else: no CLI, no tests).
#
# Dependencies, all from Debian (scripts/setup-web.sh): Emscripten's frozen
# system-library cache; the host's header-only Eigen and nlohmann/json, and
# stb for the PNG code (seen through a folder that holds only them, never
# /usr/include itself, whose libc headers are not Emscripten's); Dear ImGui's
# core sources from the Debian source package (libimgui-dev has only a
# prebuilt x86-64 library), compiled here.
set(FEMXDEM_IMGUI_SOURCE_DIR "" CACHE PATH "Dear ImGui 1.86 sources (scripts/setup-web.sh prints it)")
if(NOT EXISTS "${FEMXDEM_IMGUI_SOURCE_DIR}/imgui.cpp")
  message(FATAL_ERROR "FEMXDEM_IMGUI_SOURCE_DIR='${FEMXDEM_IMGUI_SOURCE_DIR}' has no imgui.cpp: run scripts/build-web.sh")
endif()

# Host headers, one symlinked folder per library.
set(FEMXDEM_HOST_INCLUDE ${PROJECT_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${FEMXDEM_HOST_INCLUDE})
foreach(dir nlohmann stb)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} missing (Debian packages nlohmann-json3-dev, libstb-dev)")
  endif()
  file(CREATE_LINK /usr/include/${dir} ${FEMXDEM_HOST_INCLUDE}/${dir} SYMBOLIC)
endforeach()
if(NOT EXISTS /usr/include/eigen3/Eigen/Core)
  message(FATAL_ERROR "/usr/include/eigen3 missing (Debian package libeigen3-dev)")
endif()
add_library(Eigen3::Eigen INTERFACE IMPORTED)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${FEMXDEM_HOST_INCLUDE})
# What gui/render/CMakeLists.txt looks for, given here.
set(FEMXDEM_STB_DIR ${FEMXDEM_HOST_INCLUDE} CACHE PATH "" FORCE)
set(FEMXDEM_IMGUI_GL3_SOURCE_DIR ${FEMXDEM_IMGUI_SOURCE_DIR}/backends CACHE PATH "" FORCE)
set(FEMXDEM_IMGUI_BACKENDS_DIR ${FEMXDEM_IMGUI_SOURCE_DIR}/backends CACHE PATH "" FORCE)

# Exceptions are how the engine reports bad input and failed steps; the
# explorer catches them. Emscripten's default build would abort instead.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

# The engine on its own thread (a Web Worker sharing the module's memory), as
# on the desktop: the page draws and answers clicks while a load step
# computes. Threads need SharedArrayBuffer, which browsers give only to a
# cross-origin-isolated page: scripts/web_server.py sends the two headers.
# OFF: no threads, the engine steps in the page's main loop (SimStepper) and
# the page freezes during a load step, but any static file server will do.
option(FEMXDEM_WEB_THREADS "Browser build: the engine on a worker thread (needs COOP/COEP headers)" ON)
if(FEMXDEM_WEB_THREADS)
  add_compile_options(-pthread)
  add_link_options(-pthread)
endif()

# Dear ImGui, the same version as the desktop's headers; its GLFW back end
# runs on Emscripten's GLFW (a JavaScript library shipped with Emscripten).
add_library(femxdem_imgui STATIC
  ${FEMXDEM_IMGUI_SOURCE_DIR}/imgui.cpp
  ${FEMXDEM_IMGUI_SOURCE_DIR}/imgui_draw.cpp
  ${FEMXDEM_IMGUI_SOURCE_DIR}/imgui_tables.cpp
  ${FEMXDEM_IMGUI_SOURCE_DIR}/imgui_widgets.cpp
  ${FEMXDEM_IMGUI_SOURCE_DIR}/backends/imgui_impl_glfw.cpp)
target_include_directories(femxdem_imgui SYSTEM PUBLIC ${FEMXDEM_IMGUI_SOURCE_DIR})
target_compile_options(femxdem_imgui PRIVATE -w)  # third-party code

add_subdirectory(${PROJECT_SOURCE_DIR}/engine ${PROJECT_BINARY_DIR}/engine)
add_subdirectory(${PROJECT_SOURCE_DIR}/gui/render ${PROJECT_BINARY_DIR}/gui/render)
add_subdirectory(${PROJECT_SOURCE_DIR}/gui/explorer ${PROJECT_BINARY_DIR}/gui/explorer)

# femxdem-explorer.html/.js/.wasm at the top of the build folder.
add_executable(femxdem-explorer main_web.cpp)
femxdem_warnings(femxdem-explorer)
target_link_libraries(femxdem-explorer PRIVATE femxdem_explorer_panels)
set_target_properties(femxdem-explorer PROPERTIES SUFFIX ".html"
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_options(femxdem-explorer PRIVATE
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=67108864
  # One worker made at start-up for the simulation thread: creating it later
  # would need the main loop to yield first.
  $<$<BOOL:${FEMXDEM_WEB_THREADS}>:-sPTHREAD_POOL_SIZE=1>
  # Debian's emscripten 3.1.6 fails minifying the page (htmlmin call); ours is small.
  -sMINIFY_HTML=0
  "SHELL:--shell-file ${CMAKE_CURRENT_SOURCE_DIR}/shell.html")
if(FEMXDEM_WEB_THREADS)
  target_compile_definitions(femxdem-explorer PRIVATE FEMXDEM_WEB_THREADS)
endif()
# Small run folders bundled with the page, at /runs in its file system
# (femxdem-tiny, run by the native femxdem: scripts/build-web.sh makes the
# folder and passes it here), explored as femxdem-explorer --open does.
set(FEMXDEM_WEB_RUNS_DIR "" CACHE PATH "Run folders to bundle at /runs (scripts/build-web.sh)")
if(FEMXDEM_WEB_RUNS_DIR)
  if(NOT IS_DIRECTORY "${FEMXDEM_WEB_RUNS_DIR}")
    message(FATAL_ERROR "FEMXDEM_WEB_RUNS_DIR='${FEMXDEM_WEB_RUNS_DIR}' is not a folder")
  endif()
  target_link_options(femxdem-explorer PRIVATE "SHELL:--embed-file ${FEMXDEM_WEB_RUNS_DIR}@/runs")
  file(GLOB_RECURSE bundled CONFIGURE_DEPENDS "${FEMXDEM_WEB_RUNS_DIR}/*")
  set_property(TARGET femxdem-explorer APPEND PROPERTY LINK_DEPENDS ${bundled})
endif()
set_property(TARGET femxdem-explorer APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shell.html)
# The widgets' font (gui/explorer/ui_font.hpp), at its Debian path in the
# page's file system: a page cannot read the machine's /usr/share. Without
# fonts-dejavu-core at build time the page uses ImGui's default font and says so.
set(FEMXDEM_UI_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
if(EXISTS ${FEMXDEM_UI_FONT})
  target_link_options(femxdem-explorer PRIVATE "SHELL:--embed-file ${FEMXDEM_UI_FONT}@${FEMXDEM_UI_FONT}")
  set_property(TARGET femxdem-explorer APPEND PROPERTY LINK_DEPENDS ${FEMXDEM_UI_FONT})
else()
  message(STATUS "${FEMXDEM_UI_FONT} not found (fonts-dejavu-core): the page uses ImGui's default font")
endif()
