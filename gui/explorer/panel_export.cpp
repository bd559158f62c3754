#include "panel_export.hpp"

#include <imgui.h>

#include "flow_row.hpp"

namespace femxdem::explorer {

namespace {

// An item's centre in window pixels, for the GUI tests' clicks.
std::string centre_of_last_item() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return std::to_string(static_cast<int>(0.5f * (a.x + b.x))) + " " +
         std::to_string(static_cast<int>(0.5f * (a.y + b.y)));
}

}  // namespace

bool PanelExportControls::draw(const std::vector<Choice>& choices, EventLog& log,
                               std::string& error) {
  if (choices.empty()) return false;
  const Choice* now = nullptr;
  for (const auto& c : choices)
    if (c.name == panel_) now = &c;
  if (!now) now = &choices.front(), panel_ = now->name;  // the compared VE or a plot went away
  const float em = ImGui::GetFontSize() / 13.0f;
  ImGui::TextUnformatted("Export panel");
  // Each widget beside the previous one where it fits (flow_row.hpp).
  flow::same_line_if_fits(110 * em);
  ImGui::SetNextItemWidth(flow::fitted_item_width(110 * em, ""));
  if (ImGui::BeginCombo("##export_panel", now->label.c_str())) {
    // The list's first frame measures it (hidden, elsewhere): its entries
    // are logged once it is shown, for the GUI tests' clicks.
    const bool log_now = !choices_logged_ && !ImGui::IsWindowAppearing();
    for (const auto& c : choices) {
      if (ImGui::Selectable(c.label.c_str(), c.name == panel_)) {
        panel_ = c.name;
        log.write("export panel chosen %s", panel_.c_str());
      }
      const std::string line = "export panel choice " + c.name + " at " + centre_of_last_item();
      if (log_now) log.write("%s", line.c_str());
    }
    choices_logged_ = choices_logged_ || log_now;
    ImGui::EndCombo();
  } else {
    choices_logged_ = false;
  }
  const std::string combo_at = centre_of_last_item();
  ImGui::SetNextItemWidth(flow::fitted_item_width(60 * em, "W##export_w"));
  ImGui::InputInt("W##export_w", &w_, 0, 0);
  const std::string w_at = centre_of_last_item();
  flow::same_line_if_fits(flow::labelled_width(60 * em, "H##export_h"));
  ImGui::SetNextItemWidth(flow::fitted_item_width(60 * em, "H##export_h"));
  ImGui::InputInt("H##export_h", &h_, 0, 0);
  const std::string h_at = centre_of_last_item();
  // Beside W and H where it fits whole (a scroll bar narrows the panel), else under them.
  flow::same_line_if_fits(flow::button_width("Export PNG"));
  const bool pressed = ImGui::Button("Export PNG");
  const std::string button_at = centre_of_last_item();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the panel drawn again at W x H px, named by the step shown");
  const std::string size = " size " + std::to_string(w_) + " " + std::to_string(h_);
  const std::string at = "export panel combo at " + combo_at + " width at " + w_at + " height at " +
                         h_at + " button at " + button_at + size;
  if (at != logged_) log.write("%s", at.c_str());
  logged_ = at;
  if (!pressed) return false;
  if (w_ < kExportMin || w_ > kExportMax || h_ < kExportMin || h_ > kExportMax) {
    error = "Export panel: W " + std::to_string(w_) + " x H " + std::to_string(h_) +
            ": each must be in [" + std::to_string(kExportMin) + ", " + std::to_string(kExportMax) +
            "] px";
    log.write("export panel refused: %s", error.c_str());
    return false;
  }
  return true;
}

}  // namespace femxdem::explorer
