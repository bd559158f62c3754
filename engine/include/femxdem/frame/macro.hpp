#pragma once
// Frame data of the macro view: the deformed Q8 mesh coloured by a field,
// its element edges, the Gauss points and the loading arrows. Built from plain
// arrays so it does not depend on the FEM solver's types.
#include <string>
#include <vector>

#include "femxdem/frame/q8.hpp"
#include "femxdem/frame/types.hpp"
#include "femxdem/frame/view_zoom.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem::frame {

enum class FieldLocation : std::uint8_t { Node, Gauss };

struct MacroField {
  std::string name;  // colour-bar label, e.g. "second strain invariant"
  FieldLocation location = FieldLocation::Node;
  std::vector<double> values;  // [nodes] or [gauss points]
  ColorMap map = ColorMap::Viridis;
  bool fixed_range = false;  // use lo/hi instead of the data range
  double lo = 0, hi = 1;
  // Colours by log10 of the value (a field spanning decades, the
  // out-of-balance force); needs a range with lo > 0 (InputError otherwise),
  // values ≤ lo get the bottom colour.
  bool log_scale = false;
};

// A colour scale chosen by the user instead of the data's: a fixed range
// and/or log10 colours. The one place both the explorer's colour-bar
// controls (gui/explorer/color_range.hpp) and the headless frames'
// --field-range / --field-log set a MacroField's scale, so the two draw the
// same.
struct FieldScale {
  bool fixed = false;  // lo/hi instead of the data range
  double lo = 0, hi = 1;
  bool log = false;
  void apply(MacroField& f) const {
    if (fixed) f.fixed_range = true, f.lo = lo, f.hi = hi;
    f.log_scale = log;
  }
};

struct MacroInput {
  std::vector<Vec2> nodes;               // [nn] current (deformed) positions [m]
  std::vector<Q8Connectivity> elements;  // [ne] 8 node ids (see q8.hpp)
  // [ne·ngp] Gauss-point positions, element e owning [e·ngp, (e+1)·ngp).
  // Any order inside an element: fields at Gauss points are drawn on the
  // quadrant of the element nearest to each point.
  std::vector<Vec2> gauss_points;
  MacroField field;
  std::vector<Arrow> arrows;       // loading arrows (world)
  std::vector<LineStrip> overlay;  // drawn over the mesh (band outline, stress crosses)
  std::int32_t selected_gp = -1;   // global Gauss-point index, −1 none
  std::int32_t compared_gp = -1;   // the point whose VE is shown beside (cyan square), −1 none
  std::string title;
  // What the title says where it does not fit the view's width (a narrow
  // view at a large UI scale): its essential part; empty: the title, elided.
  std::string title_short;
};

// Unindexed triangles, 3 vertices each, with a scalar per vertex.
struct ScalarTriangles {
  std::vector<V2> pos;
  std::vector<float> value;
  std::size_t triangles() const { return pos.size() / 3; }
};

struct ColorBar {
  std::string label;
  ColorMap map = ColorMap::Viridis;
  double lo = 0, hi = 1;    // in colour-map units: log10 of the value when `log`
  std::vector<Tick> ticks;  // at lo … hi, labelled with field values
  bool log = false;
  // The range in field units (what a "lock range" keeps).
  double value_lo() const;
  double value_hi() const;
};

struct MacroFrame {
  Bounds bounds;          // world box to show (mesh and arrows)
  ScalarTriangles field;  // 8 triangles per element
  ColorBar colorbar;
  std::vector<LineStrip> edges;  // one closed strip per element through mid-side nodes
  std::vector<Marker>
      gauss;  // one per Gauss point; the compared one, then the selected one last, highlighted
  std::vector<Arrow> arrows;
  std::vector<LineStrip> overlay;  // world polylines over the edges (MacroInput::overlay)
  std::string title;
  std::string title_short;  // MacroInput::title_short
  // The explorer's zoom and pan (view_zoom.hpp); the identity fits the mesh.
  ViewZoom zoom;
  // The height of the text the renderer draws it with [px]: the layout's
  // room for the title, colour bar ticks and label grows with it (13, ImGui's
  // default font, in headless frames; 13 × --ui-scale in the explorer).
  float text_px = kTextPx;
};

// Throws femxdem::InputError on inconsistent sizes or node ids.
MacroFrame build_macro_frame(const MacroInput& in);

// Arrows of a biaxial test on the mesh's bounding box: confining pressure on
// both sides (inwards), imposed displacement on top (downwards).
std::vector<Arrow> biaxial_arrows(const std::vector<Vec2>& nodes, int per_side = 5);

// Where the macro view puts things in a width × height image.
struct MacroLayout {
  Rect title;          // top strip for the title
  Rect mesh;           // area the mesh is fitted into
  Rect colorbar;       // the colour gradient itself (labels to its right)
  ViewTransform xf;    // world → pixel, zoomed (MacroFrame::zoom)
  ViewTransform base;  // the fitted transform, before the zoom
};
MacroLayout macro_layout(const MacroFrame& f, int width, int height);

}  // namespace femxdem::frame
