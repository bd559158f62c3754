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

// The paper-scale picture of a band reflected at a platen: on a 5 × 10 mesh of
// square cells, one diagonal segment rising to the left from the base to the
// left side (3 cells) and a parallel one from the right side to the top
// (5 cells, two of them side by side). One axis through all 8 points from
// the base to the top (≈ 74°); the main segment's is the band's 135°.
TEST_CASE("a band reflected into two parallel segments: the larger one's angle",
          "[analysis][band]") {
  Field f = band_field(1.0, 2.0, 5, 10, 45.0, 0.0);  // 0.1 everywhere
  // 1-based element numbers as in the cgm2 report: column (e-1) % 5, row (e-1) / 5.
  for (int e : {3, 7, 11}) f.v[static_cast<std::size_t>(e - 1)] = 1.0;
  for (int e : {40, 44, 45, 48, 49}) f.v[static_cast<std::size_t>(e - 1)] = 1.2;
  const Band b = detect_band(f.c, f.v, f.area, f.box, 1.0);
  CHECK(b.elements == std::vector<int>{2, 6, 10, 39, 43, 44, 47, 48});
  CHECK(b.segments == 2);
  REQUIRE(b.segment == std::vector<int>{39, 43, 44, 47, 48});
  // The 5-cell segment: a 45° staircase (40, 44, 48) with (45, 49) beside it.
  CHECK(b.angle_deg == Approx(135.0).margin(1e-6));
  CHECK(b.area == Approx(5 * 0.04));
  // Without nodes (cell box regrown from the centroids) the same parts.
  std::vector<Vec2> gauss;
  std::vector<double> value;
  for (std::size_t e = 0; e < f.c.size(); ++e)
    for (int g = 0; g < 4; ++g) {
      gauss.push_back(f.c[e] + 0.05 * Vec2(g % 2 ? 1 : -1, g / 2 ? 1 : -1));
      value.push_back(f.v[e]);
    }
  const Band m = detect_band_on_mesh({}, {}, gauss, value, 1.0);
  CHECK(m.segments == 2);
  CHECK(m.segment == b.segment);
  CHECK(m.angle_deg == Approx(b.angle_deg).margin(1e-9));
}

TEST_CASE("corner neighbours join, cells two apart do not", "[analysis][band]") {
  Field f = band_field(1.0, 2.0, 5, 10, 45.0, 0.0);
  // A pure diagonal (elements 1, 7, 13, 19: 45°) and element 22 (column 2,
  // row 5), a knight's move from 19 and from 13: two cells apart, not a neighbour.
  for (int e : {1, 7, 13, 19}) f.v[static_cast<std::size_t>(e - 1)] = 1.0;
  f.v[21] = 1.0;
  const Band b = detect_band(f.c, f.v, f.area, f.box, 1.0);
  CHECK(b.segments == 2);
  CHECK(b.segment == std::vector<int>{0, 6, 12, 18});
  CHECK(b.angle_deg == Approx(45.0).margin(1e-9));
  // The chord of the 45° line through the segment's centre in the 1 × 2 box.
  CHECK(b.length == Approx(std::sqrt(2.0)).epsilon(1e-9));
}

TEST_CASE("a homogeneous field has no band, one element gives no angle", "[analysis][band]") {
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
