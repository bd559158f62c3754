// Shear band detection on synthetic fields with a known band: its elements,
// orientation and width come back (analysis/band.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "femxdem/analysis/band.hpp"

using namespace femxdem;
using namespace femxdem::analysis;

namespace {

// A W × H specimen cut into n × m square cells; the field is 1 + (small
// deterministic ripple) inside a straight band of width w through the centre
// at angle_deg, 0.1 outside.
struct Field {
  std::vector<Vec2> c;
  std::vector<double> v, area;
  Box box;
};
Field band_field(double W, double H, int n, int m, double angle_deg, double w) {
  Field f;
  f.box = {0, 0, W, H};
  const double a = angle_deg * std::numbers::pi / 180;
  const Vec2 normal(-std::sin(a), std::cos(a)), centre(W / 2, H / 2);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 p(W * (i + 0.5) / n, H * (j + 0.5) / m);
      f.c.push_back(p);
      f.area.push_back(W * H / (n * m));
      const bool in = std::fabs((p - centre).dot(normal)) < 0.5 * w;
      f.v.push_back(in ? 1.0 + 0.01 * std::sin(7.0 * i + 3.0 * j) : 0.1);
    }
  return f;
}

}  // namespace

TEST_CASE("band angle and width of a synthetic 45 degree band", "[analysis][band]") {
  const Field f = band_field(1.0, 2.0, 200, 400, 45.0, 0.1);
  const Band b = detect_band(f.c, f.v, f.area, f.box, 1.0);
  REQUIRE(b.elements.size() > 1000);
  CHECK(b.angle_deg == Approx(45.0).margin(0.5));
  // Cells of 0.005 resolve the 0.1 width to a few per cent.
  CHECK(b.width == Approx(0.1).epsilon(0.06));
  // The centre line crosses the 1 × 2 box from (0, 0.5) to (1, 1.5).
  CHECK(b.length == Approx(std::sqrt(2.0)).epsilon(0.01));
  CHECK(b.centre.x() == Approx(0.5).margin(0.01));
  CHECK(b.centre.y() == Approx(1.0).margin(0.01));
}

TEST_CASE("band angle and width of a synthetic 60 and 120 degree band", "[analysis][band]") {
  for (double angle : {60.0, 120.0}) {
    CAPTURE(angle);
    const Field f = band_field(1.0, 2.0, 200, 400, angle, 0.15);
    const Band b = detect_band(f.c, f.v, f.area, f.box, 1.0);
    CHECK(b.angle_deg == Approx(angle).margin(0.5));
    CHECK(b.width == Approx(0.15).epsilon(0.06));
  }
}

TEST_CASE("a homogeneous field has no band; one element gives no angle", "[analysis][band]") {
  Field f = band_field(1.0, 2.0, 4, 8, 45.0, 0.1);
  std::fill(f.v.begin(), f.v.end(), 0.3);
  CHECK(detect_band(f.c, f.v, f.area, f.box).empty());
  f.v[5] = 1.0;
  const Band one = detect_band(f.c, f.v, f.area, f.box);
  REQUIRE(one.elements == std::vector<int>{5});
  CHECK(std::isnan(one.angle_deg));
  CHECK(std::isnan(one.width));
}

TEST_CASE("chord length through a box", "[analysis][band]") {
  const Box box{0, 0, 1, 2};
  CHECK(chord_length(box, {0.5, 1.0}, 0.0) == Approx(1.0));
  CHECK(chord_length(box, {0.5, 1.0}, 90.0) == Approx(2.0));
  CHECK(chord_length(box, {0.5, 1.0}, 45.0) == Approx(std::sqrt(2.0)));
  CHECK(chord_length(box, {5.0, 1.0}, 45.0) == 0.0);
}

TEST_CASE("outline of a set of Q8 elements and polygon area", "[analysis][band]") {
  // 2 × 1 elements sharing the side with mid-side node 12 (nodes on a 5 × 3 grid).
  auto id = [](int i, int j) { return static_cast<std::int32_t>(j * 5 + i); };
  std::vector<std::array<std::int32_t, 8>> els = {
      {id(0, 0), id(2, 0), id(2, 2), id(0, 2), id(1, 0), id(2, 1), id(1, 2), id(0, 1)},
      {id(2, 0), id(4, 0), id(4, 2), id(2, 2), id(3, 0), id(4, 1), id(3, 2), id(2, 1)}};
  CHECK(outline_sides(els, {0}).size() == 4);
  const auto both = outline_sides(els, {0, 1});
  CHECK(both.size() == 6);  // the shared side is inside
  for (const auto& s : both) CHECK(s[1] != id(2, 1));
  std::array<Vec2, 8> x = {Vec2(0, 0), Vec2(2, 0),   Vec2(2, 1), Vec2(0, 1),
                           Vec2(1, 0), Vec2(2, 0.5), Vec2(1, 1), Vec2(0, 0.5)};
  CHECK(q8_polygon_area(x) == Approx(2.0));
}
