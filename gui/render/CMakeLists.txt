# femxdem_render: frame data → OpenGL 3.3 core. Links no GL library: every
# entry point comes through load_gl() from the context creator, so the GUI
# (GLFW/GLX) and headless (OSMesa/EGL) use this very library unchanged. The
# browser build (gui/web/) compiles the same sources for WebGL2 (gl.hpp) and
# gives its own Dear ImGui and header folders (the FEMXDEM_* paths below).
#
# On the desktop it is built for the explorer (FEMXDEM_BUILD_GUI) and for the
# CLI's headless frames (FEMXDEM_BUILD_OFFSCREEN). Wanted by the frames alone,
# a missing library skips it with a message (the CLI then says it was built
# without the renderer) rather than failing the configure.
if(NOT EMSCRIPTEN)
  if(NOT FEMXDEM_BUILD_GUI AND NOT FEMXDEM_BUILD_OFFSCREEN)
    return()
  endif()
  # Dear ImGui from Debian's libimgui-dev (static library, no CMake package);
  # Debian builds it against the system stb (stb_truetype, stb_rect_pack).
  find_path(FEMXDEM_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui)
  find_library(FEMXDEM_IMGUI_LIBRARY NAMES imgui)
  find_library(FEMXDEM_STB_LIBRARY NAMES stb)
  find_path(FEMXDEM_STB_DIR stb/stb_image_write.h)
  # WebGL2 takes GLES3/gl3.h from Emscripten instead (see gl.hpp).
  find_path(FEMXDEM_GLCOREARB_DIR GL/glcorearb.h)
  # Dear ImGui's OpenGL 3 back end, compiled from the copy Debian's
  # libimgui-dev ships (its prebuilt one in libimgui.a loads GL through GLX
  # and fails under OSMesa/EGL): see src/imgui_gl3.cpp.
  find_path(FEMXDEM_IMGUI_GL3_SOURCE_DIR imgui_impl_opengl3.cpp
    PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH)
  find_path(FEMXDEM_IMGUI_BACKENDS_DIR imgui_impl_opengl3.h PATH_SUFFIXES imgui/backends)
  set(missing "")
  foreach(var FEMXDEM_IMGUI_INCLUDE_DIR FEMXDEM_IMGUI_LIBRARY FEMXDEM_STB_LIBRARY FEMXDEM_STB_DIR
              FEMXDEM_GLCOREARB_DIR FEMXDEM_IMGUI_GL3_SOURCE_DIR FEMXDEM_IMGUI_BACKENDS_DIR)
    if(NOT ${var})
      list(APPEND missing ${var})
    endif()
  endforeach()
  if(missing)
    if(FEMXDEM_BUILD_GUI)
      message(FATAL_ERROR "gui/render: not found: ${missing} (Debian packages libimgui-dev, "
                          "libstb-dev, libgl-dev: bash scripts/setup.sh installs them)")
    endif()
    message(STATUS "gui/render: not found: ${missing}: no renderer, so no headless frames")
    return()
  endif()
  add_library(femxdem_imgui INTERFACE)
  target_include_directories(femxdem_imgui SYSTEM INTERFACE ${FEMXDEM_IMGUI_INCLUDE_DIR})
  target_link_libraries(femxdem_imgui INTERFACE ${FEMXDEM_IMGUI_LIBRARY} ${FEMXDEM_STB_LIBRARY})
endif()
add_library(femxdem_render STATIC
  src/gl.cpp
  src/image.cpp
  src/imgui_gl3.cpp
  src/renderer.cpp
  src/text_check.cpp
  src/views.cpp)
femxdem_warnings(femxdem_render)
target_include_directories(femxdem_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${FEMXDEM_IMGUI_GL3_SOURCE_DIR} ${FEMXDEM_IMGUI_BACKENDS_DIR})
target_include_directories(femxdem_render SYSTEM PRIVATE ${FEMXDEM_STB_DIR})
target_link_libraries(femxdem_render PUBLIC femxdem_engine femxdem_imgui)
# Third-party code compiled in place: not ours to warn about.
set_source_files_properties(src/imgui_gl3.cpp PROPERTIES COMPILE_OPTIONS "-w")
