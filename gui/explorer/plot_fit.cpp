#include "plot_fit.hpp"

#include <cmath>
#include <cstdio>

#include "femxdem/render/renderer.hpp"

namespace femxdem::explorer {

namespace {

// The widths the renderer gives them (gui/render/src/views.cpp, render(PlotFrame)).
bool fits(const std::string& s, float max_w) {
  return render::Renderer::text_width(s) <= max_w;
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
  return fits(p.title, w - 4) && fits(p.ylabel, ylabel_w) && fits(p.xlabel, w - 4);
}

}  // namespace femxdem::explorer
