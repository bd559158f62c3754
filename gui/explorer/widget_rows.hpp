#pragma once
// The legibility check of a panel's widgets (the Controls panel), as
// render/text_check.hpp checks the views' text: ImGui does not shorten a
// label, it clips what passes the window's right edge (or goes under its
// scroll bar), so a widget row too wide for the panel is a label cut. The
// panel names its rows (begin(NAME) before a row's widgets, end() after
// them); each row's box is the extent of the items it submitted, and the
// check counts the rows, those reaching past the visible width ("outside")
// and any two that share pixels ("overlapping"). A row that flows onto more
// lines (flow_row.hpp) is one box over all of them. ImGui internals: the
// window's running item extent (DC.CursorMaxPos), kept as ImGui had it.
#include <cmath>
#include <string>
#include <vector>

#include "femxdem/render/text_check.hpp"

namespace femxdem::explorer {

class WidgetRows {
 public:
  // Between ImGui::Begin() and End() of the panel: a new frame's rows.
  void start();
  void begin(std::string name);
  void end();
  // The rows of this frame checked against the panel's visible width.
  render::TextCheck check() const;
  // The panel's visible width (its clip rectangle less any scroll bar), px.
  int width() const { return static_cast<int>(std::lround(width_)); }

 private:
  std::vector<render::TextBox> rows_;
  std::string name_;
  float x0_ = 0, y0_ = 0, saved_x_ = 0, saved_y_ = 0, width_ = 0, origin_x_ = 0, origin_y_ = 0;
  bool open_ = false;
};

}  // namespace femxdem::explorer
