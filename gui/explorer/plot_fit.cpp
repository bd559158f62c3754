#include "plot_fit.hpp"

#include <cmath>
#include <cstdio>

#include "femxdem/frame/plot_legend.hpp"
#include "femxdem/render/renderer.hpp"

namespace femxdem::explorer {

namespace {

// The widths the renderer gives them (gui/render/src/views.cpp, render(PlotFrame)).
bool fits(const std::string& s, float max_w) {
  return render::Renderer::text_width(s) <= max_w;
}

// "element E, gp G" → "E:G" in `s` (a legend entry of a point's history).
void shorten_point(std::string& s) {
  const auto at = s.find("element ");
  int e = 0, g = 0, n = 0;
  if (at != std::string::npos &&
      std::sscanf(s.c_str() + at, "element %d, gp %d%n", &e, &g, &n) == 2 && n > 0)
    s.replace(at, static_cast<std::size_t>(n), std::to_string(e) + ":" + std::to_string(g));
}

}  // namespace

bool fit_plot_labels(frame::PlotFrame& p, int width, int height) {
  const float w = static_cast<float>(width);
  if (!fits(p.title, w - 4)) {
    int e = 0, g = 0;
    const auto at = p.title.find(" at element ");
    if (at != std::string::npos &&
        std::sscanf(p.title.c_str() + at, " at element %d, gp %d", &e, &g) == 2)
      p.title = p.title.substr(0, at) + " " + std::to_string(e) + ":" + std::to_string(g);
  }
  // "Newton iterations, step 120" (the plot's axis says iteration).
  if (!fits(p.title, w - 4) && p.title.rfind("Newton iterations, ", 0) == 0)
    p.title.replace(0, 17, "Newton");
  const float ax0 = std::round(frame::plot_layout(p, width, height).axes.x0);
  const float ylabel_w = w - (ax0 - 6) - 2;
  if (!fits(p.ylabel, ylabel_w)) {
    const auto paren = p.ylabel.find(" (");
    if (paren != std::string::npos) p.ylabel.erase(paren);
  }
  if (!fits(p.xlabel, w - 4)) {
    const auto paren = p.xlabel.find(" (");
    if (paren != std::string::npos) p.xlabel.erase(paren);
  }
  if (!(fits(p.title, w - 4) && fits(p.ylabel, ylabel_w) && fits(p.xlabel, w - 4))) return false;
  // The legend's entries get their share of the axes' width: each label
  // whole in it (the renderer cuts it to the entry's width less its swatch).
  // A point's name in an entry ("element 3, gp 2") becomes "3:2" first.
  const float th = render::Renderer::text_height();
  auto legend_fits = [&] {
    std::vector<float> widths(p.series.size());
    for (std::size_t i = 0; i < p.series.size(); ++i)
      widths[i] = render::Renderer::text_width(p.series[i].label);
    const auto lg = frame::legend_layout(p, frame::plot_layout(p, width, height), widths, th + 2);
    for (const auto& e : lg.entries)  // every row inside the box, too (taller than the axes)
      if (!fits(p.series[e.series].label, e.width - 30) || e.y + th > lg.box.y1) return false;
    return true;
  };
  if (legend_fits()) return true;
  for (auto& se : p.series) shorten_point(se.label);
  return legend_fits();
}

}  // namespace femxdem::explorer
