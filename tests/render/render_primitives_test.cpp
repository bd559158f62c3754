// Exact pixels of flat primitives (MuJoCo's render_test idea): shapes whose
// every pixel is known, drawn through the real renderer and context.
#include <cmath>

#include "femxdem/offscreen/offscreen.hpp"
#include "render_test_util.hpp"

using namespace femxdem;
using frame::Rgba;
using render::ColorVertex;
using render::Renderer;

namespace {
constexpr Rgba kWhite{255, 255, 255, 255};
constexpr Rgba kRed{200, 30, 40, 255};
constexpr Rgba kBlue{20, 60, 220, 255};

template <class Draw>
render::Image draw(int w, int h, int samples, Draw&& fn) {
  auto& ctx = offscreen::Context::shared();
  render::Target t;
  t.ensure(w, h, samples);
  ctx.renderer().begin(t, kWhite);
  fn(ctx.renderer());
  ctx.renderer().end();
  return ctx.renderer().read(t);
}
}  // namespace

TEST_CASE("a filled rectangle covers exactly its pixels, top row first", "[gl]") {
  const int samples = GENERATE(0, 4);
  CAPTURE(samples);
  const auto img = draw(64, 48, samples, [](Renderer& r) {
    std::vector<ColorVertex> v;
    Renderer::add_rect(v, 10, 8, 30, 20, kRed);
    r.triangles(v);
  });
  REQUIRE(img.width == 64);
  REQUIRE(img.height == 48);
  long wrong = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool inside = x >= 10 && x < 30 && y >= 8 && y < 20;
      wrong += !(img.at(x, y) == (inside ? kRed : kWhite));
    }
  CHECK(wrong == 0);
  CHECK(img.at(10, 8) == kRed);    // top-left pixel of the rectangle
  CHECK(img.at(29, 19) == kRed);   // bottom-right
  CHECK(img.at(10, 20) == kWhite); // the row below it (catches a vertical flip)
}

TEST_CASE("a triangle: pixels clearly inside are its colour, outside background", "[gl]") {
  const int samples = GENERATE(0, 4);
  CAPTURE(samples);
  // Right triangle (8, 8), (8, 40), (40, 40): inside where x > 8, y < 40, y − x > 0.
  const auto img = draw(48, 48, samples, [](Renderer& r) {
    r.triangles({{8, 8, kBlue}, {8, 40, kBlue}, {40, 40, kBlue}});
  });
  long wrong = 0, checked = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const double margin = std::min({cx - 8, 40 - cy, (cy - cx) / std::sqrt(2.0)});
      if (std::abs(margin) < 1.0) continue;  // edge pixels may be blended
      ++checked;
      wrong += !(img.at(x, y) == (margin > 0 ? kBlue : kWhite));
    }
  CHECK(checked > 2000);
  CHECK(wrong == 0);
}

TEST_CASE("a disc fills its interior and leaves the outside untouched", "[gl]") {
  const auto img = draw(48, 48, 4, [](Renderer& r) {
    r.discs({{24, 20, 10, kRed, kBlue, 2}});  // 2-px blue outline
  });
  long wrong = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const double d = std::hypot(x + 0.5 - 24, y + 0.5 - 20);
      if (d < 7.5) wrong += !(img.at(x, y) == kRed);
      if (d > 8.6 && d < 9.4) wrong += !(img.at(x, y) == kBlue);
      if (d > 11) wrong += !(img.at(x, y) == kWhite);
    }
  CHECK(wrong == 0);
}

TEST_CASE("field triangles show the colour table entry the CPU predicts", "[gl]") {
  const double lo = 0, hi = 1;
  // Left half value 0.25, right half a ramp 0 → 1 across 64 pixels.
  const auto img = draw(128, 16, 0, [&](Renderer& r) {
    r.field_triangles({{0, 0}, {64, 0}, {64, 16}, {0, 0}, {64, 16}, {0, 16}},
                      {0.25f, 0.25f, 0.25f, 0.25f, 0.25f, 0.25f}, frame::ColorMap::Viridis, lo, hi);
    r.field_triangles({{64, 0}, {128, 0}, {128, 16}, {64, 0}, {128, 16}, {64, 16}},
                      {0, 1, 1, 0, 1, 0}, frame::ColorMap::CoolWarm, lo, hi);
  });
  CHECK(img.at(5, 5) == frame::colormap(frame::ColorMap::Viridis, 0.25, lo, hi));
  CHECK(img.at(60, 12) == frame::colormap(frame::ColorMap::Viridis, 0.25, lo, hi));
  // Pixel centre x + ½ of the ramp has value (x + ½)/64: 4 table entries per pixel,
  // the centre sits in the middle of its group, far from bin edges.
  for (int x : {0, 13, 32, 50, 63}) {
    CAPTURE(x);
    const double v = (x + 0.5) / 64.0;
    CHECK(img.at(64 + x, 8) == frame::colormap(frame::ColorMap::CoolWarm, v, lo, hi));
  }
}

TEST_CASE("the same frame drawn twice gives identical pixels, text included", "[gl]") {
  const auto fs = [] {
    frame::MacroInput in;
    in.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0}, {1, 0.5}, {0.5, 1}, {0, 0.5}};
    in.elements = {{0, 1, 2, 3, 4, 5, 6, 7}};
    in.field.name = std::string("position x");
    for (const auto& p : in.nodes) in.field.values.push_back(p.x());
    in.title = "title";
    return frame::build_macro_frame(in);
  }();
  const auto a = offscreen::render_view(fs, 200, 150);
  const auto b = offscreen::render_view(fs, 200, 150);
  CHECK(render::compare_images(a, b, 0).differing == 0);
  // Text is really drawn: the title strip has ink only when text is on.
  render::Style no_text;
  no_text.text = false;
  const auto c = offscreen::render_view(fs, 200, 150, no_text);
  long ink_a = 0, ink_c = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 60; x < 140; ++x) {
      ink_a += !(a.at(x, y) == kWhite);
      ink_c += !(c.at(x, y) == kWhite);
    }
  CHECK(ink_a > 10);
  CHECK(ink_c == 0);
}
