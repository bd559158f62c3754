#pragma once
// Frame data of a 2D line plot: x/y polylines, axis ranges, ticks, labels,
// a legend and a marker at the current step.
#include <string>
#include <vector>

#include "femxdem/frame/types.hpp"

namespace femxdem::frame {

struct PlotSeries {
  std::string label;
  Rgba color = colors::ink;
  std::vector<double> x, y;
  int current = -1;                         // index of the current step, −1 none
  bool line = true;                         // join the points (false: markers only, a scatter plot)
  float marker_px = 0;                      // > 0: a disc of this diameter [px] at every point
  std::vector<std::string> point_labels{};  // text beside each marker ([points] or empty)
  float width_px = 2;                       // line width
  float dash_px = 0;                        // dashed (envelopes) when > 0
  bool closed = false;                      // closed polygon (polar histograms)
};

struct PlotFrame {
  std::string title, xlabel, ylabel;
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  std::vector<Tick> xticks, yticks;
  std::vector<PlotSeries> series;
  bool equal_aspect = false;  // one data unit is as long in x as in y (polar plots)
  // Axes of log10 of the data (make_log_plot): the series hold the log10s.
  bool log_x = false, log_y = false;
  // The renderer's text height [px] (MacroFrame::text_px): the margins for
  // the title, tick labels and axis labels grow with it.
  float text_px = kTextPx;
};

// Ranges from the data (NaN and inf skipped), widened to tick multiples.
PlotFrame make_plot(std::string title, std::string xlabel, std::string ylabel,
                    std::vector<PlotSeries> series);

// Logarithmic axes (log10 of the data is plotted, ticks at the decades
// labelled with the data values): a log axis drops points ≤ 0 (NaN).
PlotFrame make_log_plot(std::string title, std::string xlabel, std::string ylabel,
                        std::vector<PlotSeries> series, bool log_x, bool log_y);

struct PlotLayout {
  Rect title;
  Rect axes;         // the data rectangle
  ViewTransform xf;  // data → pixel (non-uniform)
};
PlotLayout plot_layout(const PlotFrame& f, int width, int height);

}  // namespace femxdem::frame
