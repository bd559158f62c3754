#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "context_backends.hpp"

namespace femxdem::offscreen::detail {

namespace {
void* egl_proc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
}  // namespace

ProcLoader create_egl_context(std::string& why) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) {
    why = "EGL: no eglGetPlatformDisplayEXT";
    return nullptr;
  }
  EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
    why = "EGL: surfaceless display unavailable";
    return nullptr;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = "EGL: desktop OpenGL API unavailable";
    return nullptr;
  }
  const EGLint cfg_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg = nullptr;
  EGLint n = 0;
  eglChooseConfig(dpy, cfg_attribs, &cfg, 1, &n);
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, n > 0 ? cfg : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT) {
    why = "EGL: cannot create an OpenGL 3.3 core context";
    return nullptr;
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    why = "EGL: eglMakeCurrent (surfaceless) failed";
    return nullptr;
  }
  return &egl_proc;
}

}  // namespace femxdem::offscreen::detail
