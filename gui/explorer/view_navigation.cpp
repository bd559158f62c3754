#include "view_navigation.hpp"

#include <cmath>

#include "femxdem/frame/types.hpp"

namespace femxdem::explorer {

bool ViewNavigation::handle(bool hovered, const frame::ViewTransform& base, const frame::Rect& area,
                            ImVec2 origin, int slot) {
  const ImGuiIO& io = ImGui::GetIO();
  const frame::ViewZoom before = zoom_;
  // Wheel notches of this frame (several may arrive in one: the factors
  // compose about the same point, so the result does not depend on frames).
  if (hovered && io.MouseWheel != 0) {
    const double f = std::pow(kWheelZoomStep, static_cast<double>(io.MouseWheel) * wheel_scale_);
    zoom_ =
        frame::zoom_about(zoom_, base, area, f, io.MousePos.x - origin.x, io.MousePos.y - origin.y);
  }
  // A pan starts on the view (middle press, or Shift + left press) and goes
  // on while that button is held, also when the cursor leaves the view.
  if (drag_slot_ < 0 && hovered) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle))
      drag_slot_ = slot, drag_button_ = ImGuiMouseButton_Middle;
    else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && pan_modifier())
      drag_slot_ = slot, drag_button_ = ImGuiMouseButton_Left;
  } else if (drag_slot_ == slot) {
    if (!ImGui::IsMouseDown(drag_button_)) {
      drag_slot_ = -1;
    } else if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
      zoom_ = frame::pan_by(zoom_, base, area, io.MouseDelta.x, io.MouseDelta.y);
    }
  }
  if (zoom_ == before) return false;
  ++generation_;
  return true;
}

void ViewNavigation::reset() {
  if (zoom_.identity()) return;
  zoom_ = {};
  ++generation_;
}

}  // namespace femxdem::explorer
