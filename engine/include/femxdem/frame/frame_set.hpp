#pragma once
// Everything one headless frame (or one GUI screenshot) shows.
#include <optional>
#include <vector>

#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/ve.hpp"

namespace femxdem::frame {

struct FrameSet {
  std::optional<MacroFrame> macro;
  std::vector<VeFrame> ve;        // VEs of chosen Gauss points
  std::vector<PlotFrame> plots;
  int plot_rows = 1;              // plots stacked this many per column (≥ 1)
  std::size_t views() const { return (macro ? 1 : 0) + ve.size() + plots.size(); }
};

// Views in columns of equal width, in the order macro, VEs, plots: the macro
// view and each VE take a full-height column; plots fill columns of
// plot_rows equal rows, top to bottom. Integer pixel edges, so each view is an
// exact sub-image, drawn exactly as the GUI draws a view of that size.
std::vector<Rect> frame_set_layout(const FrameSet& f, int width, int height);

}  // namespace femxdem::frame
