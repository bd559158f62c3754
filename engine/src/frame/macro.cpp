#include "femxdem/frame/macro.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "femxdem/error.hpp"

namespace femxdem::frame {

namespace {

V2 to_v2(const Vec2& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

void check_input(const MacroInput& in) {
  const auto nn = static_cast<std::int64_t>(in.nodes.size());
  for (std::size_t e = 0; e < in.elements.size(); ++e)
    for (auto id : in.elements[e])
      if (id < 0 || id >= nn)
        throw InputError("macro frame: element " + std::to_string(e) + " refers to node " +
                         std::to_string(id) + ", allowed 0.." + std::to_string(nn - 1));
  const std::size_t ne = in.elements.size();
  if (ne > 0 && in.gauss_points.size() % ne != 0)
    throw InputError("macro frame: " + std::to_string(in.gauss_points.size()) +
                     " Gauss points is not a multiple of " + std::to_string(ne) + " elements");
  const auto& f = in.field;
  const std::size_t want =
      f.location == FieldLocation::Node ? in.nodes.size() : in.gauss_points.size();
  if (!f.values.empty() && f.values.size() != want)
    throw InputError(
        "macro frame: field '" + f.name + "' has " + std::to_string(f.values.size()) +
        " values, expected " + std::to_string(want) +
        (f.location == FieldLocation::Node ? " (one per node)" : " (one per Gauss point)"));
}

// Value of the field at the 9 fan vertices of element e (8 nodes + centre) for
// a nodal field; for a Gauss field, the value of each of the 8 fan triangles.
void element_values(const MacroInput& in, std::size_t e, const Q8Nodes& x, double tri[8][3]) {
  const auto& f = in.field;
  const auto& c = in.elements[e];
  if (f.values.empty()) {
    for (int t = 0; t < 8; ++t) tri[t][0] = tri[t][1] = tri[t][2] = 0;
    return;
  }
  if (f.location == FieldLocation::Node) {
    double v[9];
    for (int k = 0; k < 8; ++k) v[k] = f.values[static_cast<std::size_t>(c[k])];
    double n[8];
    q8_shape(0, 0, n);
    v[8] = 0;
    for (int k = 0; k < 8; ++k) v[8] += n[k] * v[k];
    for (int t = 0; t < 8; ++t)
      for (int j = 0; j < 3; ++j) tri[t][j] = v[kQ8Fan[t][j]];
    return;
  }
  // Gauss field: the quadrant around corner k shows the Gauss point nearest to
  // the quadrant's centre (ξ, η) = (±½, ±½), whatever the solver's GP order.
  const std::size_t ngp = in.gauss_points.size() / in.elements.size();
  for (int k = 0; k < 4; ++k) {
    const Vec2 q = q8_map(x, 0.5 * kQ8Xi[k], 0.5 * kQ8Eta[k]);
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < ngp; ++g) {
      const double d = (in.gauss_points[e * ngp + g] - q).squaredNorm();
      if (d < best_d) best_d = d, best = g;
    }
    const double v = f.values[e * ngp + best];
    // Triangles touching corner k: 2k−1 (mod 8) and 2k.
    for (int t : {(2 * k + 7) % 8, 2 * k})
      for (int j = 0; j < 3; ++j) tri[t][j] = v;
  }
}

// Ticks of a log colour bar over [lo, hi] (lo > 0), in log10 units and
// labelled with field values: the decades inside, else 1-2-5 steps, else the
// two ends (a range inside one decade).
std::vector<Tick> log_color_ticks(double lo, double hi) {
  const double a = std::log10(lo), b = std::log10(hi);
  std::vector<Tick> ticks;
  const auto label = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return std::string(buf);
  };
  for (const double m : {1.0, 2.0, 5.0}) {
    if (ticks.size() >= 2) break;
    if (m > 1.0) ticks.clear();
    for (int k = static_cast<int>(std::floor(a)); k <= static_cast<int>(std::ceil(b)); ++k)
      for (const double mult : {1.0, 2.0, 5.0}) {
        if (mult > m) continue;
        const double v = mult * std::pow(10.0, k);
        const double u = std::log10(v);
        if (u >= a - 1e-12 && u <= b + 1e-12) ticks.push_back({u, label(v)});
      }
    std::sort(ticks.begin(), ticks.end(),
              [](const Tick& x, const Tick& y) { return x.value < y.value; });
  }
  if (ticks.size() < 2) ticks = {{a, label(lo)}, {b, label(hi)}};
  return ticks;
}

}  // namespace

double ColorBar::value_lo() const {
  return log ? std::pow(10.0, lo) : lo;
}
double ColorBar::value_hi() const {
  return log ? std::pow(10.0, hi) : hi;
}

