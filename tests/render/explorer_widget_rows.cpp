// The Controls panel's legibility check (gui/explorer/widget_rows.hpp)
// without a window: an ImGui frame on the CPU, a 200-px panel, and rows of
// widgets. A row wider than the panel (ImGui clips it at the edge) is
// "outside", named; a wrapped text, a short one and buttons side by side are
// not; an empty row is no string; the window keeps the extent ImGui gave it.
#include <imgui.h>
#include <imgui_internal.h>

#include <catch2/catch.hpp>
#include <string>

#include "imgui_panel_frame.hpp"
#include "widget_rows.hpp"

using femxdem::explorer::WidgetRows;

TEST_CASE("explorer: widget rows wider than the panel are named as cut at its edge", "[explorer]") {
  const std::string long_text(80, 'w');
  WidgetRows rows;
  femxdem::render::TextCheck c;
  float extent = 0, text_w = 0;
  femxdem::test::in_imgui_panel(200, 400, [&] {
    rows.start();
    rows.begin("short");
    ImGui::TextUnformatted("ok");
    rows.begin("long");
    ImGui::TextUnformatted(long_text.c_str());
    rows.begin("wrapped");
    ImGui::TextWrapped("%s", (long_text + " " + long_text).c_str());
    rows.begin("buttons");
    ImGui::Button("a");
    ImGui::SameLine();
    ImGui::Button("b");
    rows.begin("empty");
    rows.end();
    c = rows.check();
    extent = ImGui::GetCurrentWindow()->DC.CursorMaxPos.x;
    text_w = ImGui::CalcTextSize(long_text.c_str()).x;
  });
  CHECK(rows.width() > 150);
  CHECK(rows.width() <= 200);
  CHECK(c.strings == 4);
  CHECK(c.outside == 1);
  CHECK(c.first == "outside 'long'");
  CHECK(c.cut == 0);
  CHECK(c.overlapping == 0);
  CHECK(extent >= text_w);  // the long row still widens the window's content
}
