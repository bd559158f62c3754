#include "femxdem/render/renderer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "femxdem/render/gl.hpp"
#include "femxdem/render/imgui_gl3.hpp"

namespace femxdem::render {

using frame::Rgba;
using frame::V2;

namespace {

// ---- Shaders, embedded at build time -----------------------------------------
// Bodies in the common subset of GLSL 3.30 core and GLSL ES 3.00; compile()
// puts the platform's version line first (kGlslVersion, gl.hpp).
// Positions arrive in pixels, origin top-left, y down; u_size = target size.
constexpr const char* kPixelToClip = R"glsl(
vec4 pixel_to_clip(vec2 p, vec2 size) {
  return vec4(2.0 * p.x / size.x - 1.0, 1.0 - 2.0 * p.y / size.y, 0.0, 1.0);
}
)glsl";

constexpr const char* kColorVs = R"glsl(
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
uniform vec2 u_size;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = pixel_to_clip(a_pos, u_size);
}
)glsl";
constexpr const char* kColorFs = R"glsl(
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)glsl";

// Scalar field through a 256-entry colour table: the same quantisation as
// frame::colormap_index(), so the CPU knows the exact colour of every value.
constexpr const char* kFieldVs = R"glsl(
layout(location = 0) in vec2 a_pos;
layout(location = 1) in float a_value;
uniform vec2 u_size;
out float v_value;
void main() {
  v_value = a_value;
  gl_Position = pixel_to_clip(a_pos, u_size);
}
)glsl";
constexpr const char* kFieldFs = R"glsl(
in float v_value;
uniform sampler2D u_lut;  // 256 × 3: one row per colour map
uniform int u_map;
uniform vec2 u_range;
out vec4 o_color;
void main() {
  float t = (v_value - u_range.x) / (u_range.y - u_range.x);
  int i = int(clamp(floor(t * 256.0), 0.0, 255.0));
  o_color = texelFetch(u_lut, ivec2(i, u_map), 0);
}
)glsl";

// Discs as instanced quads; coverage from the distance to the centre gives a
// one-pixel anti-aliased rim, the outline is a ring of a_line_px pixels.
constexpr const char* kDiscVs = R"glsl(
layout(location = 0) in vec2 a_corner;  // (±1, ±1)
layout(location = 1) in vec3 a_disc;    // centre x, y, radius [px]
layout(location = 2) in vec4 a_fill;
layout(location = 3) in vec4 a_line;
layout(location = 4) in float a_line_px;
uniform vec2 u_size;
out vec2 v_local;
flat out float v_r;
flat out float v_line_px;
flat out vec4 v_fill;
flat out vec4 v_line;
void main() {
  float half_size = a_disc.z + 1.0;
  v_local = a_corner * half_size;
  v_r = a_disc.z;
  v_line_px = a_line_px;
  v_fill = a_fill;
  v_line = a_line;
  gl_Position = pixel_to_clip(a_disc.xy + v_local, u_size);
}
)glsl";
constexpr const char* kDiscFs = R"glsl(
in vec2 v_local;
flat in float v_r;
flat in float v_line_px;
flat in vec4 v_fill;
flat in vec4 v_line;
out vec4 o_color;
void main() {
  float d = length(v_local);
  float coverage = clamp(v_r + 0.5 - d, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float inside = v_line_px > 0.0 ? clamp(v_r - v_line_px + 0.5 - d, 0.0, 1.0) : 1.0;
  vec4 c = mix(v_line, v_fill, inside);
  o_color = vec4(c.rgb, c.a * coverage);
}
)glsl";

GLuint compile(GLenum type, const char* body) {
  const std::string src = std::string(kGlslVersion) + "\n" + kGlslDefaults + kPixelToClip + body;
  const char* p = src.c_str();
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(std::string("renderer: shader compile failed: ") + log);
  }
  return s;
}

GLuint link(const char* vs, const char* fs) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("renderer: shader link failed: ") + log);
  }
  return p;
}