MacroFrame build_macro_frame(const MacroInput& in) {
  check_input(in);
  MacroFrame out;
  out.title = in.title;
  out.title_short = in.title_short;
  out.bounds = Bounds::none();
  for (const auto& p : in.nodes) out.bounds.include(to_v2(p));

  // Colour range.
  const auto& f = in.field;
  double lo = f.lo, hi = f.hi;
  if (!f.fixed_range) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (double v : f.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(hi >= lo)) lo = 0, hi = 1;
  }
  // A constant field (or one varying only by round-off, as a homogeneous
  // elastic state does) gets a range of ±1 % around its value; a field that
  // is zero everywhere (every field at step 0, the bonds broken in a step
  // without breakage) ±1, so its ticks read −1 … 1 rather than digits of
  // round-off.
  if (!(hi - lo > 1e-9 * std::max(std::fabs(lo), std::fabs(hi)))) {
    lo = hi = 0.5 * (lo + hi);
    const double d = std::fabs(lo) > 1e-9 ? std::fabs(lo) * 0.01 : 1.0;
    if (std::fabs(lo) <= 1e-9) lo = hi = 0;
    lo -= d;
    hi += d;
  }
  out.colorbar = {f.name, f.map, lo, hi, nice_ticks(lo, hi, 6)};
  if (f.log_scale) {
    if (!(lo > 0))
      throw InputError("macro field colour scale: log needs a range with min > 0 (got min " +
                       std::to_string(lo) + ")");
    out.colorbar = {f.name, f.map, std::log10(lo), std::log10(hi), log_color_ticks(lo, hi), true};
  }

  out.field.pos.reserve(in.elements.size() * 24);
  out.field.value.reserve(in.elements.size() * 24);
  out.edges.reserve(in.elements.size());
  for (std::size_t e = 0; e < in.elements.size(); ++e) {
    const auto& c = in.elements[e];
    Q8Nodes x;
    for (int k = 0; k < 8; ++k) x[k] = in.nodes[static_cast<std::size_t>(c[k])];
    V2 v[9];
    for (int k = 0; k < 8; ++k) v[k] = to_v2(x[k]);
    v[8] = to_v2(q8_map(x, 0, 0));
    double tri[8][3];
    element_values(in, e, x, tri);
    for (int t = 0; t < 8; ++t)
      for (int j = 0; j < 3; ++j) {
        out.field.pos.push_back(v[kQ8Fan[t][j]]);
        out.field.value.push_back(
            static_cast<float>(f.log_scale ? std::log10(std::max(tri[t][j], lo)) : tri[t][j]));
      }
    LineStrip edge;
    edge.color = colors::mesh_edge;
    edge.width_px = 1;
    edge.closed = true;
    for (int k : kQ8Outline) edge.points.push_back(v[k]);
    out.edges.push_back(std::move(edge));
  }

  for (std::size_t g = 0; g < in.gauss_points.size(); ++g) {
    if (static_cast<std::int32_t>(g) == in.selected_gp) continue;
    if (static_cast<std::int32_t>(g) == in.compared_gp) continue;
    out.gauss.push_back({to_v2(in.gauss_points[g]), 5, colors::gauss_point, MarkerShape::Square});
  }
  // The compared point: another colour and shape than the selected one, so
  // the two VEs side by side can be told apart on the mesh.
  if (in.compared_gp >= 0 && in.compared_gp != in.selected_gp &&
      static_cast<std::size_t>(in.compared_gp) < in.gauss_points.size())
    out.gauss.push_back({to_v2(in.gauss_points[static_cast<std::size_t>(in.compared_gp)]), 11,
                         colors::gauss_compared, MarkerShape::Square});
  if (in.selected_gp >= 0 && static_cast<std::size_t>(in.selected_gp) < in.gauss_points.size())
    out.gauss.push_back({to_v2(in.gauss_points[static_cast<std::size_t>(in.selected_gp)]), 13,
                         colors::gauss_selected, MarkerShape::Diamond});

  out.arrows = in.arrows;
  out.overlay = in.overlay;
  for (const auto& a : out.arrows) {
    out.bounds.include(a.tail);
    out.bounds.include(a.tip);
  }
  return out;
}

std::vector<Arrow> biaxial_arrows(const std::vector<Vec2>& nodes, int per_side) {
  std::vector<Arrow> out;
  if (nodes.empty() || per_side < 1) return out;
  Bounds b = Bounds::none();
  for (const auto& p : nodes) b.include(to_v2(p));
  const float h = b.ymax - b.ymin, w = b.xmax - b.xmin;
  const float len = 0.12f * std::max(w, h) / 2;
  const float gap = 0.2f * len;
  for (int k = 0; k < per_side; ++k) {
    const float y = b.ymin + h * (k + 0.5f) / per_side;
    out.push_back({{b.xmin - gap - len, y}, {b.xmin - gap, y}});
    out.push_back({{b.xmax + gap + len, y}, {b.xmax + gap, y}});
  }
  const int top = std::max(1, per_side / 2);
  for (int k = 0; k < top; ++k) {
    const float x = b.xmin + w * (k + 0.5f) / top;
    out.push_back({{x, b.ymax + gap + len}, {x, b.ymax + gap}});
  }
  return out;
}

MacroLayout macro_layout(const MacroFrame& f, int width, int height) {
  MacroLayout l;
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float k = f.text_px / kTextPx;  // the room for text grows with it
  const float title_h = f.title.empty() ? 4.0f : 20.0f * k;
  const float bar_w = 14, label_w = 64 * k, margin = 8;
  l.title = {0, 0, w, title_h};
  // The bar's label sits above it, under the title.
  l.colorbar = {w - label_w - bar_w - margin, title_h + 16 * k, w - label_w - margin, h - 16 * k};
  l.mesh = {margin, title_h + margin, l.colorbar.x0 - 2 * margin, h - margin};
  l.base = fit_bounds(f.bounds, l.mesh);
  l.xf = apply_zoom(l.base, l.mesh, f.zoom);
  return l;
}

}  // namespace femxdem::frame
