#pragma once
// The read-out of a plot under the cursor: the data point drawn nearest to
// a pixel, with its values in data units. A CPU query on the frame data and
// its layout (as pick.hpp is for the mesh), testable without GL.
#include <limits>
#include <string>

#include "femxdem/frame/plot.hpp"

namespace femxdem::frame {

inline constexpr float kPlotReadoutMargin = 6;  // px round the axes

struct PlotReadout {
  bool hit = false;
  int series = -1;                                      // index into PlotFrame::series
  int index = -1;                                       // the point's index in that series
  double x = std::numeric_limits<double>::quiet_NaN();  // data units (not log10)
  double y = std::numeric_limits<double>::quiet_NaN();
  float px = 0, py = 0;  // where the point is drawn
};

// Of the finite points of every series, the one drawn nearest (px, py),
// when (px, py) lies inside the axes or within kPlotReadoutMargin pixels of
// them; ties go to the earlier series and point. On a log axis (make_log_plot) the value is 10^ of
// the drawn one.
PlotReadout plot_readout(const PlotFrame& f, const PlotLayout& l, float px, float py);

// "SERIES: x = X, y = Y (point K)", then the axes' labels ("x: …", "y: …"),
// each on its line when the plot has it.
std::string plot_readout_text(const PlotFrame& f, const PlotReadout& r);

}  // namespace femxdem::frame
