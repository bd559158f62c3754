#include "preset_selector.hpp"

#include <imgui.h>

#include <string>
#include <vector>

#include "femxdem/scene/presets.hpp"
#include "flow_row.hpp"

namespace femxdem::explorer {

void preset_selector(SimControl& sim) {
  // Index 0 is the scene as loaded; the GUI thread alone touches this.
  static int chosen = 0;
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"(scene's own)"};
    for (const auto& p : preset_names()) n.push_back(p);
    return n;
  }();
  // 140 px in ImGui's 13-px font, wide enough for the longest name; its
  // label above it where the panel has no room for it beside (flow_row.hpp).
  static const std::vector<const char*> choices = [] {
    std::vector<const char*> c;
    for (const auto& n : names) c.push_back(n.c_str());
    return c;
  }();
  const float w = flow::combo_width(140 * ImGui::GetFontSize() / 13, choices.data(),
                                    static_cast<int>(choices.size()));
  const std::string label =
      flow::field_label("preset", w, flow::labels_beside({flow::labelled_width(w, "preset")}));
  if (ImGui::BeginCombo(label.c_str(), names[static_cast<std::size_t>(chosen)].c_str())) {
    for (int k = 0; k < static_cast<int>(names.size()); ++k) {
      if (ImGui::Selectable(names[static_cast<std::size_t>(k)].c_str(), k == chosen) &&
          k != chosen) {
        chosen = k;
        sim.post({Request::Kind::Preset, -1, 0,
                  k == 0 ? std::string() : names[static_cast<std::size_t>(k)]});
      }
      if (k > 0 && ImGui::IsItemHovered())
        ImGui::SetTooltip("%s",
                          find_preset(names[static_cast<std::size_t>(k)]).description.c_str());
    }
    ImGui::EndCombo();
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("(a preset applies on Reset)");
  ImGui::PopStyleColor();
}

}  // namespace femxdem::explorer
