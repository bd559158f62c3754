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
  std::size_t views() const { return (macro ? 1 : 0) + ve.size() + plots.size(); }
};

// One view per column, equal widths, full height, in the order macro, VEs,
// plots. Each view is drawn exactly as the GUI draws it at that size.
std::vector<Rect> frame_set_layout(const FrameSet& f, int width, int height);

}  // namespace femxdem::frame
