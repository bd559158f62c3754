#pragma once
// The Dear ImGui OpenGL 3 back end, compiled against our loader under renamed
// symbols (see gui/render/src/imgui_gl3.cpp). The GUI and the
// headless renderer both use it, so text comes out the same in both.
struct ImDrawData;

namespace femxdem::render {
bool imgui_gl3_init();  // shaders in the renderer's GLSL version (gl.hpp)
void imgui_gl3_shutdown();
void imgui_gl3_new_frame();  // creates the font texture on first use
void imgui_gl3_render(ImDrawData* draw_data);
// The context's font atlas was rebuilt (another size): its texture again.
// Between frames; nothing before the first.
void imgui_gl3_fonts_changed();
}  // namespace femxdem::render
