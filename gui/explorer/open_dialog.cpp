#include "open_dialog.hpp"

#include <imgui.h>

#include <array>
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
  // Two tabs: the run folders found near the working folder and the
  // built-in scenes, or a folder browser (folder_browser.hpp).
  if (ImGui::BeginTabBar("##open_tabs")) {
    if (ImGui::BeginTabItem("Found")) {
      ImGui::BeginChild("choices", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
      for (const OpenChoice& c : choices_)
        if (ImGui::Selectable(c.label.c_str(), c.path == path_))
          std::snprintf(path_, sizeof path_, "%s", c.path.c_str());
      ImGui::EndChild();
      ImGui::EndTabItem();
    }
    const bool browse = ImGui::BeginTabItem("Browse folders");
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const std::array<int, 2> at{static_cast<int>(0.5f * (a.x + b.x)),
                                static_cast<int>(0.5f * (a.y + b.y))};
    if (at != tab_logged_) log.write("open tab browse at %d %d", at[0], at[1]);
    tab_logged_ = at;
    if (browse) {
      ImGui::BeginChild("browse", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
      browser_.draw(path_, sizeof path_, log);
      ImGui::EndChild();
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  const ImVec2 oa = ImGui::GetCursorScreenPos();
  const bool open = ImGui::Button("Open");
  const ImVec2 ob = ImGui::GetItemRectMax();
  const std::array<int, 2> open_at{static_cast<int>(0.5f * (oa.x + ob.x)),
                                   static_cast<int>(0.5f * (oa.y + ob.y))};
  if (open_at != open_logged_) log.write("open dialog button at %d %d", open_at[0], open_at[1]);
  open_logged_ = open_at;
  if ((open || enter) && path_[0]) {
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
