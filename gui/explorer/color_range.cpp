// Colour-bar lock, manual range and log scale (see color_range.hpp).
#include "color_range.hpp"

#include <imgui.h>

#include "flow_row.hpp"

namespace femxdem::explorer {

namespace {
std::array<int, 2>
item_centre_left() {  // the checkbox square of the last item (a wrapped label's top line)
  const ImVec2 a = ImGui::GetItemRectMin();
  const float r = 0.5f * ImGui::GetFrameHeight();
  return {static_cast<int>(a.x + r), static_cast<int>(a.y + r)};
}
}  // namespace

void ColorRangeControls::draw(int field, const frame::ColorBar& shown, EventLog& log) {
  bool changed = false;
  if (field != field_) {  // another quantity: its own range
    if (lock_ || log_) changed = true;
    field_ = field, lock_ = false, log_ = false;
  }
  ImGui::TextUnformatted("Colour bar");
  // One row for both where they fit (the Controls panel is full at 800 px).
  flow::same_line_if_fits(flow::check_width("lock range"));
  if (ImGui::Checkbox(flow::fitted_check_label("lock range").c_str(), &lock_)) {
    // Keep what is shown now, in field units (a log bar's lo/hi are log10).
    lo_ = shown.value_lo(), hi_ = shown.value_hi();
    changed = true;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("keep the current min and max over steps, so colours compare across steps");
  const auto lock_at = item_centre_left();
  if (lock_at != lock_at_) log.write("colour range lock at %d %d", lock_at[0], lock_at[1]);
  lock_at_ = lock_at;
  // Min and max: editing either locks the range to the typed values.
  double lo = lock_ ? lo_ : shown.value_lo(), hi = lock_ ? hi_ : shown.value_hi();
  const float field_w = ImGui::GetFontSize() * 6;
  ImGui::SetNextItemWidth(flow::fitted_item_width(field_w, "min"));
  const bool e_lo =
      ImGui::InputDouble("min", &lo, 0, 0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue);
  flow::same_line_if_fits(flow::labelled_width(field_w, "max"));
  ImGui::SetNextItemWidth(flow::fitted_item_width(field_w, "max"));
  const bool e_hi =
      ImGui::InputDouble("max", &hi, 0, 0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue);
  if ((e_lo || e_hi) && hi > lo) {
    lock_ = true, lo_ = lo, hi_ = hi;
    changed = true;
  }
  const double min_now = lock_ ? lo_ : shown.value_lo();
  const bool can_log = min_now > 0;
  if (!can_log && log_) log_ = false, changed = true;
  ImGui::BeginDisabled(!can_log);
  if (ImGui::Checkbox(flow::fitted_check_label("log scale").c_str(), &log_)) {
    // A log bar keeps its (positive) range: a later step's data reaching
    // zero would have no logarithm.
    if (log_ && !lock_) lock_ = true, lo_ = shown.value_lo(), hi_ = shown.value_hi();
    changed = true;
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(can_log ? "colour by log10 of the value"
                              : "log scale needs min > 0: lock a positive range first");
  const auto log_at = item_centre_left();
  if (log_at != log_at_) log.write("colour range log at %d %d", log_at[0], log_at[1]);
  log_at_ = log_at;
  if (changed) {
    ++generation_;
    log.write("colour range lock %d min %.6g max %.6g log %d", lock_ ? 1 : 0, lo_, hi_,
              log_ ? 1 : 0);
  }
}

void ColorRangeControls::apply(frame::MacroField& f) const {
  frame::FieldScale{lock_, lo_, hi_, log_}.apply(f);
}

}  // namespace femxdem::explorer
