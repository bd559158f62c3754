#pragma once
// Where a plot's legend goes: the corner of the axes that hides the fewest
// curve samples, in as many columns as it takes to stay inside the axes.
// Pure geometry (label widths come from the caller's font), so the choice is
// the same in the GUI, headless frames and the browser, and testable without GL.
#include <vector>

#include "femxdem/frame/plot.hpp"

namespace femxdem::frame {

struct LegendEntry {
  std::size_t series = 0;  // index into PlotFrame::series
  float x = 0, y = 0;      // top-left of the entry (swatch starts at x + 8) [px]
  float width = 0;         // room for swatch and label [px]
};

struct LegendLayout {
  Rect box;  // background rectangle [px], empty when no labels
  std::vector<LegendEntry> entries;
  int columns = 0, rows = 0;
  int corner = 0;          // 0 top left, 1 top right, 2 bottom left, 3 bottom right
  std::size_t hidden = 0;  // curve samples under the box (every ~3 px along lines)
};

// label_width[i]: pixel width of series[i].label (ignored for empty labels);
// row_height: one text line plus spacing. Entries wider than a column share
// of the axes are given that share (the renderer fits the label text).
LegendLayout legend_layout(const PlotFrame& f, const PlotLayout& l,
                           const std::vector<float>& label_width, float row_height);

}  // namespace femxdem::frame
