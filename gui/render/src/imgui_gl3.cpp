// Compiles Debian's shipped ImGui OpenGL 3 back end (libimgui-dev,
// /usr/share/doc/libimgui-dev/examples/backends) with our GL loader. Renaming
// every external symbol keeps it apart from the copy inside Debian's
// libimgui.a (which loads GL through GLX and fails under OSMesa).
#include "femxdem/render/gl.hpp"

#if defined(FEMXDEM_GLES)
#define IMGUI_IMPL_OPENGL_ES3  // WebGL2; the back end would guess ES2 under Emscripten
#else
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#endif
#define ImGui_ImplOpenGL3_Data femxdem_ImGui_ImplOpenGL3_Data
#define ImGui_ImplOpenGL3_Init femxdem_ImGui_ImplOpenGL3_Init
#define ImGui_ImplOpenGL3_Shutdown femxdem_ImGui_ImplOpenGL3_Shutdown
#define ImGui_ImplOpenGL3_NewFrame femxdem_ImGui_ImplOpenGL3_NewFrame
#define ImGui_ImplOpenGL3_RenderDrawData femxdem_ImGui_ImplOpenGL3_RenderDrawData
#define ImGui_ImplOpenGL3_CreateFontsTexture femxdem_ImGui_ImplOpenGL3_CreateFontsTexture
#define ImGui_ImplOpenGL3_DestroyFontsTexture femxdem_ImGui_ImplOpenGL3_DestroyFontsTexture
#define ImGui_ImplOpenGL3_CreateDeviceObjects femxdem_ImGui_ImplOpenGL3_CreateDeviceObjects
#define ImGui_ImplOpenGL3_DestroyDeviceObjects femxdem_ImGui_ImplOpenGL3_DestroyDeviceObjects
#include "imgui_impl_opengl3.cpp"

#include "femxdem/render/imgui_gl3.hpp"

namespace femxdem::render {
bool imgui_gl3_init() { return ImGui_ImplOpenGL3_Init(kGlslVersion); }
void imgui_gl3_shutdown() { ImGui_ImplOpenGL3_Shutdown(); }
void imgui_gl3_new_frame() { ImGui_ImplOpenGL3_NewFrame(); }
void imgui_gl3_render(ImDrawData* draw_data) { ImGui_ImplOpenGL3_RenderDrawData(draw_data); }
void imgui_gl3_fonts_changed() {
  // Before the first frame the back end has no texture yet: NewFrame makes it.
  const ImGui_ImplOpenGL3_Data* bd = ImGui_ImplOpenGL3_GetBackendData();
  if (!bd || !bd->ShaderHandle) return;
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
}
}  // namespace femxdem::render
