#pragma once
// Headless frames: an offscreen OpenGL 3.3 core context (OSMesa by default,
// EGL surfaceless with FEMXDEM_GL_CONTEXT=egl) running the very renderer the
// desktop explorer uses, read back into images and PNG files.
//
// Pin GALLIUM_DRIVER=llvmpipe for reproducible pixels (softpipe differs).
// The first call creates the context (process-wide, not thread-safe: call
// from one thread).
#include <string>

#include "femxdem/frame/frame_set.hpp"
#include "femxdem/render/image.hpp"
#include "femxdem/render/renderer.hpp"

namespace femxdem::offscreen {

// The process-wide headless context; throws std::runtime_error (with the
// reason) if no offscreen GL 3.3 core context can be created.
class Context {
 public:
  static Context& shared();
  render::Renderer& renderer() { return *renderer_; }
  render::Target& target() { return target_; }
  std::string description() const { return description_; }  // e.g. "OSMesa, llvmpipe, 4.5 core"
  // ImGui frame for text, as the GUI has one while it draws its views.
  void begin_text_frame();
  void end_text_frame();
  ~Context();

 private:
  Context();
  render::Renderer* renderer_ = nullptr;
  render::Target target_;
  std::string description_;
};

render::Image render_view(const frame::MacroFrame& f, int width, int height,
                          const render::Style& style = {});
render::Image render_view(const frame::VeFrame& f, int width, int height,
                          const render::Style& style = {});
render::Image render_view(const frame::PlotFrame& f, int width, int height,
                          const render::Style& style = {});
// All views of the set side by side (frame::frame_set_layout), each drawn at
// its own column size exactly as the GUI draws a view of that size.
render::Image render_frame(const frame::FrameSet& f, int width, int height,
                           const render::Style& style = {});
// render_frame() written as PNG. Returns false and says why in *error
// (no context, empty frame set, cannot write the file); never throws.
bool render_frame_png(const frame::FrameSet& f, int width, int height, const std::string& path,
                      std::string* error = nullptr, const render::Style& style = {});

}  // namespace femxdem::offscreen
