// Picking a Gauss point in world coordinates.
#include <catch2/catch.hpp>
#include <cmath>

#include "femxdem/frame/pick.hpp"
#include "frame_test_helpers.hpp"

using namespace femxdem;
using namespace femxdem::frame;

TEST_CASE("picking finds the element, then the nearest Gauss point", "[frame]") {
  const auto m = frame_test::structured_mesh(2, 3, 2.0, 3.0);  // unit elements
  struct Case {
    double x, y;
    int element, local;
  };
  auto c = GENERATE(Case{0.2, 0.2, 0, 0}, Case{0.8, 0.3, 0, 1}, Case{1.3, 0.2, 1, 0},
                    Case{1.9, 2.9, 5, 3}, Case{0.4, 1.6, 2, 2});
  CAPTURE(c.x, c.y);
  const PickResult r = pick_gauss_point(m.nodes, m.elements, m.gauss, Vec2(c.x, c.y));
  REQUIRE(r.hit);
  CHECK(r.element == c.element);
  CHECK(r.local_gp == c.local);
  CHECK(r.gauss_point == 4 * c.element + c.local);
  CHECK(r.world.x() == c.x);
  CHECK((r.gp_world - m.gauss[static_cast<std::size_t>(r.gauss_point)]).norm() == 0);
}

TEST_CASE("picking outside the mesh is a miss", "[frame]") {
  const auto m = frame_test::structured_mesh(2, 2, 2.0, 2.0);
  for (Vec2 p : {Vec2(-0.01, 0.5), Vec2(2.01, 1), Vec2(1, 2.5), Vec2(-5, -5)}) {
    CAPTURE(p.x(), p.y());
    const PickResult r = pick_gauss_point(m.nodes, m.elements, m.gauss, p);
    CHECK_FALSE(r.hit);
    CHECK(r.element == -1);
    CHECK(r.gauss_point == -1);
  }
}

TEST_CASE("picking inverts the isoparametric map of a distorted element", "[frame]") {
  // One element with a curved (quadratic) right edge and a sheared top.
  auto m = frame_test::structured_mesh(1, 1, 1.0, 1.0);
  m.nodes[5] += Vec2(0.15, 0.0);   // mid-side of the right edge bulges out
  m.nodes[6] += Vec2(0.2, 0.1);    // top grid row: shift right and up
  m.nodes[7] += Vec2(0.3, 0.2);
  m.nodes[8] += Vec2(0.4, 0.3);
  Q8Nodes x;
  for (int k = 0; k < 8; ++k) x[k] = m.nodes[static_cast<std::size_t>(m.elements[0][k])];
  // Gauss points at their mapped positions.
  m.gauss.clear();
  const double g = 1 / std::sqrt(3.0);
  for (double b : {-g, g})
    for (double a : {-g, g}) m.gauss.push_back(q8_map(x, a, b));
  const double xi0 = 0.7, eta0 = 0.1;  // near the bulging edge
  const Vec2 p = q8_map(x, xi0, eta0);
  const PickResult r = pick_gauss_point(m.nodes, m.elements, m.gauss, p);
  REQUIRE(r.hit);
  CHECK(r.xi == Approx(xi0).margin(1e-9));
  CHECK(r.eta == Approx(eta0).margin(1e-9));
  CHECK(r.local_gp == 3);  // (+g, +g)
  // Just outside the curved edge: the straight chord would contain it, the Q8 does not.
  const Vec2 outside = q8_map(x, 1.02, 0.0);
  CHECK_FALSE(pick_gauss_point(m.nodes, m.elements, m.gauss, outside).hit);
}

TEST_CASE("q8 shape functions interpolate nodes and sum to one", "[frame]") {
  for (int k = 0; k < 8; ++k) {
    double n[8];
    q8_shape(kQ8Xi[k], kQ8Eta[k], n);
    for (int j = 0; j < 8; ++j) CHECK(n[j] == Approx(j == k ? 1.0 : 0.0).margin(1e-15));
  }
  double n[8], s = 0;
  q8_shape(0.3, -0.7, n);
  for (double v : n) s += v;
  CHECK(s == Approx(1.0));
}

TEST_CASE("a node field's read-out is the nearest node's value, never a Gauss index", "[frame]") {
  // 3×3 unit elements: a 7×7 node grid (the 9 cell centres unused), 36 Gauss
  // points; a Gauss index read from the node array would be in range but
  // wrong, and a mesh with fewer nodes than points (cgm2: 181, 200) would
  // read past it.
  const auto m = frame_test::structured_mesh(3, 3, 3.0, 3.0);
  MacroField f;
  f.location = FieldLocation::Node;
  f.values.resize(m.nodes.size());
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    f.values[n] = 1000 * m.nodes[n].x() + m.nodes[n].y();  // tells every node apart
  for (const Vec2& p : {Vec2(0.1, 0.1), Vec2(2.9, 2.9), Vec2(1.45, 0.05), Vec2(2.6, 1.9)}) {
    CAPTURE(p.x(), p.y());
    const PickResult pr = pick_gauss_point(m.nodes, m.elements, m.gauss, p);
    REQUIRE(pr.hit);
    const FieldReadout r = field_readout(f, m.nodes, m.elements, pr);
    REQUIRE(r.ok);
    CHECK(r.location == FieldLocation::Node);
    // The nearest node of all (the picked element holds it).
    std::size_t best = 0;
    double d_best = 1e300;
    for (const auto& e : m.elements)
      for (const std::int32_t n : e) {
        const double d = (m.nodes[static_cast<std::size_t>(n)] - p).squaredNorm();
        if (d < d_best) {
          d_best = d;
          best = static_cast<std::size_t>(n);
        }
      }
    CHECK(r.index == static_cast<std::int32_t>(best));
    CHECK(r.value == f.values[best]);
  }
  // Fewer values than Gauss points (the defect's case): the last element's
  // last point still reads a node, in range.
  MacroField few = f;
  const PickResult last = pick_gauss_point(m.nodes, m.elements, m.gauss, Vec2(2.95, 2.95));
  REQUIRE(last.gauss_point == 35);
  few.values.resize(20);  // node ids >= 20 are missing: no read-out, not garbage
  const FieldReadout r = field_readout(few, m.nodes, m.elements, last);
  if (r.ok)
    CHECK(r.index < 20);
  else
    CHECK(std::isnan(r.value));
}

TEST_CASE("a Gauss field's read-out is the picked point's value", "[frame]") {
  const auto m = frame_test::structured_mesh(2, 2, 2.0, 2.0);
  MacroField f;
  f.location = FieldLocation::Gauss;
  for (std::size_t g = 0; g < m.gauss.size(); ++g) f.values.push_back(static_cast<double>(g) + 0.5);
  const PickResult pr = pick_gauss_point(m.nodes, m.elements, m.gauss, Vec2(1.8, 1.8));
  const FieldReadout r = field_readout(f, m.nodes, m.elements, pr);
  REQUIRE(r.ok);
  CHECK(r.index == pr.gauss_point);
  CHECK(r.value == f.values[static_cast<std::size_t>(pr.gauss_point)]);
  CHECK_FALSE(field_readout(f, m.nodes, m.elements, PickResult{}).ok);
}
