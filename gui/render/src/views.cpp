// The three views, drawn from frame data with the primitives of renderer.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "femxdem/frame/plot_legend.hpp"
#include "femxdem/frame/ve_legend.hpp"
#include "femxdem/render/gl.hpp"
#include "femxdem/render/renderer.hpp"

namespace femxdem::render {

namespace {

// Every m-th tick labelled, m the smallest that keeps each labelled tick's
// text clear of the next labelled one by `gap` px: ticks are chosen in data
// units, so a small view or a large font would pile their labels up. `at`:
// the ticks' pixel positions along the axis, `half`: half of each label's
// extent along it.
std::size_t label_stride(const std::vector<float>& at, const std::vector<float>& half, float gap) {
  for (std::size_t m = 1; m < at.size(); ++m) {
    bool clear = true;
    for (std::size_t i = 0; i + m < at.size() && clear; i += m)
      clear = std::abs(at[i + m] - at[i]) >= half[i] + half[i + m] + gap;
    if (clear) return m;
  }
  return std::max<std::size_t>(1, at.size());  // one label, the first
}

}  // namespace

using frame::Rgba;
using frame::V2;
namespace colors = frame::colors;

namespace {

// Crisp one-pixel lines: axis-aligned edges on pixel centres.
float px(float v) {
  return std::floor(v) + 0.5f;
}

// GL's scissor box from a rectangle in image pixels (y down; GL's y up).
void scissor(const Target& t, const frame::Rect& r) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<GLint>(std::floor(r.x0)), t.height() - static_cast<GLint>(std::ceil(r.y1)),
            static_cast<GLsizei>(std::ceil(r.x1) - std::floor(r.x0)),
            static_cast<GLsizei>(std::ceil(r.y1) - std::floor(r.y0)));
}

constexpr Rgba kGrid{225, 225, 225, 255};
// Semi-opaque: curves under a legend that had nowhere empty to go show through.
constexpr Rgba kLegendBackground{255, 255, 255, 205};
constexpr Rgba kLegendFrame{170, 170, 170, 255};

void draw_colorbar(Renderer& r, const frame::ColorBar& cb, const frame::Rect& bar) {
  // Gradient: the same colour table and quantisation as the mesh, lo at the bottom.
  const float x0 = std::round(bar.x0), x1 = std::round(bar.x1);
  const float y0 = std::round(bar.y0), y1 = std::round(bar.y1);
  const auto lo = static_cast<float>(cb.lo), hi = static_cast<float>(cb.hi);
  r.field_triangles({{x0, y1}, {x1, y1}, {x1, y0}, {x0, y1}, {x1, y0}, {x0, y0}},
                    {lo, lo, hi, lo, hi, hi}, cb.map, cb.lo, cb.hi);
  std::vector<ColorVertex> v;
  Renderer::add_polyline(v,
                         {{x0 - 0.5f, y0 - 0.5f},
                          {x1 + 0.5f, y0 - 0.5f},
                          {x1 + 0.5f, y1 + 0.5f},
                          {x0 - 0.5f, y1 + 0.5f}},
                         true, 1, colors::ink);
  const float th = Renderer::text_height(), k = th / frame::kTextPx;
  std::vector<float> at, half;
  for (const auto& t : cb.ticks) {
    const double u = (t.value - cb.lo) / (cb.hi - cb.lo);
    at.push_back(px(y1 - static_cast<float>(u) * (y1 - y0)));
    half.push_back(0.5f * th);
  }
  const std::size_t m = label_stride(at, half, 0);
  // The bar's label: above it, under the title (macro_layout leaves the
  // room), inside the view; a tick label at the bar's very top would run
  // into it and is left out.
  const float label_bottom = y0 - 3 * k;
  for (std::size_t i = 0; i < at.size(); ++i) {
    Renderer::add_segment(v, {x1, at[i]}, {x1 + 4, at[i]}, 1, colors::ink, false);
    if (i % m == 0 && at[i] - 0.5f * th >= label_bottom - 0.5f)
      r.text(x1 + 7, at[i] - 0.5f * th, cb.ticks[i].label);
  }
  r.triangles(v);
  r.text_fitted(x1 + 60 * k, label_bottom - th, cb.label, x1 + 60 * k - 2, colors::ink,
                Renderer::Align::Right);
}