V2 sub(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 add(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 mul(V2 a, float s) { return {a.x * s, a.y * s}; }
float len(V2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

ImU32 to_im(Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }

}  // namespace

// ---- Target -----------------------------------------------------------------

Target::~Target() { release(); }

void Target::release() {
  if (!gl_loaded()) return;
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (tex_) glDeleteTextures(1, &tex_);
  if (msaa_fbo_) glDeleteFramebuffers(1, &msaa_fbo_);
  if (msaa_rb_) glDeleteRenderbuffers(1, &msaa_rb_);
  fbo_ = tex_ = msaa_fbo_ = msaa_rb_ = 0;
}

void Target::ensure(int width, int height, int samples) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (width == w_ && height == h_ && samples == samples_ && fbo_) return;
  release();
  w_ = width;
  h_ = height;
  samples_ = samples;
  glGenTextures(1, &tex_);
  glBindTexture(GL_TEXTURE_2D, tex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w_, h_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: incomplete framebuffer");
  if (samples_ > 0) {
    glGenRenderbuffers(1, &msaa_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_rb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, w_, h_);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_rb_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("renderer: incomplete multisample framebuffer");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// ---- Renderer GL objects ------------------------------------------------------

struct TextItem {
  float x, y;
  std::string s;
  Rgba c;
  Renderer::Align align;
};

struct Renderer::Gl {
  GLuint color_prog = 0, field_prog = 0, disc_prog = 0;
  GLint color_size = -1, field_size = -1, field_lut = -1, field_map = -1, field_range = -1,
        disc_size = -1;
  GLuint vao = 0, vbo = 0, disc_vao = 0, disc_quad = 0, disc_inst = 0, lut = 0;
  GLint prev_fbo = 0;
  GLint prev_viewport[4] = {0, 0, 0, 0};
  std::vector<TextItem> texts;
};

Renderer::Renderer() : gl_(new Gl) {
  if (!gl_loaded()) throw std::runtime_error("renderer: OpenGL entry points not loaded");
  Gl& g = *gl_;
  g.color_prog = link(kColorVs, kColorFs);
  g.field_prog = link(kFieldVs, kFieldFs);
  g.disc_prog = link(kDiscVs, kDiscFs);
  g.color_size = glGetUniformLocation(g.color_prog, "u_size");
  g.field_size = glGetUniformLocation(g.field_prog, "u_size");
  g.field_lut = glGetUniformLocation(g.field_prog, "u_lut");
  g.field_map = glGetUniformLocation(g.field_prog, "u_map");
  g.field_range = glGetUniformLocation(g.field_prog, "u_range");
  g.disc_size = glGetUniformLocation(g.disc_prog, "u_size");
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.vbo);
  glGenVertexArrays(1, &g.disc_vao);
  glGenBuffers(1, &g.disc_quad);
  glGenBuffers(1, &g.disc_inst);
  // Unit quad for discs (two triangles), per-instance attributes after it.
  const float quad[12] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glBindVertexArray(g.disc_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.disc_quad);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, g.disc_inst);
  const GLsizei stride = sizeof(DiscInstance);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(DiscInstance, cx)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                        reinterpret_cast<void*>(offsetof(DiscInstance, fill)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                        reinterpret_cast<void*>(offsetof(DiscInstance, line)));
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(DiscInstance, line_px)));
  for (GLuint a = 1; a <= 4; ++a) glVertexAttribDivisor(a, 1);
  glBindVertexArray(0);
  // Colour tables: row k = ColorMap k.
  std::vector<std::uint8_t> lut(256 * 3 * 4);
  for (int m = 0; m < 3; ++m) {
    const auto& t = frame::colormap_lut(static_cast<frame::ColorMap>(m));
    for (int i = 0; i < 256; ++i) {
      std::uint8_t* p = &lut[static_cast<std::size_t>((m * 256 + i) * 4)];
      p[0] = t[static_cast<std::size_t>(i)].r;
      p[1] = t[static_cast<std::size_t>(i)].g;
      p[2] = t[static_cast<std::size_t>(i)].b;
      p[3] = 255;
    }
  }
  glGenTextures(1, &g.lut);
  glBindTexture(GL_TEXTURE_2D, g.lut);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, lut.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
}

