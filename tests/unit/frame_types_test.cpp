// Colour maps, ticks, view transforms and plot series.
#include <catch2/catch.hpp>

#include "femxdem/frame/frame_set.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/types.hpp"

using namespace femxdem::frame;

TEST_CASE("colour-map index quantises to 256 levels and clamps", "[frame]") {
  CHECK(colormap_index(0.0, 0, 1) == 0);
  CHECK(colormap_index(1.0, 0, 1) == 255);
  CHECK(colormap_index(0.5, 0, 1) == 128);
  CHECK(colormap_index(-3.0, 0, 1) == 0);
  CHECK(colormap_index(7.0, 0, 1) == 255);
  CHECK(colormap_index(0.49, 0, 1) == 125);
  // Viridis ends: dark purple to yellow.
  const Rgba lo = colormap(ColorMap::Viridis, 0, 0, 1), hi = colormap(ColorMap::Viridis, 1, 0, 1);
  CHECK(lo.r < 80);
  CHECK(lo.b > 80);
  CHECK(hi.r > 240);
  CHECK(hi.g > 220);
  // Grey is a ramp.
  CHECK(colormap(ColorMap::Grey, 0, 0, 1).r == 0);
  CHECK(colormap(ColorMap::Grey, 1, 0, 1).r == 255);
}

TEST_CASE("nice ticks are round numbers inside the range", "[frame]") {
  auto t = nice_ticks(0, 1, 6);
  REQUIRE(t.size() == 6);
  CHECK(t[1].value == Approx(0.2));
  CHECK(t[1].label == "0.2");
  CHECK(t[0].label == "0.0");
  t = nice_ticks(-3.3, 17.9, 6);
  CHECK(t.front().value == Approx(0));
  CHECK(t.back().value == Approx(15));
  CHECK(t[1].label == "5");
  t = nice_ticks(0, 2e-4, 3);
  CHECK(t.back().label == "2.0e-04");
  CHECK(nice_ticks(4, 4).size() == 1);
}

TEST_CASE("fit_bounds keeps the aspect ratio and centres", "[frame]") {
  const ViewTransform xf = fit_bounds({0, 0, 2, 1}, {0, 0, 100, 100});
  CHECK(xf.sx == Approx(50));
  CHECK(xf.sy == Approx(-50));
  const V2 p = xf.to_pixel(0, 0);
  CHECK(p.x == Approx(0));
  CHECK(p.y == Approx(75));  // y up: world bottom is the lower pixel edge of the band
  double x, y;
  xf.to_world(50, 50, x, y);
  CHECK(x == Approx(1));
  CHECK(y == Approx(0.5));
}

TEST_CASE("plots get ranges widened to ticks and a current-step index", "[frame]") {
  PlotSeries s;
  s.label = "q/s3";
  s.x = {0, 0.5, 1.1, 2.3};
  s.y = {0, 1.2, 1.9, 1.4};
  s.current = 2;
  const PlotFrame p = make_plot("stress ratio", "e11 [%]", "q/s3", {s});
  CHECK(p.xmin == Approx(0));
  CHECK(p.xmax == Approx(2.5));
  CHECK(p.ymin == Approx(0));
  CHECK(p.ymax == Approx(2.0));
  REQUIRE_FALSE(p.xticks.empty());
  CHECK(p.series[0].current == 2);
  const PlotLayout l = plot_layout(p, 400, 300);
  const V2 o = l.xf.to_pixel(p.xmin, p.ymin), e = l.xf.to_pixel(p.xmax, p.ymax);
  CHECK(o.x == Approx(l.axes.x0));
  CHECK(o.y == Approx(l.axes.y1));
  CHECK(e.x == Approx(l.axes.x1));
  CHECK(e.y == Approx(l.axes.y0));
}

TEST_CASE("a frame set lays its views out in equal integer columns", "[frame]") {
  FrameSet f;
  f.macro = MacroFrame{};
  f.ve.resize(1);
  f.plots.resize(1);
  const auto r = frame_set_layout(f, 301, 100);
  REQUIRE(r.size() == 3);
  CHECK(r[0].x0 == 0);
  CHECK(r[0].x1 == 100);
  CHECK(r[1].x1 == 200);
  CHECK(r[2].x1 == 301);
}

TEST_CASE("a frame set stacks its plots plot_rows per column", "[frame]") {
  FrameSet f;
  f.macro = MacroFrame{};
  f.ve.resize(1);
  f.plots.resize(3);
  f.plot_rows = 2;
  const auto r = frame_set_layout(f, 400, 101);
  REQUIRE(r.size() == 5);  // columns: macro, VE, 2 plots, 1 plot
  CHECK(r[1].x1 == 200);
  CHECK(r[2].x0 == 200);
  CHECK(r[2].y0 == 0);
  CHECK(r[2].y1 == 50);
  CHECK(r[3].x0 == 200);
  CHECK(r[3].y0 == 50);
  CHECK(r[3].y1 == 101);
  CHECK(r[4].x0 == 300);  // a last column with one plot takes the full height
  CHECK(r[4].y0 == 0);
  CHECK(r[4].y1 == 101);
}
