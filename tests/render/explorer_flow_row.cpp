// The Controls panel's flow of widgets (gui/explorer/flow_row.hpp) without a
// window: an ImGui frame on the CPU and a 200-px panel. Buttons placed with
// same_line_if_fits wrap to more lines and stay inside the panel, where the
// same buttons side by side (ImGui::SameLine) reach past its edge; the widths
// it predicts are those ImGui then gives the widgets; a check box's label too
// long for a line is wrapped at its spaces, the box inside the panel, its ID
// the same wrapped or not; a field's width leaves room for its label; a
// form's labels go above its fields, all or none, where one does not fit
// beside, and a combo is wide enough for its longest choice.
#include <imgui.h>
#include <imgui_internal.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "flow_row.hpp"
#include "imgui_panel_frame.hpp"
#include "widget_rows.hpp"

namespace flow = femxdem::explorer::flow;
using femxdem::explorer::WidgetRows;

namespace {

// One frame of a 200 x 600 px panel, `body` drawn in it.
template <class Body>
void in_panel(Body body) {
  femxdem::test::in_imgui_panel(200, 600, body);
}

const char* const kButtons[] = {"Open...", "Play", "Step", "Reset", "Run to e11 %", "Export CSV"};

}  // namespace

TEST_CASE("explorer: a flow row wraps buttons that do not fit the panel", "[explorer]") {
  in_panel([] {
    WidgetRows rows;
    rows.start();
    rows.begin("side by side");
    for (const char* b : kButtons) {
      if (b != kButtons[0]) ImGui::SameLine();
      ImGui::Button(b);
    }
    rows.begin("flow");
    float top = 0, bottom = 0;
    bool predicted = true;
    int beside = 0;
    for (const char* b : kButtons) {
      if (b != kButtons[0]) beside += flow::same_line_if_fits(flow::button_width(b)) ? 1 : 0;
      ImGui::Button(b);
      const ImVec2 a = ImGui::GetItemRectMin(), c = ImGui::GetItemRectMax();
      if (b == kButtons[0]) top = a.y;
      bottom = c.y;
      // The width it predicted is the one ImGui gave the button.
      if (std::abs((c.x - a.x) - flow::button_width(b)) > 0.5f) predicted = false;
    }
    rows.end();
    const float line_h = ImGui::GetFrameHeight();
    const auto c = rows.check();
    CHECK(c.strings == 2);
    CHECK(c.outside == 1);  // the buttons side by side, not the flow
    CHECK(c.first == "outside 'side by side'");
    CHECK(predicted);
    CHECK(beside >= 1);                   // some still side by side ...
    CHECK(beside < 5);                    // ... not all
    CHECK(bottom - top > 1.5f * line_h);  // on two lines or more
    CHECK(flow::line_width() > 150);
    CHECK(flow::line_width() <= 200);
  });
}

TEST_CASE("explorer: a long check box label is wrapped at its spaces, its ID kept", "[explorer]") {
  in_panel([] {
    const char* label = "polar histogram of the point, and a label as long as a sentence";
    const std::string fitted = flow::fitted_check_label(label);
    const std::string shown = fitted.substr(0, fitted.find("###"));
    CHECK(shown.find('\n') != std::string::npos);
    std::string joined = shown;
    for (char& ch : joined)
      if (ch == '\n') ch = ' ';
    CHECK(joined == label);  // no word lost or cut
    // The same ID as a short label would have had unwrapped: the label as given.
    CHECK(ImGui::GetID(fitted.c_str()) == ImGui::GetID((std::string("x###") + label).c_str()));
    CHECK(flow::fitted_check_label("short") == "short###short");
    WidgetRows rows;
    rows.start();
    rows.begin("wrapped box");
    bool v = false;
    ImGui::Checkbox(fitted.c_str(), &v);
    rows.begin("box as given");
    ImGui::Checkbox(label, &v);
    rows.end();
    const auto c = rows.check();
    CHECK(c.strings == 2);
    CHECK(c.outside == 1);
    CHECK(c.first == "outside 'box as given'");
    // A field and its label on one line, the field narrowed for it.
    const float w = flow::fitted_item_width(500, "a label");
    CHECK(w < 500);
    CHECK(flow::labelled_width(w, "a label") <= flow::line_width() + 0.5f);
    CHECK(flow::fitted_item_width(80, "min") == 80);  // room for both: as asked
  });
}

TEST_CASE("explorer: a form's labels go above its fields where the panel is narrow", "[explorer]") {
  in_panel([] {
    // A combo as wide as its longest choice shown whole (text, padding, arrow).
    const char* choices[] = {"short", "a much longer choice"};
    const float cw = flow::combo_width(10, choices, 2);
    CHECK(cw >= ImGui::CalcTextSize(choices[1]).x + ImGui::GetFrameHeight());
    CHECK(flow::combo_width(cw + 40, choices, 2) == cw + 40);
    // Beside where every field fits with its label, else none is.
    CHECK(flow::labels_beside({flow::labelled_width(60, "tol"), flow::labelled_width(80, "cuts")}));
    CHECK_FALSE(flow::labels_beside(
        {flow::labelled_width(60, "tol"), flow::labelled_width(300, "predictor")}));
    WidgetRows rows;
    rows.start();
    rows.begin("above");
    float value = 0;
    const std::string above = flow::field_label("predictor", 150, false);
    const float field_top = ImGui::GetCursorScreenPos().y;
    ImGui::InputFloat(above.c_str(), &value);
    const float label_line = ImGui::GetItemRectMin().y;
    rows.end();
    const std::string beside = flow::field_label("predictor", 60, true);
    CHECK(above == "###predictor");            // hidden: drawn above the field
    CHECK(beside == "predictor###predictor");  // shown on its right, the same ID
    CHECK(ImGui::GetID(above.c_str()) == ImGui::GetID(beside.c_str()));
    CHECK(label_line == field_top);
    CHECK(label_line >
          ImGui::GetWindowPos().y + ImGui::GetFrameHeight());  // a line under the label
    const auto c = rows.check();
    CHECK(c.outside == 0);
  });
}
