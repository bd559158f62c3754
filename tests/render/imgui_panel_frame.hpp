#pragma once
// One ImGui frame with no window system and no GL: a panel of w × h px at the
// origin of an 800 × 600 display, `body` drawn in it (the font atlas built on
// the CPU), for tests of how the explorer's widgets lay themselves out.
#include <imgui.h>

namespace femxdem::test {

template <class Body>
void in_imgui_panel(float w, float h, Body body) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(800, 600);
  io.DeltaTime = 1.0f / 60;
  io.IniFilename = nullptr;  // no imgui.ini written
  unsigned char* pixels = nullptr;
  int aw = 0, ah = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &aw, &ah);  // the font atlas, on the CPU
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoSavedSettings);
  body();
  ImGui::End();
  ImGui::EndFrame();
  ImGui::DestroyContext();
}

}  // namespace femxdem::test
