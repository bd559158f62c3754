#include <GL/osmesa.h>

#include <vector>

#include "context_backends.hpp"

namespace femxdem::offscreen::detail {

namespace {
void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}
}  // namespace

ProcLoader create_osmesa_context(std::string& why) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) {
    why = "OSMesaCreateContextAttribs failed (no OpenGL 3.3 core profile in OSMesa)";
    return nullptr;
  }
  // Views are drawn into framebuffer objects; the context's own buffer is a stub.
  static std::vector<unsigned char> buffer(16 * 16 * 4);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    why = "OSMesaMakeCurrent failed";
    OSMesaDestroyContext(ctx);
    return nullptr;
  }
  return &osmesa_proc;
}

}  // namespace femxdem::offscreen::detail
