#pragma once
// Plain data shared by every view the explorer draws (MuJoCo's mjvScene idea):
// the engine fills these structs, the renderer (gui/render) turns them into
// OpenGL calls, and the unit tests check them without any GL context.
//
// Coordinates: "world" is the simulation's own frame [m], y up. "Pixel" is a
// view's image frame, origin at the top-left corner, y down, one unit per
// pixel; pixel (i, j) covers [i, i+1) × [j, j+1) and its centre is (i+½, j+½).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace femxdem::frame {

struct V2 {
  float x = 0, y = 0;
};

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

// The colour conventions of the explorer (docs/explorer.md).
namespace colors {
inline constexpr Rgba background{255, 255, 255, 255};
inline constexpr Rgba ink{20, 20, 20, 255};  // text, axes, outlines
inline constexpr Rgba mesh_edge{0, 0, 0, 255};
inline constexpr Rgba gauss_point{20, 20, 20, 255};
inline constexpr Rgba gauss_selected{255, 0, 255, 255};    // magenta
inline constexpr Rgba gauss_compared{0, 190, 230, 255};    // cyan: the point shown beside it
inline constexpr Rgba arrow{200, 90, 0, 255};              // loading arrows, orange
inline constexpr Rgba strong_bond{220, 30, 30, 255};       // red
inline constexpr Rgba weak_bond{30, 80, 230, 255};         // blue
inline constexpr Rgba cohesionless{20, 170, 60, 255};      // green
inline constexpr Rgba broken_mark{90, 90, 90, 255};        // grey cross
inline constexpr Rgba single_disc{205, 205, 205, 255};     // disc outside any meso-grain
inline constexpr Rgba released_grain{255, 255, 255, 255};  // fragment of one disc: white
inline constexpr Rgba disc_outline{70, 70, 70, 255};
inline constexpr Rgba cell_outline{0, 0, 0, 255};
inline constexpr Rgba current_step{230, 0, 0, 255};   // plot marker of the current step
inline constexpr Rgba unconverged{250, 150, 0, 255};  // plot marker of a step accepted unconverged
}  // namespace colors

// Stable qualitative palette for meso-grain fragments: colour of id k is
// fragment_palette()[k mod size]. Never white or grey.
const std::array<Rgba, 12>& fragment_palette();
Rgba fragment_color(std::int64_t id);

// Colour maps are 256-entry tables. The renderer samples the very same table
// (texelFetch, no filtering), so colormap() is exactly the colour on screen.
enum class ColorMap : std::uint8_t { Viridis, CoolWarm, Grey };
const std::array<Rgba, 256>& colormap_lut(ColorMap map);
// Table index of a value: clamp(floor(256·(v − lo)/(hi − lo)), 0, 255).
int colormap_index(double v, double lo, double hi);
Rgba colormap(ColorMap map, double v, double lo, double hi);

struct Tick {
  double value = 0;
  std::string label;
};
// "Nice" ticks (1, 2, 5 × 10^k) inside [lo, hi], at most about max_count.
std::vector<Tick> nice_ticks(double lo, double hi, int max_count = 6);
// Text of a tick value at a given tick spacing: no more digits than the step needs.
std::string format_tick(double value, double step);

struct Bounds {
  float xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  bool empty() const { return !(xmax >= xmin && ymax >= ymin); }
  void include(V2 p);
  void include(V2 p, float pad);
  void pad(float d);
  static Bounds none();  // empty, ready for include()
};

// The views' text height in headless frames [px] (ImGui's default font); the
// layouts' room for text is given at this height and scales with a frame's
// text_px (the explorer's --ui-scale).
constexpr float kTextPx = 13.0f;

// A rectangle in pixels: [x0, x1) × [y0, y1).
struct Rect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// World → pixel: px = sx·x + tx, py = sy·y + ty (sy < 0: world y up, pixel y down).
struct ViewTransform {
  double sx = 1, tx = 0, sy = -1, ty = 0;
  V2 to_pixel(double x, double y) const {
    return {static_cast<float>(sx * x + tx), static_cast<float>(sy * y + ty)};
  }
  V2 to_pixel(V2 w) const { return to_pixel(w.x, w.y); }
  // Pixel → world (inverse of to_pixel).
  void to_world(double px, double py, double& x, double& y) const {
    x = (px - tx) / sx;
    y = (py - ty) / sy;
  }
  double pixels_per_unit() const { return sx; }  // uniform in fit_bounds()
};
// Largest uniform scale that shows `world` inside `area`, centred.
ViewTransform fit_bounds(const Bounds& world, const Rect& area);

// A polyline drawn `width_px` pixels wide (pixel units so it stays readable
// at any zoom). Dashed lines alternate `dash_px` on, `dash_px` off.
struct LineStrip {
  std::vector<V2> points;  // world
  Rgba color = colors::ink;
  float width_px = 1;
  bool closed = false;
  float dash_px = 0;  // 0 = solid
};

// A straight segment whose width is in world units (force chains scale with zoom).
struct Segment {
  V2 a, b;          // world
  float width = 0;  // world units; drawn at least min_width_px wide
  Rgba color = colors::ink;
};

enum class MarkerShape : std::uint8_t { Square, Cross, Diamond };
struct Marker {
  V2 pos;             // world
  float size_px = 6;  // full width
  Rgba color = colors::ink;
  MarkerShape shape = MarkerShape::Square;
};

struct Arrow {
  V2 tail, tip;  // world
  Rgba color = colors::arrow;
  float width_px = 2;
  float head_px = 9;  // length of the head
};

}  // namespace femxdem::frame