void draw_ve_legend(Renderer& r, const std::vector<frame::VeLegendEntry>& legend, float W,
                    float H) {
  const float th = Renderer::text_height(), row = th + 4, sw = 16;
  // Rows first (entries left to right, wrapped at the width), then drawn.
  std::vector<std::array<float, 2>> at(legend.size());
  float x = 6, y = 0;
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const float w = sw + 4 + Renderer::text_width(legend[k].label) + 12;
    if (x > 6 && x + w > W - 4) x = 6, y += row;
    at[k] = {x, y};
    x += w;
  }
  const float top = H - 3 - (y + row);
  std::vector<ColorVertex> v;
  Renderer::add_rect(v, 0, top - 2, W, H, kLegendBackground);
  std::vector<DiscInstance> d;
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const auto& e = legend[k];
    const float x0 = at[k][0], cy = top + at[k][1] + 0.5f * th;
    switch (e.swatch) {
      case frame::VeLegendSwatch::Line:
        Renderer::add_segment(v, {x0, cy}, {x0 + sw, cy}, 3, e.color, false);
        break;
      case frame::VeLegendSwatch::Cross:
        Renderer::add_marker(v, {x0 + 0.5f * sw, cy}, 7, frame::MarkerShape::Cross, e.color);
        break;
      case frame::VeLegendSwatch::Disc:
        d.push_back({x0 + 0.5f * sw, cy, 0.35f * th, e.color, colors::disc_outline, 1.0f});
        break;
      case frame::VeLegendSwatch::Palette:  // three fragment colours side by side
        for (int i = 0; i < 3; ++i)
          d.push_back({x0 + 3 + 5.0f * static_cast<float>(i), cy, 0.3f * th,
                       frame::fragment_color(i), colors::disc_outline, 1.0f});
        break;
    }
    r.text(x0 + sw + 4, top + at[k][1], e.label);
  }
  r.triangles(v);
  r.discs(d);
}

}  // namespace

void Renderer::render(const frame::MacroFrame& f, Target& t, const Style& s) {
  text_enabled_ = s.text;
  begin(t);
  const auto l = frame::macro_layout(f, t.width(), t.height());
  // Zoomed in (the explorer), the mesh stays inside its area: off the title
  // and the colour bar, and below the bar's label (which reaches over the
  // mesh's area from the right).
  const bool clip = !f.zoom.identity();
  if (clip) {
    frame::Rect area = l.mesh;
    area.y0 = std::max(area.y0, l.colorbar.y0 - 3 * f.text_px / frame::kTextPx + 1);
    scissor(t, area);
  }
  // Field.
  std::vector<V2> pos(f.field.pos.size());
  for (std::size_t k = 0; k < pos.size(); ++k) pos[k] = l.xf.to_pixel(f.field.pos[k]);
  field_triangles(pos, f.field.value, f.colorbar.map, f.colorbar.lo, f.colorbar.hi);
  // Edges, arrows, Gauss points (in that order, selected point last).
  std::vector<ColorVertex> v;
  if (s.edges)
    for (const auto& e : f.edges) {
      std::vector<V2> p(e.points.size());
      for (std::size_t k = 0; k < p.size(); ++k) p[k] = l.xf.to_pixel(e.points[k]);
      add_polyline(v, p, e.closed, e.width_px, e.color, e.dash_px);
    }
  for (const auto& e : f.overlay) {
    std::vector<V2> p(e.points.size());
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = l.xf.to_pixel(e.points[k]);
    add_polyline(v, p, e.closed, e.width_px, e.color, e.dash_px);
  }
  for (const auto& a : f.arrows)
    add_arrow(v, l.xf.to_pixel(a.tail), l.xf.to_pixel(a.tip), a.width_px, a.head_px, a.color);
  if (s.gauss_points)
    for (const auto& g : f.gauss) {
      const V2 p = l.xf.to_pixel(g.pos);
      if (g.color == colors::gauss_selected || g.color == colors::gauss_compared)  // dark rim
        add_marker(v, p, g.size_px + 4, g.shape, colors::ink);
      add_marker(v, p, g.size_px, g.shape, g.color);
    }
  triangles(v);
  if (clip) glDisable(GL_SCISSOR_TEST);
  draw_colorbar(*this, f.colorbar, l.colorbar);
  text_fitted(0.5f * t.width(), 3, f.title, static_cast<float>(t.width()) - 4, colors::ink,
              Align::Center, f.title_short);
  end();
}

