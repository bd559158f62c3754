#include "femxdem/frame/plot_pick.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace femxdem::frame {

PlotReadout plot_readout(const PlotFrame& f, const PlotLayout& l, float px, float py) {
  PlotReadout r;
  // A few pixels round the axes too: the first and last points lie on their edges.
  const float m = kPlotReadoutMargin;
  const Rect near{l.axes.x0 - m, l.axes.y0 - m, l.axes.x1 + m, l.axes.y1 + m};
  if (!near.contains(px, py)) return r;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const PlotSeries& se = f.series[s];
    const std::size_t n = std::min(se.x.size(), se.y.size());
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(se.x[k]) || !std::isfinite(se.y[k])) continue;
      const V2 q = l.xf.to_pixel(se.x[k], se.y[k]);
      const double d = std::hypot(static_cast<double>(q.x) - px, static_cast<double>(q.y) - py);
      if (d < best) {
        best = d;
        r.hit = true;
        r.series = static_cast<int>(s);
        r.index = static_cast<int>(k);
        r.x = f.log_x ? std::pow(10.0, se.x[k]) : se.x[k];
        r.y = f.log_y ? std::pow(10.0, se.y[k]) : se.y[k];
        r.px = q.x;
        r.py = q.y;
      }
    }
  }
  return r;
}

std::string plot_readout_text(const PlotFrame& f, const PlotReadout& r) {
  if (!r.hit) return "";
  const std::string& label = f.series[static_cast<std::size_t>(r.series)].label;
  char buf[96];
  std::snprintf(buf, sizeof buf, "x = %.6g, y = %.6g (point %d)", r.x, r.y, r.index);
  std::string s =
      (label.empty() ? std::string("series ") + std::to_string(r.series) : label) + ": " + buf;
  // The axes' names, those the plot has (the global plot's y has none: its series name it).
  if (!f.xlabel.empty()) s += "\nx: " + f.xlabel;
  if (!f.ylabel.empty()) s += "\ny: " + f.ylabel;
  return s;
}

}  // namespace femxdem::frame
