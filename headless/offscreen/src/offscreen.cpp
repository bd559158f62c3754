#include "femxdem/offscreen/offscreen.hpp"

#include <imgui.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "context_backends.hpp"
#include "femxdem/render/gl.hpp"
#include "femxdem/render/imgui_gl3.hpp"

namespace femxdem::offscreen {

namespace {
constexpr int kSamples = 4;  // same as the GUI's view targets
}

Context& Context::shared() {
  static std::unique_ptr<Context> ctx(new Context());
  return *ctx;
}

Context::Context() {
  const char* which = std::getenv("FEMXDEM_GL_CONTEXT");
  const bool egl = which && std::string(which) == "egl";
  std::string why;
  detail::ProcLoader proc =
      egl ? detail::create_egl_context(why) : detail::create_osmesa_context(why);
  if (!proc) throw std::runtime_error("headless rendering unavailable: " + why);
  const char* missing = nullptr;
  if (!render::load_gl(proc, &missing))
    throw std::runtime_error(std::string("headless rendering unavailable: missing ") +
                             (missing ? missing : "?"));
  description_ = std::string(egl ? "EGL surfaceless" : "OSMesa") + ", " +
                 reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ", " +
                 reinterpret_cast<const char*>(glGetString(GL_VERSION));
  renderer_ = new render::Renderer();
  // An ImGui context of our own for text; the same default font as the GUI.
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  if (!render::imgui_gl3_init())
    throw std::runtime_error("headless rendering unavailable: ImGui OpenGL 3 back end");
}

Context::~Context() {
  delete renderer_;
  render::imgui_gl3_shutdown();
  ImGui::DestroyContext();
}

void Context::begin_text_frame() {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(1024, 1024);
  io.DeltaTime = 1.0f / 60.0f;
  render::imgui_gl3_new_frame();
  ImGui::NewFrame();
}

void Context::end_text_frame() { ImGui::EndFrame(); }

namespace {
template <class F>
render::Image draw(const F& f, int width, int height, const render::Style& style) {
  Context& c = Context::shared();
  c.begin_text_frame();
  c.target().ensure(width, height, kSamples);
  c.renderer().render(f, c.target(), style);
  c.end_text_frame();
  return c.renderer().read(c.target());
}
}  // namespace

render::Image render_view(const frame::MacroFrame& f, int w, int h, const render::Style& s) {
  return draw(f, w, h, s);
}
render::Image render_view(const frame::VeFrame& f, int w, int h, const render::Style& s) {
  return draw(f, w, h, s);
}
render::Image render_view(const frame::PlotFrame& f, int w, int h, const render::Style& s) {
  return draw(f, w, h, s);
}

render::Image render_frame(const frame::FrameSet& f, int width, int height,
                           const render::Style& style) {
  render::Image out(width, height);
  const auto rects = frame::frame_set_layout(f, width, height);
  std::size_t k = 0;
  auto place = [&](const render::Image& img) {
    out.blit(img, static_cast<int>(rects[k].x0), static_cast<int>(rects[k].y0));
    ++k;
  };
  auto size = [&](int i, int& w, int& h) {
    w = static_cast<int>(rects[static_cast<std::size_t>(i)].width());
    h = static_cast<int>(rects[static_cast<std::size_t>(i)].height());
  };
  int w = 0, h = 0;
  if (f.macro) {
    size(static_cast<int>(k), w, h);
    place(render_view(*f.macro, w, h, style));
  }
  for (const auto& v : f.ve) {
    size(static_cast<int>(k), w, h);
    place(render_view(v, w, h, style));
  }
  for (const auto& p : f.plots) {
    size(static_cast<int>(k), w, h);
    place(render_view(p, w, h, style));
  }
  return out;
}

bool render_frame_png(const frame::FrameSet& f, int width, int height, const std::string& path,
                      std::string* error, const render::Style& style) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192) {
    if (error) *error = "image size must be 1..8192 pixels, got " + std::to_string(width) + "x" +
                        std::to_string(height);
    return false;
  }
  if (f.views() == 0) {
    if (error) *error = "nothing to draw: the frame set has no views";
    return false;
  }
  try {
    return render::write_png(render_frame(f, width, height, style), path, error);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

}  // namespace femxdem::offscreen
