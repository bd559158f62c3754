// Frame data of the analysis figures: rose outlines at the bin counts, equal
// aspect of polar plots, principal-stress crosses along the principal axes.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "femxdem/frame/analysis_views.hpp"

using namespace femxdem;
using namespace femxdem::frame;

TEST_CASE("rose of a histogram: each bin's arc at its count", "[frame][analysis]") {
  std::array<double, 36> bins{};
  for (std::size_t k = 0; k < 36; ++k) bins[k] = static_cast<double>(k % 4 + 1);
  const PlotSeries s = rose_series(bins, "h", colors::ink);
  REQUIRE(s.x.size() == 36 * 5);
  CHECK(s.closed);
  for (std::size_t k = 0; k < 36; ++k)
    for (std::size_t t = 0; t < 5; ++t) {
      const std::size_t i = 5 * k + t;
      CHECK(std::hypot(s.x[i], s.y[i]) == Approx(bins[k]));
      const double deg = std::atan2(s.y[i], s.x[i]) * 180 / std::numbers::pi;
      const double expected = 10.0 * k + 2.5 * t;
      CHECK(std::remainder(deg - expected, 360.0) == Approx(0).margin(1e-9));
    }
}

TEST_CASE("polar plot: symmetric square range and equal scales", "[frame][analysis]") {
  std::array<double, 36> bins{};
  bins[0] = 10;
  bins[9] = 3;
  const PlotFrame p = polar_plot("t", {rose_series(bins, "h", colors::ink)});
  CHECK(p.equal_aspect);
  CHECK(p.xmin == -p.xmax);
  CHECK(p.ymin == -p.ymax);
  CHECK(p.xmax >= 10);
  const PlotLayout l = plot_layout(p, 500, 300);
  CHECK(l.xf.sx == Approx(-l.xf.sy));  // one unit as long in x as in y
  CHECK(l.axes.x0 >= 0);
  CHECK(l.axes.x1 <= 500);
}

TEST_CASE("principal stress crosses lie along the principal axes", "[frame][analysis]") {
  // Major compression 3 along 30°, minor 1 across (tension positive input).
  const double a = 30 * std::numbers::pi / 180;
  Mat2 r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  Mat2 d = Mat2::Zero();
  d(0, 0) = -3;
  d(1, 1) = -1;
  const std::vector<LineStrip> c = stress_crosses({Vec2(1, 2)}, {r * d * r.transpose()}, 0.6);
  REQUIRE(c.size() == 2);
  const V2 m0 = c[0].points[0], m1 = c[0].points[1];
  CHECK(std::hypot(m1.x - m0.x, m1.y - m0.y) == Approx(0.6).epsilon(1e-6));
  CHECK(std::atan2(m1.y - m0.y, m1.x - m0.x) * 180 / std::numbers::pi == Approx(30).margin(1e-4));
  CHECK(0.5f * (m0.x + m1.x) == Approx(1.0));
  const V2 n0 = c[1].points[0], n1 = c[1].points[1];
  CHECK(std::hypot(n1.x - n0.x, n1.y - n0.y) == Approx(0.2).epsilon(1e-6));  // 1/3 of the major
  CHECK((m1.x - m0.x) * (n1.x - n0.x) + (m1.y - m0.y) * (n1.y - n0.y) == Approx(0).margin(1e-6));
}