void Renderer::render(const frame::VeFrame& f, Target& t, const Style& s) {
  text_enabled_ = s.text;
  begin(t);
  const auto l = frame::ve_layout(f, t.width(), t.height());
  const auto scale = static_cast<float>(l.xf.pixels_per_unit());
  const bool clip = !f.zoom.identity();  // zoomed: the VE stays inside its area
  if (clip) scissor(t, l.area);
  std::vector<DiscInstance> d;
  d.reserve(f.discs.size());
  for (const auto& disc : f.discs) {
    const V2 c = l.xf.to_pixel(disc.c);
    d.push_back({c.x, c.y, disc.r * scale, disc.fill, disc.outline, 1.0f});
  }
  discs(d);
  std::vector<ColorVertex> v;
  for (const auto& c : f.contacts)
    add_segment(v, l.xf.to_pixel(c.a), l.xf.to_pixel(c.b),
                std::max(c.width * scale, s.min_contact_px), c.color, false);
  for (const auto& m : f.broken) add_marker(v, l.xf.to_pixel(m.pos), m.size_px, m.shape, m.color);
  {
    std::vector<V2> p;
    for (const auto& q : f.cell.points) p.push_back(l.xf.to_pixel(q));
    add_polyline(v, p, f.cell.closed, f.cell.width_px, f.cell.color, f.cell.dash_px);
  }
  triangles(v);
  if (clip) glDisable(GL_SCISSOR_TEST);
  text_fitted(0.5f * t.width(), 3, f.title, static_cast<float>(t.width()) - 4, colors::ink,
              Align::Center);
  // The colour legend with counts (ve_legend.hpp), in rows from the bottom
  // left, on a semi-opaque band over the VE's lower edge.
  if (s.text)
    draw_ve_legend(*this, frame::ve_legend(f), static_cast<float>(t.width()),
                   static_cast<float>(t.height()));
  end();
}

