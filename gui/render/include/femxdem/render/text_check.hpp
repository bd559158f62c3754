#pragma once
// Is a view's text legible as drawn: every string whole (not cut with ".."),
// inside the view, and clear of every other string? From the boxes the
// renderer records (Renderer::text_boxes()), so it measures the font and
// the placement the picture has. The explorer logs it for every view it
// draws, and for the rows of its Controls panel's widgets
// (gui/explorer/widget_rows.hpp); its GUI test requires all clear at
// 1280x800, 1920x1080 and 1920x1080 with --ui-scale 2.
#include <string>
#include <vector>

#include "femxdem/render/renderer.hpp"

namespace femxdem::render {

struct TextCheck {
  int strings = 0;      // boxes checked
  int cut = 0;          // cut with ".." to fit
  int outside = 0;      // reaching beyond the view by more than half a pixel
  int overlapping = 0;  // pairs of boxes that share more than half a pixel each way
  std::string first;    // the first problem, e.g. "overlap 'q/s3' 'strain [%]'" ("" none)
  bool clear() const { return cut == 0 && outside == 0 && overlapping == 0; }
};

TextCheck check_text(const std::vector<TextBox>& boxes, int width, int height);

}  // namespace femxdem::render