Renderer::~Renderer() {
  if (gl_loaded()) {
    Gl& g = *gl_;
    glDeleteProgram(g.color_prog);
    glDeleteProgram(g.field_prog);
    glDeleteProgram(g.disc_prog);
    glDeleteVertexArrays(1, &g.vao);
    glDeleteVertexArrays(1, &g.disc_vao);
    GLuint bufs[3] = {g.vbo, g.disc_quad, g.disc_inst};
    glDeleteBuffers(3, bufs);
    glDeleteTextures(1, &g.lut);
  }
  delete gl_;
}

void Renderer::begin(Target& t, Rgba clear) {
  current_ = &t;
  boxes_.clear();
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &gl_->prev_fbo);
  glGetIntegerv(GL_VIEWPORT, gl_->prev_viewport);
  glBindFramebuffer(GL_FRAMEBUFFER, t.draw_fbo());
  glViewport(0, 0, t.width(), t.height());
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(clear.r / 255.f, clear.g / 255.f, clear.b / 255.f, clear.a / 255.f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_->texts.clear();
}

void Renderer::end() {
  if (!current_) return;
  flush_text();
  Target& t = *current_;
  if (t.samples() > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.draw_fbo());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.resolve_fbo());
    glBlitFramebuffer(0, 0, t.width(), t.height(), 0, 0, t.width(), t.height(),
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(gl_->prev_fbo));
  glViewport(gl_->prev_viewport[0], gl_->prev_viewport[1], gl_->prev_viewport[2],
             gl_->prev_viewport[3]);
  glDisable(GL_SCISSOR_TEST);
  current_ = nullptr;
}

Image Renderer::read(const Target& t) const {
  Image img(t.width(), t.height());
  GLint prev = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &prev);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, t.resolve_fbo());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> raw(img.rgba.size());
  glReadPixels(0, 0, t.width(), t.height(), GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(prev));
  // GL rows are bottom-up; images are top-down.
  const std::size_t row = static_cast<std::size_t>(t.width()) * 4;
  for (int y = 0; y < t.height(); ++y)
    std::copy_n(raw.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(y)), row,
                img.rgba.begin() +
                    static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(t.height() - 1 - y)));
  return img;
}

void Renderer::triangles(const std::vector<ColorVertex>& v) {
  if (v.empty() || !current_) return;
  Gl& g = *gl_;
  glUseProgram(g.color_prog);
  glUniform2f(g.color_size, static_cast<float>(current_->width()),
              static_cast<float>(current_->height()));
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(ColorVertex)), v.data(),
               GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ColorVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ColorVertex),
                        reinterpret_cast<void*>(offsetof(ColorVertex, c)));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  glBindVertexArray(0);
}

void Renderer::field_triangles(const std::vector<V2>& pos, const std::vector<float>& value,
                               frame::ColorMap map, double lo, double hi) {
  if (pos.empty() || !current_ || pos.size() != value.size()) return;
  Gl& g = *gl_;
  struct Vtx {
    float x, y, v;
  };
  std::vector<Vtx> buf(pos.size());
  for (std::size_t k = 0; k < pos.size(); ++k) buf[k] = {pos[k].x, pos[k].y, value[k]};
  glUseProgram(g.field_prog);
  glUniform2f(g.field_size, static_cast<float>(current_->width()),
              static_cast<float>(current_->height()));
  glUniform1i(g.field_map, static_cast<int>(map));
  glUniform2f(g.field_range, static_cast<float>(lo), static_cast<float>(hi));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, g.lut);
  glUniform1i(g.field_lut, 0);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(buf.size() * sizeof(Vtx)), buf.data(),
               GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vtx), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(Vtx),
                        reinterpret_cast<void*>(offsetof(Vtx, v)));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(buf.size()));
  glBindVertexArray(0);
}

