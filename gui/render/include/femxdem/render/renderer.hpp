#pragma once
// The one renderer: frame data (femxdem/frame/*) → OpenGL 3.3 core calls.
// The desktop explorer and the headless frames both call it; only how the GL
// context is made differs (GLFW window / OSMesa), so the same frame at the
// same size gives the same pixels.
//
// Every view is drawn into a Target (an offscreen framebuffer of exactly the
// view's size, 4× multisampled, resolved into a texture): the GUI shows that
// texture 1:1 with ImGui::Image, headless reads it back with read().
//
// Text (titles, tick labels, colour-bar values) goes through Dear ImGui's
// draw lists and our compiled OpenGL 3 back end, with ImGui's embedded
// default font; it needs a current ImGui context whose frame has begun
// (ImGui::NewFrame) and imgui_gl3_init(). Style::text = false draws no text
// and needs no ImGui at all (reference images of frames without text).
#include <cstdint>
#include <string>
#include <vector>

#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/ve.hpp"
#include "femxdem/render/image.hpp"

namespace femxdem::render {

struct Style {
  bool text = true;            // draw text (needs ImGui, see above)
  float min_contact_px = 1.0f; // thinnest force chain
  bool gauss_points = true;    // macro view: draw Gauss-point markers
  bool edges = true;           // macro view: draw element edges
};

// An offscreen framebuffer (multisampled if samples > 0) resolved into an
// RGBA8 texture. GL objects: created lazily, resized on demand.
class Target {
 public:
  Target() = default;
  ~Target();
  Target(const Target&) = delete;
  Target& operator=(const Target&) = delete;
  void ensure(int width, int height, int samples = 4);
  int width() const { return w_; }
  int height() const { return h_; }
  int samples() const { return samples_; }
  unsigned texture() const { return tex_; }  // resolved colour, for ImGui::Image (uv y flipped)
  unsigned draw_fbo() const { return samples_ > 0 ? msaa_fbo_ : fbo_; }
  unsigned resolve_fbo() const { return fbo_; }

 private:
  void release();
  int w_ = 0, h_ = 0, samples_ = -1;
  unsigned fbo_ = 0, tex_ = 0, msaa_fbo_ = 0, msaa_rb_ = 0;
};

// Flat geometry in pixel coordinates, for the primitive tests and for views.
struct ColorVertex {
  float x, y;
  frame::Rgba c;
};
// Where a string of a view went: its box in the target's pixels (y down) and
// whether it was cut with ".." to fit (text_check.hpp checks them).
struct TextBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string s;
  bool cut = false;
};
struct DiscInstance {
  float cx, cy, r;      // pixels
  frame::Rgba fill, line;
  float line_px;        // outline width, 0 none
};

class Renderer {
 public:
  // Needs a current GL 3.3 core context with load_gl() done. Throws
  // std::runtime_error if a shader does not compile.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Whole views: clear, draw, resolve. The target keeps the pixels.
  void render(const frame::MacroFrame& f, Target& t, const Style& s = {});
  void render(const frame::VeFrame& f, Target& t, const Style& s = {});
  void render(const frame::PlotFrame& f, Target& t, const Style& s = {});
  // Reads a target's resolved pixels, top row first.
  Image read(const Target& t) const;

  // Low-level drawing into the framebuffer bound by begin(); pixel coordinates,
  // origin top-left. end() resolves the target.
  void begin(Target& t, frame::Rgba clear = frame::colors::background);
  void end();
  void triangles(const std::vector<ColorVertex>& v);
  void field_triangles(const std::vector<frame::V2>& pos_px, const std::vector<float>& value,
                       frame::ColorMap map, double lo, double hi);
  void discs(const std::vector<DiscInstance>& d);
  // Helpers that append triangles (pixel units) to `out`.
  static void add_quad(std::vector<ColorVertex>& out, frame::V2 a, frame::V2 b, frame::V2 c,
                       frame::V2 d, frame::Rgba col);
  static void add_rect(std::vector<ColorVertex>& out, float x0, float y0, float x1, float y1,
                       frame::Rgba col);
  static void add_segment(std::vector<ColorVertex>& out, frame::V2 a, frame::V2 b, float width,
                          frame::Rgba col, bool square_caps);
  static void add_polyline(std::vector<ColorVertex>& out, const std::vector<frame::V2>& pts,
                           bool closed, float width, frame::Rgba col, float dash = 0);
  static void add_marker(std::vector<ColorVertex>& out, frame::V2 p, float size,
                         frame::MarkerShape shape, frame::Rgba col);
  static void add_arrow(std::vector<ColorVertex>& out, frame::V2 tail, frame::V2 tip,
                        float width, float head, frame::Rgba col);
  // Text, drawn at end() over everything else (needs ImGui; ignored without).
  enum class Align { Left, Center, Right };
  void text(float x, float y, const std::string& s, frame::Rgba col = frame::colors::ink,
            Align align = Align::Left);
  // The same, `s` first cut at the end with ".." until it is at most `max_w`
  // wide (a narrow plot keeps the start of its title); the box says so. A
  // non-empty `shorter` is drawn (and cut if need be) instead of a `s` that
  // does not fit: the essential part of a title, where the whole line is lost.
  void text_fitted(float x, float y, const std::string& s, float max_w,
                   frame::Rgba col = frame::colors::ink, Align align = Align::Left,
                   const std::string& shorter = {});
  // The boxes of the text drawn since the last begin() (empty without ImGui
  // or with Style::text off): the explorer checks its views' legibility
  // with them.
  const std::vector<TextBox>& text_boxes() const { return boxes_; }
  static float text_width(const std::string& s);  // 0 without ImGui
  static float text_height();

 private:
  struct Gl;
  Gl* gl_;
  Target* current_ = nullptr;
  bool text_enabled_ = true;
  std::vector<TextBox> boxes_;
  void flush_text();
};

}  // namespace femxdem::render
