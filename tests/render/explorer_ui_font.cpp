// The explorer's text size (gui/explorer/ui_font.hpp) without a window: an
// ImGui context builds its font atlas on the CPU. The widgets' font is
// DejaVu Sans at 15 px × scale, the views' ImGui's default at 13 px × scale,
// every style size scaled from ImGui's defaults; a missing font file falls
// back to ImGui's default font with a note naming the package.
#include "ui_font.hpp"

#include <imgui.h>

#include <catch2/catch.hpp>
#include <filesystem>

using namespace femxdem::explorer;

namespace {

struct Context {
  Context() { ImGui::CreateContext(); }
  ~Context() { ImGui::DestroyContext(); }
};

}  // namespace

TEST_CASE("explorer: the UI scale sets the fonts and the style sizes", "[explorer]") {
  Context ctx;
  const ImGuiStyle defaults;
  for (const float scale : {1.0f, 2.0f, 0.5f}) {
    CAPTURE(scale);
    const std::string note = set_ui_scale(scale);
    CHECK(ui_scale() == scale);
    ImFontAtlas& fonts = *ImGui::GetIO().Fonts;
    REQUIRE(fonts.Fonts.Size == 2);
    REQUIRE(view_font() == fonts.Fonts[1]);
    CHECK(view_font()->FontSize == 13.0f * scale);
    if (std::filesystem::exists(kUiFontFile)) {
      CHECK(note.empty());
      CHECK(fonts.Fonts[0]->FontSize == 15.0f * scale);
      CHECK(fonts.Fonts[0]->FindGlyphNoFallback(0x03B5) != nullptr);  // ε
    }
    const ImGuiStyle& s = ImGui::GetStyle();
    CHECK(s.FramePadding.x == Approx(defaults.FramePadding.x * scale).epsilon(0.5 / 4));
    CHECK(s.ItemSpacing.y == Approx(defaults.ItemSpacing.y * scale).epsilon(0.5 / 4));
    CHECK(s.ScrollbarSize == Approx(defaults.ScrollbarSize * scale).epsilon(0.5 / 14));
  }
  // Out of [0.5, 4]: clamped (the shells refuse such values before).
  set_ui_scale(9);
  CHECK(ui_scale() == kUiScaleMax);
}

TEST_CASE("explorer: without its font file the UI uses ImGui's default font and says so",
          "[explorer]") {
  Context ctx;
  const std::string note = set_ui_scale(2, "/nonexistent-femxdem/DejaVuSans.ttf");
  CHECK(note.find("fonts-dejavu-core") != std::string::npos);
  CHECK(note.find("/nonexistent-femxdem/DejaVuSans.ttf") != std::string::npos);
  ImFontAtlas& fonts = *ImGui::GetIO().Fonts;
  REQUIRE(fonts.Fonts.Size == 2);
  CHECK(fonts.Fonts[0]->FontSize == 26.0f);  // ImGui's 13-px font, × 2
  CHECK(ImGui::GetStyle().FramePadding.x == ImGuiStyle().FramePadding.x * 2);
}
