// Plot legend placement: out of the way of the data, inside the axes.
#include <catch2/catch.hpp>

#include "femxdem/frame/plot_legend.hpp"

using namespace femxdem::frame;

namespace {
// Pixel points of all series, counted independently of the layout code.
int points_in(const PlotFrame& f, const PlotLayout& l, const Rect& b) {
  int n = 0;
  for (const auto& se : f.series)
    for (std::size_t k = 0; k < se.x.size(); ++k) {
      const V2 q = l.xf.to_pixel(se.x[k], se.y[k]);
      n += q.x >= b.x0 && q.x <= b.x1 && q.y >= b.y0 && q.y <= b.y1;
    }
  return n;
}
bool inside(const Rect& inner, const Rect& outer) {
  return inner.x0 >= outer.x0 && inner.x1 <= outer.x1 && inner.y0 >= outer.y0 &&
         inner.y1 <= outer.y1;
}
}  // namespace

TEST_CASE("a legend avoids the corner the data fill", "[frame]") {
  // A dense cloud of markers over the top-right quarter of [0,1]² and a
  // single point at the bottom left: the legend must go top left or bottom
  // right, hiding no data point.
  PlotSeries cloud;
  cloud.label = "data in the top right";
  cloud.line = false;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      cloud.x.push_back(0.5 + 0.025 * i);
      cloud.y.push_back(0.5 + 0.025 * j);
    }
  PlotSeries dot;
  dot.label = "a point";
  dot.line = false;
  dot.x = {0.02};
  dot.y = {0.02};
  auto f = make_plot("t", "x", "y", {cloud, dot});
  f.xmin = f.ymin = 0;
  f.xmax = f.ymax = 1;
  const auto l = plot_layout(f, 400, 300);
  const auto lg = legend_layout(f, l, {120, 50}, 15);
  REQUIRE(lg.entries.size() == 2);
  CHECK(lg.corner != 1);  // not top right
  CHECK(points_in(f, l, lg.box) == 0);
  CHECK(lg.hidden == 0);
  CHECK(inside(lg.box, l.axes));
  // The data fill the top right indeed: a box of the legend's size there hides many.
  const Rect tr{l.axes.x1 - lg.box.width(), l.axes.y0, l.axes.x1, l.axes.y0 + lg.box.height()};
  CHECK(points_in(f, l, tr) > 10);
}

TEST_CASE("an 8-entry legend in a short plot goes into columns inside the axes", "[frame]") {
  std::vector<PlotSeries> s;
  for (int k = 0; k < 8; ++k) {
    PlotSeries se;
    se.label = "series " + std::to_string(k);
    se.x = {0, 1};
    se.y = {0.1 * k, 0.1 * k};
    s.push_back(se);
  }
  const auto f = make_plot("eight", "x", "y", s);
  const auto l = plot_layout(f, 360, 160);  // axes about 100 px high: 8 rows of 15 px do not fit
  REQUIRE(8 * 15.0f > l.axes.height());
  const auto lg = legend_layout(f, l, std::vector<float>(8, 60.0f), 15);
  REQUIRE(lg.entries.size() == 8);
  CHECK(lg.columns >= 2);
  CHECK(lg.columns * lg.rows >= 8);
  CHECK(inside(lg.box, l.axes));
  for (const auto& e : lg.entries) {
    CHECK(e.x >= lg.box.x0);
    CHECK(e.x + e.width <= lg.box.x1 + 0.01f);
    CHECK(e.y >= lg.box.y0);
    CHECK(e.y + 15 <= lg.box.y1 + 0.01f);
  }
  // Each series once.
  std::vector<int> seen(8, 0);
  for (const auto& e : lg.entries) ++seen[e.series];
  for (int k = 0; k < 8; ++k) CHECK(seen[static_cast<std::size_t>(k)] == 1);
}

TEST_CASE("labels wider than the axes are given a share of them, not more", "[frame]") {
  std::vector<PlotSeries> s(3);
  for (std::size_t k = 0; k < 3; ++k) {
    s[k].label = "a very long label";
    s[k].x = {0, 1};
    s[k].y = {0, 1};
  }
  const auto f = make_plot("", "x", "y", s);
  const auto l = plot_layout(f, 200, 300);
  const auto lg = legend_layout(f, l, std::vector<float>(3, 1000.0f), 15);
  CHECK(inside(lg.box, l.axes));
  for (const auto& e : lg.entries) CHECK(e.x + e.width <= lg.box.x1 + 0.01f);
}
