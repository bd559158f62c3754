// Macro-view frame data: triangles, values, edges, Gauss markers, arrows.
#include <catch2/catch.hpp>

#include "femxdem/error.hpp"
#include "femxdem/frame/macro.hpp"
#include "frame_test_helpers.hpp"

using namespace femxdem;
using namespace femxdem::frame;

namespace {
MacroInput one_element_input() {
  const auto m = frame_test::structured_mesh(1, 1, 2.0, 2.0);
  MacroInput in;
  in.nodes = m.nodes;
  in.elements = m.elements;
  in.gauss_points = m.gauss;
  return in;
}
}  // namespace

TEST_CASE("a Q8 element becomes 8 triangles through its mid-side nodes", "[frame]") {
  MacroInput in = one_element_input();
  in.field.name = std::string("position x");
  for (const auto& p : in.nodes) in.field.values.push_back(p.x());
  const MacroFrame f = build_macro_frame(in);
  REQUIRE(f.field.triangles() == 8);
  REQUIRE(f.field.value.size() == 24);
  // A nodal field linear in x is reproduced at every vertex, the centre included.
  for (std::size_t k = 0; k < f.field.pos.size(); ++k) {
    CAPTURE(k);
    CHECK(f.field.value[k] == Approx(f.field.pos[k].x).margin(1e-6));
  }
  // First fan triangle: centre, corner 0, mid-side 4.
  CHECK(f.field.pos[0].x == Approx(1));
  CHECK(f.field.pos[0].y == Approx(1));
  CHECK(f.field.pos[1].x == Approx(0));
  CHECK(f.field.pos[2].x == Approx(1));
  CHECK(f.field.pos[2].y == Approx(0));
  // Edges: one closed strip through the 8 nodes, corner / mid-side alternating.
  REQUIRE(f.edges.size() == 1);
  CHECK(f.edges[0].closed);
  REQUIRE(f.edges[0].points.size() == 8);
  CHECK(f.edges[0].points[1].x == Approx(1));
  CHECK(f.edges[0].points[1].y == Approx(0));
  // Colour bar spans the data.
  CHECK(f.colorbar.lo == Approx(0));
  CHECK(f.colorbar.hi == Approx(2));
  CHECK(f.colorbar.label == "position x");
  REQUIRE_FALSE(f.colorbar.ticks.empty());
  CHECK(f.colorbar.ticks.front().value == Approx(0));
  CHECK(f.colorbar.ticks.back().value == Approx(2));
  CHECK(f.bounds.xmin == 0);
  CHECK(f.bounds.xmax == 2);
}

TEST_CASE("Gauss-point values colour the quadrant nearest to each point", "[frame]") {
  MacroInput in = one_element_input();
  // Scramble the Gauss-point order: the builder must go by position.
  std::swap(in.gauss_points[0], in.gauss_points[3]);
  in.field.location = FieldLocation::Gauss;
  in.field.values = {10, 20, 30, 40};
  const MacroFrame f = build_macro_frame(in);
  // Gauss point 0 now sits at (+,+): the quadrant of corner 2 (triangles 3 and 4).
  for (int t : {3, 4})
    for (int j = 0; j < 3; ++j) CHECK(f.field.value[3 * t + j] == 10.f);
  // Gauss point 3 sits at (−,−): corner 0, triangles 7 and 0.
  for (int t : {7, 0})
    for (int j = 0; j < 3; ++j) CHECK(f.field.value[3 * t + j] == 40.f);
  // Gauss point 1 at (+,−): corner 1, triangles 1 and 2.
  for (int t : {1, 2}) CHECK(f.field.value[3 * t] == 20.f);
}

TEST_CASE("Gauss markers: the selected one is last, larger and magenta", "[frame]") {
  MacroInput in = one_element_input();
  in.selected_gp = 2;
  const MacroFrame f = build_macro_frame(in);
  REQUIRE(f.gauss.size() == 4);
  CHECK(f.gauss.back().color == colors::gauss_selected);
  CHECK(f.gauss.back().pos.x == Approx(in.gauss_points[2].x()));
  CHECK(f.gauss.back().size_px > f.gauss.front().size_px);
  for (int k = 0; k < 3; ++k) CHECK(f.gauss[k].color == colors::gauss_point);
}

TEST_CASE("biaxial arrows point inwards on the sides and down on top", "[frame]") {
  MacroInput in = one_element_input();
  in.arrows = biaxial_arrows(in.nodes, 3);
  const MacroFrame f = build_macro_frame(in);
  REQUIRE(f.arrows.size() == 3 * 2 + 1);
  int left = 0, right = 0, top = 0;
  for (const auto& a : f.arrows) {
    if (a.tip.x > a.tail.x) {
      ++left;
      CHECK(a.tip.x < 0);
    }
    if (a.tip.x < a.tail.x) {
      ++right;
      CHECK(a.tip.x > 2);
    }
    if (a.tip.y < a.tail.y) {
      ++top;
      CHECK(a.tip.y > 2);
    }
  }
  CHECK(left == 3);
  CHECK(right == 3);
  CHECK(top == 1);
  CHECK(f.bounds.xmin < 0);  // arrows are inside the shown box
  CHECK(f.bounds.ymax > 2);
}

