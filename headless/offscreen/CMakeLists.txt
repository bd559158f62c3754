# femxdem_offscreen: headless GL context (OSMesa; EGL surfaceless with
# FEMXDEM_GL_CONTEXT=egl) + the shared renderer → images and PNG files.
# GL is reached only through OSMesaGetProcAddress / eglGetProcAddress, and
# nothing here links libGL, so the OSMesa-before-libGL link-order trap does
# not arise; still, do not link this into the GLFW explorer.
# Both back ends are compiled in (the context picks one at run time): with
# either missing, no headless frames rather than a failed configure.
find_library(FEMXDEM_OSMESA_LIBRARY NAMES OSMesa)
find_library(FEMXDEM_EGL_LIBRARY NAMES EGL)
find_path(FEMXDEM_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_path(FEMXDEM_EGL_INCLUDE_DIR EGL/egl.h)
if(NOT FEMXDEM_OSMESA_LIBRARY OR NOT FEMXDEM_EGL_LIBRARY OR NOT FEMXDEM_OSMESA_INCLUDE_DIR
   OR NOT FEMXDEM_EGL_INCLUDE_DIR)
  message(STATUS "headless/offscreen: OSMesa or EGL not found (Debian packages libosmesa6-dev, "
                 "libegl-dev): no headless frames")
  return()
endif()
add_library(femxdem_offscreen STATIC
  src/offscreen.cpp
  src/osmesa_context.cpp
  src/egl_context.cpp)
femxdem_warnings(femxdem_offscreen)
target_include_directories(femxdem_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${FEMXDEM_OSMESA_INCLUDE_DIR} ${FEMXDEM_EGL_INCLUDE_DIR})
target_link_libraries(femxdem_offscreen PUBLIC femxdem_render
  PRIVATE ${FEMXDEM_OSMESA_LIBRARY} ${FEMXDEM_EGL_LIBRARY})
