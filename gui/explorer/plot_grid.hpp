#pragma once
// The Plots window's cells: how many columns and how large, so that every
// plot's labels fit uncut at the text size shown. At 1280x800 three plots a
// row leave about 200 px each for 13-px text; at --ui-scale 2 on 1920x1080
// the same grid gave 260 × 150 px cells for 26-px text (titles cut, ticks on
// top of each other). Fewer columns where the labels need it, and rows never
// lower than a height in text lines: the window then scrolls.
#include <functional>

namespace femxdem::explorer {

struct PlotGrid {
  int cols = 1, rows = 1;
  int cell_w = 16, cell_h = 16;  // px
  bool scrolls = false;          // the rows are taller than the region
};

// The lowest a plot cell may be, in px for text `text_px` high: title, y
// label, axes of a few tick rows, x ticks and x label.
float min_plot_height(float text_px);

// `n` plots in an avail_w × avail_h region, cells `gap` apart: the most
// columns (at most 3, and 2 for up to four plots) at which `fits(w, h)` holds
// for every plot's labels, else one; each row as high as the region allows,
// but at least `min_h`.
PlotGrid plot_grid(int n, float avail_w, float avail_h, float gap, float min_h,
                   const std::function<bool(int w, int h)>& fits);

}  // namespace femxdem::explorer
