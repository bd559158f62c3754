#include "flow_row.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstring>

namespace femxdem::explorer::flow {

namespace {

// The label's visible part (ImGui hides from "##" on).
float label_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x;
}

// The right edge of the window's content, in screen pixels (where
// TextWrapped wraps, a scroll bar taken off).
float right_edge() {
  return ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
}

// Room from the cursor to the right edge.
float room() {
  return right_edge() - ImGui::GetCursorScreenPos().x;
}

}  // namespace

float text_width(const char* text) {
  return ImGui::CalcTextSize(text).x;
}

float button_width(const char* label) {
  return label_width(label) + 2 * ImGui::GetStyle().FramePadding.x;
}

float check_width(const char* label) {
  const float w = label_width(label);
  return ImGui::GetFrameHeight() + (w > 0 ? ImGui::GetStyle().ItemInnerSpacing.x + w : 0);
}

float labelled_width(float item_w, const char* label) {
  const float w = label_width(label);
  return item_w + (w > 0 ? ImGui::GetStyle().ItemInnerSpacing.x + w : 0);
}

float line_width() {
  return ImGui::GetWindowContentRegionMax().x - ImGui::GetWindowContentRegionMin().x;
}

bool same_line_if_fits(float w) {
  // Half a pixel of slack: widths are sums of floats.
  const float x = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
  if (x + w > right_edge() + 0.5f) return false;
  ImGui::SameLine();
  return true;
}

std::string fitted_label(const char* label, float before) {
  // The last "###" names the widget: the same ID wrapped or not (a header
  // stays open when the panel narrows).
  const std::string id = std::string("###") + label;
  const char* hash = std::strstr(label, "##");
  const std::string shown(label,
                          hash ? static_cast<std::size_t>(hash - label) : std::strlen(label));
  const float width = room() - before;
  if (label_width(label) <= width + 0.5f) return shown + id;
  // Greedy at spaces: each line as long as fits; a word longer than a line
  // is a line of its own (ImGui cannot break it either).
  std::string out, line;
  std::size_t at = 0;
  while (at <= shown.size()) {
    std::size_t end = shown.find(' ', at);
    if (end == std::string::npos) end = shown.size();
    const std::string word = shown.substr(at, end - at);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && ImGui::CalcTextSize(longer.c_str()).x > width + 0.5f) {
      out += line + "\n";
      line = word;
    } else {
      line = longer;
    }
    at = end + 1;
  }
  return out + line + id;
}

std::string fitted_check_label(const char* label) {
  return fitted_label(label, ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x);
}

float fitted_item_width(float want, const char* label) {
  const float w = label_width(label);
  const float beside = w > 0 ? ImGui::GetStyle().ItemInnerSpacing.x + w : 0;
  return std::max(std::min(want, room() - beside), 4 * ImGui::GetFontSize());
}

float combo_width(float want, const char* const* choices, int n) {
  // The choice shown from the frame's left padding to the arrow (a frame height wide).
  float text = 0;
  for (int k = 0; k < n; ++k) text = std::max(text, label_width(choices[k]));
  return std::max(want, text + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetFrameHeight());
}

bool labels_beside(std::initializer_list<float> labelled_widths) {
  const float line = line_width();
  for (float w : labelled_widths)
    if (w > line + 0.5f) return false;
  return true;
}

std::string field_label(const char* label, float w, bool beside) {
  const char* hash = std::strstr(label, "##");
  const std::string shown(label,
                          hash ? static_cast<std::size_t>(hash - label) : std::strlen(label));
  const std::string id = std::string("###") + label;
  if (!beside) ImGui::TextUnformatted(shown.c_str());
  ImGui::SetNextItemWidth(std::min(w, line_width()));
  return beside ? shown + id : id;
}

}  // namespace femxdem::explorer::flow
