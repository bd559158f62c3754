#include "plot_grid.hpp"

#include <algorithm>
#include <cmath>

#include "femxdem/frame/types.hpp"

namespace femxdem::explorer {

float min_plot_height(float text_px) {
  // plot_layout's margins are 80 px at 13-px text; axes at least as high
  // again leave room for three y tick labels. At scale 1 this is 104 px,
  // under the 105 px rows three rows of plots get at 1280x800.
  return 104.0f * text_px / frame::kTextPx;
}

PlotGrid plot_grid(int n, float avail_w, float avail_h, float gap, float min_h,
                   const std::function<bool(int w, int h)>& fits) {
  PlotGrid g;
  if (n < 1) return g;
  const int most = n > 4 ? 3 : (n > 1 ? 2 : 1);
  // Fewer columns before taller rows; rows up to three times the lowest
  // (a legend of eight entries needs about that).
  for (int cols = most; cols >= 1; --cols) {
    const int rows = (n + cols - 1) / cols;
    const float w = (avail_w - static_cast<float>(cols - 1) * gap) / static_cast<float>(cols);
    const float h = (avail_h - static_cast<float>(rows - 1) * gap) / static_cast<float>(rows);
    const float cap = std::max(h, 3 * min_h);
    for (float hh = std::max(h, min_h);; hh = std::min(1.25f * hh, cap)) {
      g.cols = cols;
      g.rows = rows;
      g.cell_w = std::max(16, static_cast<int>(w));
      g.cell_h = std::max(16, static_cast<int>(hh));
      g.scrolls = hh > h;
      if (fits(g.cell_w, g.cell_h)) return g;
      if (hh >= cap) break;
    }
  }
  // Nothing fits: one column at the lowest height (the renderer cuts labels).
  g.cols = 1;
  g.rows = n;
  g.cell_w = std::max(16, static_cast<int>(avail_w));
  g.cell_h = std::max(16, static_cast<int>(std::max(min_h, avail_h / static_cast<float>(n))));
  g.scrolls = static_cast<float>(g.cell_h * n) > avail_h;
  return g;
}

}  // namespace femxdem::explorer
