#include "open_dialog.hpp"

#include <imgui.h>

#include <cstdio>

namespace femxdem::explorer {

void OpenDialog::draw(SimControl& sim, EventLog& log) {
  const bool clicked = ImGui::Button("Open...");
  if (!logged_) {  // where it is, for the end-to-end tests' clicks
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    log.write("open button at %d %d", static_cast<int>(0.5f * (a.x + b.x)),
              static_cast<int>(0.5f * (a.y + b.y)));
    logged_ = true;
  }
  if (clicked) {
    choices_ = open_choices(folder_);
    ImGui::OpenPopup("Open a run folder or a scene");
    focus_ = true;
    shown_logged_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(520, 380), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal("Open a run folder or a scene")) return;
  ImGui::TextWrapped(
      "A run folder written by femxdem run is explored without recomputing it; a scene is "
      "computed here.");
  ImGui::SetNextItemWidth(-1);
  if (focus_) ImGui::SetKeyboardFocusHere();  // type at once
  focus_ = false;
  const bool enter =
      ImGui::InputText("##path", path_, sizeof path_, ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::IsItemActive() && !shown_logged_) {  // the tests type once the field has the keys
    log.write("open dialog shown");
    shown_logged_ = true;
  }
  ImGui::BeginChild("choices", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
  for (const OpenChoice& c : choices_)
    if (ImGui::Selectable(c.label.c_str(), c.path == path_))
      std::snprintf(path_, sizeof path_, "%s", c.path.c_str());
  ImGui::EndChild();
  if ((ImGui::Button("Open") || enter) && path_[0]) {
    Request r{Request::Kind::Open};
    r.path = path_;
    sim.post(r);
    log.write("open %s", path_);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace femxdem::explorer