TEST_CASE("macro frame rejects inconsistent input with a clear message", "[frame]") {
  MacroInput in = one_element_input();
  in.elements[0][5] = 99;
  CHECK_THROWS_AS(build_macro_frame(in), InputError);
  in = one_element_input();
  in.field.values = {1, 2, 3};
  CHECK_THROWS_WITH(build_macro_frame(in), Catch::Contains("one per node"));
}

TEST_CASE("macro layout maps the mesh inside the mesh area, y up", "[frame]") {
  MacroInput in = one_element_input();
  const MacroFrame f = build_macro_frame(in);
  const MacroLayout l = macro_layout(f, 300, 400);
  const V2 a = l.xf.to_pixel(0, 0), b = l.xf.to_pixel(2, 2);
  CHECK(a.y > b.y);
  CHECK(a.x >= l.mesh.x0 - 1e-3f);
  CHECK(b.x <= l.mesh.x1 + 1e-3f);
  CHECK(l.colorbar.x0 >= l.mesh.x1);
  double x, y;
  l.xf.to_world(b.x, b.y, x, y);
  CHECK(x == Approx(2));
  CHECK(y == Approx(2));
}

TEST_CASE("a fixed colour range keeps the colour bar of a changing field", "[frame]") {
  // What the explorer's "lock range" relies on: two steps with different
  // data ranges give the same colour bar once the range is fixed.
  MacroInput a = one_element_input(), b = one_element_input();
  for (const auto& p : a.nodes) a.field.values.push_back(p.x());
  for (const auto& p : b.nodes) b.field.values.push_back(5.0 * p.x() + 3.0);
  const auto free_a = build_macro_frame(a).colorbar, free_b = build_macro_frame(b).colorbar;
  REQUIRE(free_a.hi != free_b.hi);  // unlocked, the bar follows the data
  for (auto* in : {&a, &b}) in->field.fixed_range = true, in->field.lo = 0.5, in->field.hi = 1.5;
  const auto ca = build_macro_frame(a).colorbar, cb = build_macro_frame(b).colorbar;
  CHECK(ca.lo == 0.5);
  CHECK(ca.hi == 1.5);
  REQUIRE(ca.ticks.size() == cb.ticks.size());
  for (std::size_t k = 0; k < ca.ticks.size(); ++k) CHECK(ca.ticks[k].label == cb.ticks[k].label);
  CHECK(cb.value_lo() == 0.5);
  CHECK(cb.value_hi() == 1.5);
}

TEST_CASE("a log colour scale maps decades evenly and labels them with values", "[frame]") {
  MacroInput in = one_element_input();
  in.field.name = "out-of-balance";
  in.field.values.assign(in.nodes.size(), 10.0);  // the geometric mid of 1 … 100
  in.field.fixed_range = true;
  in.field.lo = 1;
  in.field.hi = 100;
  in.field.log_scale = true;
  const MacroFrame f = build_macro_frame(in);
  CHECK(f.colorbar.log);
  CHECK(f.colorbar.lo == Approx(0.0));
  CHECK(f.colorbar.hi == Approx(2.0));
  for (float v : f.field.value) CHECK(v == Approx(0.5f * (f.colorbar.lo + f.colorbar.hi)));
  std::vector<std::string> labels;
  for (const auto& t : f.colorbar.ticks) labels.push_back(t.label);
  CHECK(labels == std::vector<std::string>{"1", "10", "100"});
  CHECK(f.colorbar.value_hi() == Approx(100.0));
  // A range reaching zero has no logarithm: a clear error, not NaN colours.
  in.field.lo = 0;
  CHECK_THROWS_AS(build_macro_frame(in), InputError);
}

TEST_CASE("the compared point is marked apart from the selected one", "[frame]") {
  MacroInput in = one_element_input();
  in.selected_gp = 0;
  in.compared_gp = 2;
  const MacroFrame f = build_macro_frame(in);
  REQUIRE(f.gauss.size() == in.gauss_points.size());  // each point once
  int compared = 0, selected = 0;
  for (const auto& g : f.gauss) {
    const bool at2 = g.pos.x == static_cast<float>(in.gauss_points[2].x()) &&
                     g.pos.y == static_cast<float>(in.gauss_points[2].y());
    if (g.color == colors::gauss_compared) {
      ++compared;
      CHECK(at2);
    }
    if (g.color == colors::gauss_selected) {
      ++selected;
      CHECK(g.shape == MarkerShape::Diamond);
    }
  }
  CHECK(compared == 1);
  CHECK(selected == 1);
  CHECK(!(colors::gauss_compared == colors::gauss_selected));
  CHECK(f.gauss.back().color == colors::gauss_selected);  // drawn last, on top
  // Compared = selected: one marker, the selected one.
  in.compared_gp = 0;
  int marked = 0;
  for (const auto& g : build_macro_frame(in).gauss) marked += g.color == colors::gauss_compared;
  CHECK(marked == 0);
}
