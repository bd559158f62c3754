#include "widget_rows.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace femxdem::explorer {

void WidgetRows::start() {
  rows_.clear();
  open_ = false;
  const ImGuiWindow* w = ImGui::GetCurrentWindow();
  // The rows in the panel's scrolled content, from the visible left edge.
  origin_x_ = w->InnerClipRect.Min.x;
  origin_y_ = w->Pos.y - w->Scroll.y;
  width_ = w->InnerClipRect.GetWidth();
}

void WidgetRows::begin(std::string name) {
  if (open_) end();
  ImGuiWindow* w = ImGui::GetCurrentWindow();
  // The running extent from here on is this row's; the window's is put back in end().
  saved_x_ = w->DC.CursorMaxPos.x, saved_y_ = w->DC.CursorMaxPos.y;
  x0_ = w->DC.CursorPos.x, y0_ = w->DC.CursorPos.y;
  w->DC.CursorMaxPos = w->DC.CursorPos;
  name_ = std::move(name);
  open_ = true;
}

void WidgetRows::end() {
  if (!open_) return;
  ImGuiWindow* w = ImGui::GetCurrentWindow();
  const ImVec2 ext = w->DC.CursorMaxPos;
  if (ext.y > y0_)  // an empty row (nothing submitted) is no text
    rows_.push_back(
        {x0_ - origin_x_, y0_ - origin_y_, ext.x - origin_x_, ext.y - origin_y_, name_, false});
  w->DC.CursorMaxPos = ImVec2(std::max(saved_x_, ext.x), std::max(saved_y_, ext.y));
  open_ = false;
}

render::TextCheck WidgetRows::check() const {
  // Only the width binds: the panel scrolls up and down.
  return render::check_text(rows_, static_cast<int>(std::lround(width_)),
                            std::numeric_limits<int>::max() / 2);
}

}  // namespace femxdem::explorer
