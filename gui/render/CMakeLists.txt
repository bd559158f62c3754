# femxdem_render: frame data → OpenGL 3.3 core. Links no GL library: every
# entry point comes through load_gl() from the context creator, so the GUI
# (GLFW/GLX) and headless (OSMesa/EGL) use this very library unchanged. The
# browser build (gui/web/) compiles the same sources for WebGL2 (gl.hpp).
if(NOT EMSCRIPTEN)  # WebGL2 takes GLES3/gl3.h from Emscripten (see gl.hpp)
  find_path(FEMXDEM_GLCOREARB_DIR GL/glcorearb.h REQUIRED)
endif()
find_path(FEMXDEM_STB_DIR stb/stb_image_write.h REQUIRED)
add_library(femxdem_render STATIC
  src/gl.cpp
  src/image.cpp
  src/imgui_gl3.cpp
  src/renderer.cpp
  src/views.cpp)
# Dear ImGui's OpenGL 3 back end, compiled from the copy Debian's libimgui-dev
# ships (its prebuilt one in libimgui.a loads GL through GLX and fails under
# OSMesa/EGL): see src/imgui_gl3.cpp.
find_path(FEMXDEM_IMGUI_GL3_SOURCE_DIR imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)
find_path(FEMXDEM_IMGUI_BACKENDS_DIR imgui_impl_opengl3.h PATH_SUFFIXES imgui/backends REQUIRED)
target_include_directories(femxdem_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${FEMXDEM_IMGUI_GL3_SOURCE_DIR} ${FEMXDEM_IMGUI_BACKENDS_DIR})
target_include_directories(femxdem_render SYSTEM PRIVATE ${FEMXDEM_STB_DIR})
target_link_libraries(femxdem_render PUBLIC femxdem_engine femxdem_imgui)
# Third-party code compiled in place: not ours to warn about.
set_source_files_properties(src/imgui_gl3.cpp PROPERTIES COMPILE_OPTIONS "-w")
