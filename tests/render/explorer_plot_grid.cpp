// The Plots window's grid (gui/explorer/plot_grid.hpp) with a stand-in for
// the labels' fit, and the labels' fit (plot_fit.hpp) in the views' font at
// --ui-scale 1 and 2 (an ImGui context builds its font atlas on the CPU).
#include <imgui.h>

#include <catch2/catch.hpp>

#include "femxdem/frame/plot.hpp"
#include "plot_fit.hpp"
#include "plot_grid.hpp"
#include "ui_font.hpp"

using namespace femxdem;
using namespace femxdem::explorer;

TEST_CASE("explorer: the plot grid takes fewer columns, then taller rows, until labels fit",
          "[explorer]") {
  // Room enough: three columns of the region's height shares, no scrolling.
  auto g = plot_grid(7, 920, 600, 8, 104, [](int, int) { return true; });
  CHECK(g.cols == 3);
  CHECK(g.rows == 3);
  CHECK(g.cell_w == 301);  // (920 - 2·8) / 3
  CHECK(g.cell_h == 194);  // (600 - 2·8) / 3
  CHECK_FALSE(g.scrolls);
  // Labels needing 400 px: two columns; 300 px high: rows grow past the
  // region's share (4 rows in 600 px), and the window scrolls.
  g = plot_grid(7, 920, 600, 8, 104, [](int w, int h) { return w >= 400 && h >= 300; });
  CHECK(g.cols == 2);
  CHECK(g.rows == 4);
  CHECK(g.cell_w == 456);
  CHECK(g.cell_h >= 300);
  CHECK(g.scrolls);
  // Rows never under the lowest height given.
  g = plot_grid(9, 920, 200, 8, 104, [](int, int) { return true; });
  CHECK(g.cell_h == 104);
  CHECK(g.scrolls);
  // At most two columns for four plots, as before.
  CHECK(plot_grid(4, 920, 600, 8, 104, [](int, int) { return true; }).cols == 2);
}

TEST_CASE("explorer: a plot's labels fit its cell at the views' text size", "[explorer]") {
  ImGui::CreateContext();
  frame::PlotSeries s{"element 3, gp 2", frame::colors::ink, {0, 1, 2}, {0, 1, 4}, 2};
  for (const float scale : {1.0f, 2.0f}) {
    CAPTURE(scale);
    set_ui_scale(scale, "");  // the views' font: ImGui's default at 13 px × scale
    // A frame, for PushFont (the atlas built on the CPU, no GL).
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(800, 600);
    unsigned char* px = nullptr;
    int tw = 0, th = 0;
    io.Fonts->GetTexDataAsRGBA32(&px, &tw, &th);
    ImGui::NewFrame();
    ImGui::PushFont(view_font());
    frame::PlotFrame p = frame::make_plot("strain invariant [%]", "e11 [%]", "", {s});
    p.text_px = 13.0f * scale;
    // Room in proportion to the text: everything whole.
    frame::PlotFrame q = p;
    CHECK(fit_plot_labels(q, static_cast<int>(260 * scale), static_cast<int>(150 * scale)));
    CHECK(q.series[0].label == "element 3, gp 2");
    // 26-px text in a 260 × 150 cell (the old grid at scale 2): no room.
    q = p;
    if (scale == 2.0f) CHECK_FALSE(fit_plot_labels(q, 260, 150));
    // Narrower: the legend's point named short, as it does not fit whole.
    q = p;
    CHECK(fit_plot_labels(q, static_cast<int>(150 * scale), static_cast<int>(150 * scale)));
    CHECK(q.series[0].label == "3:2");
    // A Newton plot at step 120 in a two-column cell of 1920x1080 at scale 2.
    frame::PlotFrame n = frame::make_plot("Newton iterations, step 120", "iteration", "", {});
    n.text_px = 13.0f * scale;
    CHECK(fit_plot_labels(n, static_cast<int>(182 * scale), static_cast<int>(150 * scale)));
    CHECK(n.title == "Newton, step 120");
    ImGui::PopFont();
    ImGui::EndFrame();
  }
  ImGui::DestroyContext();
}