void Renderer::discs(const std::vector<DiscInstance>& d) {
  if (d.empty() || !current_) return;
  Gl& g = *gl_;
  glUseProgram(g.disc_prog);
  glUniform2f(g.disc_size, static_cast<float>(current_->width()),
              static_cast<float>(current_->height()));
  glBindVertexArray(g.disc_vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.disc_inst);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.size() * sizeof(DiscInstance)), d.data(),
               GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(d.size()));
  glBindVertexArray(0);
}

// ---- Geometry helpers (pixel units) ---------------------------------------------

void Renderer::add_quad(std::vector<ColorVertex>& out, V2 a, V2 b, V2 c, V2 d, Rgba col) {
  for (V2 p : {a, b, c, a, c, d}) out.push_back({p.x, p.y, col});
}

void Renderer::add_rect(std::vector<ColorVertex>& out, float x0, float y0, float x1, float y1,
                        Rgba col) {
  add_quad(out, {x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, col);
}

void Renderer::add_segment(std::vector<ColorVertex>& out, V2 a, V2 b, float width, Rgba col,
                           bool square_caps) {
  const V2 d = sub(b, a);
  const float l = len(d);
  if (!(l > 0)) return;
  const V2 u = mul(d, 1.0f / l);
  const V2 n = mul(V2{-u.y, u.x}, 0.5f * width);
  if (square_caps) {
    a = sub(a, mul(u, 0.5f * width));
    b = add(b, mul(u, 0.5f * width));
  }
  add_quad(out, add(a, n), add(b, n), sub(b, n), sub(a, n), col);
}

void Renderer::add_polyline(std::vector<ColorVertex>& out, const std::vector<V2>& pts,
                            bool closed, float width, Rgba col, float dash) {
  const std::size_t n = pts.size();
  if (n < 2) return;
  const std::size_t segs = closed ? n : n - 1;
  float phase = 0;  // distance along the line, for dashes
  for (std::size_t k = 0; k < segs; ++k) {
    const V2 a = pts[k], b = pts[(k + 1) % n];
    if (dash <= 0) {
      add_segment(out, a, b, width, col, true);
      continue;
    }
    const float l = len(sub(b, a));
    if (!(l > 0)) continue;
    float s = 0;
    while (s < l) {
      const float cycle = std::fmod(phase + s, 2 * dash);
      const float run = cycle < dash ? dash - cycle : 2 * dash - cycle;
      const float e = std::min(l, s + run);
      if (cycle < dash) add_segment(out, add(a, mul(sub(b, a), s / l)), add(a, mul(sub(b, a), e / l)),
                                    width, col, false);
      s = e;
    }
    phase += l;
  }
}

void Renderer::add_marker(std::vector<ColorVertex>& out, V2 p, float size, frame::MarkerShape shape,
                          Rgba col) {
  const float h = 0.5f * size;
  switch (shape) {
    case frame::MarkerShape::Square:
      add_rect(out, p.x - h, p.y - h, p.x + h, p.y + h, col);
      break;
    case frame::MarkerShape::Diamond:
      add_quad(out, {p.x, p.y - h}, {p.x + h, p.y}, {p.x, p.y + h}, {p.x - h, p.y}, col);
      break;
    case frame::MarkerShape::Cross: {
      const float w = std::max(1.5f, size / 5);
      add_segment(out, {p.x - h, p.y - h}, {p.x + h, p.y + h}, w, col, false);
      add_segment(out, {p.x - h, p.y + h}, {p.x + h, p.y - h}, w, col, false);
      break;
    }
  }
}

void Renderer::add_arrow(std::vector<ColorVertex>& out, V2 tail, V2 tip, float width, float head,
                         Rgba col) {
  const V2 d = sub(tip, tail);
  const float l = len(d);
  if (!(l > 0)) return;
  const V2 u = mul(d, 1.0f / l);
  const float hl = std::min(head, 0.6f * l);
  const V2 base = sub(tip, mul(u, hl));
  add_segment(out, tail, base, width, col, false);
  const V2 n = mul(V2{-u.y, u.x}, 0.45f * hl);
  for (V2 p : {tip, add(base, n), sub(base, n)}) out.push_back({p.x, p.y, col});
}

// ---- Text through ImGui draw lists -------------------------------------------------

float Renderer::text_height() {
  return ImGui::GetCurrentContext() ? ImGui::GetFontSize() : 13.0f;
}

float Renderer::text_width(const std::string& s) {
  if (!ImGui::GetCurrentContext() || !ImGui::GetFont()) return 0;
  return ImGui::GetFont()->CalcTextSizeA(ImGui::GetFontSize(), 1e9f, 0, s.c_str()).x;
}

void Renderer::text(float x, float y, const std::string& s, Rgba col, Align align) {
  if (!text_enabled_ || s.empty()) return;
  gl_->texts.push_back({x, y, s, col, align});
  if (!ImGui::GetCurrentContext() || !ImGui::GetFont()) return;
  // The box flush_text() fills: the same alignment and rounding.
  const float w = text_width(s);
  const float x0 = std::round(align == Align::Left     ? x
                              : align == Align::Center ? x - 0.5f * w
                                                       : x - w);
  const float y0 = std::round(y);
  boxes_.push_back({x0, y0, x0 + w, y0 + text_height(), s, false});
}

void Renderer::text_fitted(float x, float y, const std::string& whole, float max_w, Rgba col,
                           Align align, const std::string& shorter) {
  const std::string& s = shorter.empty() || text_width(whole) <= max_w ? whole : shorter;
  std::string t = s;
  if (text_width(s) > max_w && s.size() >= 4) {
    while (t.size() > 1 && text_width(t + "..") > max_w) t.pop_back();
    t += "..";
  }
  const std::size_t before = boxes_.size();
  text(x, y, t, col, align);
  if (boxes_.size() > before) boxes_.back().cut = t != s;
}

void Renderer::flush_text() {
  Gl& g = *gl_;
  if (g.texts.empty() || !current_) return;
  if (!ImGui::GetCurrentContext() || !ImGui::GetFont() || !ImGui::GetIO().Fonts->TexID) {
    g.texts.clear();
    return;  // no ImGui frame: text is skipped, never a crash
  }
  ImDrawList dl(ImGui::GetDrawListSharedData());
  dl._ResetForNewFrame();
  dl.PushTextureID(ImGui::GetIO().Fonts->TexID);
  dl.PushClipRect(ImVec2(0, 0),
                  ImVec2(static_cast<float>(current_->width()), static_cast<float>(current_->height())));
  ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize();
  for (const auto& t : g.texts) {
    float x = t.x;
    if (t.align != Align::Left) {
      const float w = font->CalcTextSizeA(size, 1e9f, 0, t.s.c_str()).x;
      x -= t.align == Align::Center ? 0.5f * w : w;
    }
    dl.AddText(font, size, ImVec2(std::round(x), std::round(t.y)), to_im(t.c), t.s.c_str());
  }
  dl._PopUnusedDrawCmd();
  ImDrawList* lists[1] = {&dl};
  ImDrawData dd;
  dd.Valid = true;
  dd.CmdLists = lists;
  dd.CmdListsCount = 1;
  dd.TotalVtxCount = dl.VtxBuffer.Size;
  dd.TotalIdxCount = dl.IdxBuffer.Size;
  dd.DisplayPos = ImVec2(0, 0);
  dd.DisplaySize = ImVec2(static_cast<float>(current_->width()), static_cast<float>(current_->height()));
  dd.FramebufferScale = ImVec2(1, 1);
  imgui_gl3_render(&dd);
  g.texts.clear();
}

}  // namespace femxdem::render
