# femxdem_offscreen: headless GL context (OSMesa; EGL surfaceless with
# FEMXDEM_GL_CONTEXT=egl) + the shared renderer → images and PNG files.
# GL is reached only through OSMesaGetProcAddress / eglGetProcAddress, and
# nothing here links libGL, so the OSMesa-before-libGL link-order trap does
# not arise; still, do not link this into the GLFW explorer.
find_library(FEMXDEM_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_library(FEMXDEM_EGL_LIBRARY NAMES EGL REQUIRED)
add_library(femxdem_offscreen STATIC
  src/offscreen.cpp
  src/osmesa_context.cpp
  src/egl_context.cpp)
target_include_directories(femxdem_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(femxdem_offscreen PUBLIC femxdem_render
  PRIVATE ${FEMXDEM_OSMESA_LIBRARY} ${FEMXDEM_EGL_LIBRARY})
