#include "femxdem/frame/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace femxdem::frame {

namespace {

// Widens [lo, hi] to the enclosing multiples of its nice tick step.
void nice_range(double& lo, double& hi, std::vector<Tick>& ticks) {
  if (!(hi >= lo)) lo = 0, hi = 1;
  if (hi == lo) {
    const double d = lo == 0 ? 1 : 0.1 * std::fabs(lo);
    lo -= d;
    hi += d;
  }
  ticks = nice_ticks(lo, hi, 6);
  if (ticks.size() >= 2) {
    const double step = ticks[1].value - ticks[0].value;
    lo = std::floor(lo / step + 1e-9) * step;
    hi = std::ceil(hi / step - 1e-9) * step;
    ticks = nice_ticks(lo, hi, 6);
  }
}

}  // namespace

PlotFrame make_plot(std::string title, std::string xlabel, std::string ylabel,
                    std::vector<PlotSeries> series) {
  PlotFrame p;
  p.title = std::move(title);
  p.xlabel = std::move(xlabel);
  p.ylabel = std::move(ylabel);
  p.series = std::move(series);
  const double inf = std::numeric_limits<double>::infinity();
  p.xmin = p.ymin = inf;
  p.xmax = p.ymax = -inf;
  for (const auto& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      p.xmin = std::min(p.xmin, s.x[k]);
      p.xmax = std::max(p.xmax, s.x[k]);
      p.ymin = std::min(p.ymin, s.y[k]);
      p.ymax = std::max(p.ymax, s.y[k]);
    }
  }
  nice_range(p.xmin, p.xmax, p.xticks);
  nice_range(p.ymin, p.ymax, p.yticks);
  return p;
}

PlotLayout plot_layout(const PlotFrame& f, int width, int height) {
  PlotLayout l;
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float k = f.text_px / kTextPx;  // the room for text grows with it
  const float title_h = f.title.empty() ? 6.0f : 20.0f * k;
  l.title = {0, 0, w, title_h};
  // Room for the y label above the axes, y tick labels on the left, x tick
  // labels and the x label below.
  l.axes = {62 * k, title_h + 20 * k, w - 14 * k, h - 40 * k};
  if (l.axes.x1 <= l.axes.x0 + 1) l.axes.x1 = l.axes.x0 + 1;
  if (l.axes.y1 <= l.axes.y0 + 1) l.axes.y1 = l.axes.y0 + 1;
  const double dx = f.xmax > f.xmin ? f.xmax - f.xmin : 1;
  const double dy = f.ymax > f.ymin ? f.ymax - f.ymin : 1;
  if (f.equal_aspect) {  // shrink the longer side of the axes, centred
    const double scale = std::min(l.axes.width() / dx, l.axes.height() / dy);
    const auto w2 = static_cast<float>(0.5 * scale * dx), h2 = static_cast<float>(0.5 * scale * dy);
    const float cx = 0.5f * (l.axes.x0 + l.axes.x1), cy = 0.5f * (l.axes.y0 + l.axes.y1);
    l.axes = {cx - w2, cy - h2, cx + w2, cy + h2};
  }
  l.xf.sx = l.axes.width() / dx;
  l.xf.tx = l.axes.x0 - l.xf.sx * f.xmin;
  l.xf.sy = -l.axes.height() / dy;
  l.xf.ty = l.axes.y1 - l.xf.sy * f.ymin;
  return l;
}

}  // namespace femxdem::frame
