#pragma once
// Zoom and pan of one view of the explorer (the macro mesh, the VE) by the
// mouse: the wheel over the view zooms about the cursor (×1.25 a notch), a
// drag with the middle button, or Shift + left drag, pans. The left click
// (select a Gauss point) and the right click (compare) keep their meaning:
// a Shift + left press starts a pan, not a pick. The zoom lives in the
// frame data (MacroFrame::zoom, VeFrame::zoom, frame/view_zoom.hpp), so the
// picture, the picking (the layout's inverse transform) and a panel
// exported at another size all use the same transform.
#include <imgui.h>

#include "femxdem/frame/view_zoom.hpp"

namespace femxdem::frame {
struct Rect;
struct ViewTransform;
}  // namespace femxdem::frame

namespace femxdem::explorer {

inline constexpr double kWheelZoomStep = 1.25;  // per wheel notch

class ViewNavigation {
 public:
  // Once a frame after the view's ImGui::Image: `hovered` whether the
  // image is (ImGui::IsItemHovered() right after it), `base` and `area` the
  // view's fitted transform and area (MacroLayout, VeLayout), `origin` the
  // image's top-left corner in window pixels. `slot` tells the views of a
  // side-by-side pair apart (a drag pans from the one it started on).
  // True when the zoom changed.
  bool handle(bool hovered, const frame::ViewTransform& base, const frame::Rect& area,
              ImVec2 origin, int slot = 0);
  void reset();
  // ImGui's wheel amount per notch of the shell (1 on the desktop's GLFW;
  // the browser's differs, gui/web/main_web.cpp).
  void set_wheel_scale(double s) { wheel_scale_ = s; }
  const frame::ViewZoom& zoom() const { return zoom_; }
  // Counts the changes: the views' redraw keys.
  int generation() const { return generation_; }
  bool panning() const { return drag_slot_ >= 0; }
  // A Shift + left press is a pan, not a pick.
  static bool pan_modifier() { return ImGui::GetIO().KeyShift; }

 private:
  frame::ViewZoom zoom_;
  double wheel_scale_ = 1;
  int generation_ = 0;
  int drag_slot_ = -1;  // the slot a pan started on, −1 none
  ImGuiMouseButton drag_button_ = ImGuiMouseButton_Middle;
};

}  // namespace femxdem::explorer
