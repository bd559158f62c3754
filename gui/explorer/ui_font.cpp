#include "ui_font.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace femxdem::explorer {

namespace {

float g_scale = 1;
ImFont* g_view_font = nullptr;

// Latin-1, Greek (ε, σ, β), dashes, ellipsis, arrows, the minus sign.
const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027,
                           0x2190, 0x2193, 0x2212, 0x2212, 0};

bool readable(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  std::fclose(f);
  return true;
}

}  // namespace

std::string set_ui_scale(float scale, const std::string& font_file) {
  scale = std::clamp(scale, kUiScaleMin, kUiScaleMax);
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  std::string note;
  ImFont* ui = nullptr;
  // The first font added is the windows' font; checked first, as ImGui
  // asserts on a file it cannot open.
  if (readable(font_file))
    ui = io.Fonts->AddFontFromFileTTF(font_file.c_str(), 15.0f * scale, nullptr, kRanges);
  if (!ui) {
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&cfg);
    note = "font " + font_file +
           " not found (Debian package fonts-dejavu-core): ImGui's default font is used";
  }
  ImFontConfig view;
  view.SizePixels = 13.0f * scale;
  g_view_font = io.Fonts->AddFontDefault(&view);
  io.Fonts->Build();
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsLight(&style);
  style.ScaleAllSizes(scale);
  g_scale = scale;
  return note;
}

float ui_scale() {
  return g_scale;
}

ImFont* view_font() {
  return g_view_font;
}

}  // namespace femxdem::explorer