void Renderer::render(const frame::PlotFrame& f, Target& t, const Style& s) {
  text_enabled_ = s.text;
  begin(t);
  const auto l = frame::plot_layout(f, t.width(), t.height());
  const frame::Rect a = l.axes;
  const float ax0 = px(a.x0), ax1 = px(a.x1), ay0 = px(a.y0), ay1 = px(a.y1);
  const float th = text_height();
  std::vector<ColorVertex> v;
  // Grid and ticks; labels on every tick, or every m-th where they would
  // touch (a space's width apart on x).
  std::vector<float> at, half;
  for (const auto& tk : f.xticks) {
    at.push_back(px(l.xf.to_pixel(tk.value, 0).x));
    half.push_back(0.5f * text_width(tk.label));
  }
  std::size_t m = label_stride(at, half, 0.3f * th);
  // Below the lowest y tick label's half line (it may sit at the axes'
  // corner), and inside the view at its ends.
  const float xtick_y = ay1 + 0.5f * th + 1;
  const auto W = static_cast<float>(t.width());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const float x = at[i];
    add_segment(v, {x, ay0}, {x, ay1}, 1, kGrid, false);
    add_segment(v, {x, ay1}, {x, ay1 + 4}, 1, colors::ink, false);
    if (i % m == 0)
      text(std::clamp(x, half[i], W - half[i]), xtick_y, f.xticks[i].label, colors::ink,
           Align::Center);
  }
  at.clear();
  half.clear();
  for (const auto& tk : f.yticks) {
    at.push_back(px(l.xf.to_pixel(0, tk.value).y));
    half.push_back(0.5f * th);
  }
  m = label_stride(at, half, 0);
  for (std::size_t i = 0; i < at.size(); ++i) {
    const float y = at[i];
    add_segment(v, {ax0, y}, {ax1, y}, 1, kGrid, false);
    add_segment(v, {ax0 - 4, y}, {ax0, y}, 1, colors::ink, false);
    if (i % m == 0) text(ax0 - 6, y - 0.5f * th, f.yticks[i].label, colors::ink, Align::Right);
  }
  add_polyline(v, {{ax0, ay0}, {ax1, ay0}, {ax1, ay1}, {ax0, ay1}}, true, 1, colors::ink);
  triangles(v);
  // Series, clipped to the axes.
  v.clear();
  std::vector<DiscInstance> marks;
  for (const auto& se : f.series) {
    const std::size_t n = std::min(se.x.size(), se.y.size());
    std::vector<V2> p;
    auto flush = [&] {
      add_polyline(v, p, se.closed, se.width_px, se.color, se.dash_px);
      p.clear();
    };
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(se.x[k]) || !std::isfinite(se.y[k])) {
        flush();
        continue;
      }
      const V2 q = l.xf.to_pixel(se.x[k], se.y[k]);
      if (se.marker_px > 0) {  // scatter points, labelled (Pareto plot)
        marks.push_back({q.x, q.y, 0.5f * se.marker_px, se.color, colors::ink, 1.0f});
        if (k < se.point_labels.size() && !se.point_labels[k].empty())
          text(q.x + 0.5f * se.marker_px + 2, q.y - 0.5f * th, se.point_labels[k], se.color);
      }
      if (se.line) p.push_back(q);
    }
    flush();
    if (se.current >= 0 && static_cast<std::size_t>(se.current) < n) {
      const V2 c = l.xf.to_pixel(se.x[static_cast<std::size_t>(se.current)],
                                 se.y[static_cast<std::size_t>(se.current)]);
      marks.push_back({c.x, c.y, 4.5f, colors::current_step, colors::ink, 1.0f});
    }
  }
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<GLint>(a.x0), t.height() - static_cast<GLint>(a.y1),
            static_cast<GLsizei>(a.width() + 1), static_cast<GLsizei>(a.height() + 1));
  triangles(v);
  glDisable(GL_SCISSOR_TEST);
  discs(marks);
  // Legend in the corner of the axes that hides the fewest curve samples, in
  // columns when it is taller than the axes, on a semi-opaque background so
  // a curve under it stays visible (plot_legend.hpp); then title and axis
  // labels, fitted.
  v.clear();
  if (s.text) {
    std::vector<float> widths(f.series.size(), 0.0f);
    for (std::size_t i = 0; i < f.series.size(); ++i) widths[i] = text_width(f.series[i].label);
    const auto lg = frame::legend_layout(f, l, widths, th + 2);
    if (!lg.entries.empty()) {
      const frame::Rect& b = lg.box;
      add_rect(v, b.x0, b.y0, b.x1, b.y1, kLegendBackground);
      add_polyline(
          v,
          {{px(b.x0), px(b.y0)}, {px(b.x1), px(b.y0)}, {px(b.x1), px(b.y1)}, {px(b.x0), px(b.y1)}},
          true, 1, kLegendFrame);
    }
    std::vector<std::pair<V2, std::size_t>> labels;  // where, which entry
    for (const auto& e : lg.entries) {
      const auto& se = f.series[e.series];
      const float y = e.y + 0.5f * th;
      if (se.dash_px > 0)
        add_polyline(v, {{e.x + 4, y}, {e.x + 22, y}}, false, se.width_px, se.color,
                     0.5f * se.dash_px);
      else
        add_segment(v, {e.x + 4, y}, {e.x + 22, y}, se.width_px, se.color, false);
      labels.push_back({{e.x + 26, e.y}, labels.size()});
    }
    triangles(v);  // background and swatches under the labels
    v.clear();
    for (const auto& [p, i] : labels)
      text_fitted(p.x, p.y, f.series[lg.entries[i].series].label, lg.entries[i].width - 30);
  }
  triangles(v);
  text_fitted(0.5f * W, 3, f.title, W - 4, colors::ink, Align::Center);
  text_fitted(ax0 - 6, ay0 - th - 4, f.ylabel, W - (ax0 - 6) - 2, colors::ink, Align::Left);
  // Centred under the axes, but inside the view (a polar plot's square
  // axes leave less room on one side).
  const float xl_half = 0.5f * std::min(text_width(f.xlabel), W - 4);
  text_fitted(std::clamp(0.5f * (ax0 + ax1), 2 + xl_half, std::max(2 + xl_half, W - 2 - xl_half)),
              xtick_y + th + 2, f.xlabel, W - 4, colors::ink, Align::Center);
  end();
}

}  // namespace femxdem::render
