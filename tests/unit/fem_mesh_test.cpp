// Mesh numbering, node sets, Q8 shape functions and quadrature.
#include <catch2/catch.hpp>

#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/mesh.hpp"
#include "femxdem/fem/q8.hpp"

using namespace femxdem;
using namespace femxdem::fem;

TEST_CASE("the paper's 5 x 10 Q8 mesh: counts, numbering and node sets", "[fem]") {
  const Mesh m = make_structured_mesh(1.0, 2.0, 5, 10);
  CHECK(m.element_count() == 50);
  CHECK(m.node_count() == 11 * 11 + 10 * 6);
  CHECK(m.gauss_count() == 200);
  // Element index 0 (id 1) is bottom-left, index 49 (id 50) top-right.
  CHECK(m.x0[m.elements[0][0]].isApprox(Vec2(0, 0)));
  CHECK((m.x0[m.elements[49][2]] - Vec2(1, 2)).norm() < 1e-15);
  // Row-by-row element numbering: element (i, j) = j·nx + i.
  CHECK(m.x0[m.elements[mesh_element_index(m, 3, 7)][0]].isApprox(Vec2(0.6, 1.4)));
  CHECK(m.base.size() == 11);
  CHECK(m.top.size() == 11);
  CHECK(m.left.size() == 21);
  CHECK(m.right.size() == 21);
  for (int n : m.base) CHECK(m.x0[n].y() == 0.0);
  for (int n : m.top) CHECK(m.x0[n].y() == 2.0);
  for (int n : m.left) CHECK(m.x0[n].x() == 0.0);
  for (int n : m.right) CHECK(m.x0[n].x() == 1.0);
  CHECK(m.x0[mesh_base_anchor(m)].isApprox(Vec2(0.5, 0.0)));
  // Midside nodes sit at the middle of their edge; the area is W·H.
  const int edges[4][3] = {{0, 4, 1}, {1, 5, 2}, {2, 6, 3}, {3, 7, 0}};
  for (const Element& el : m.elements)
    for (const auto& e : edges) CHECK((m.x0[el[e[1]]] - 0.5 * (m.x0[el[e[0]]] + m.x0[el[e[2]]])).norm() < 1e-15);
  CHECK(mesh_area(m, m.x0) == Approx(2.0).epsilon(1e-14));
  // Pressure edges run counter-clockwise: left downwards, right upwards.
  for (const Edge3& e : m.left_edges) CHECK(m.x0[e[0]].y() > m.x0[e[2]].y());
  for (const Edge3& e : m.right_edges) CHECK(m.x0[e[0]].y() < m.x0[e[2]].y());
}

TEST_CASE("mesh input out of range names the parameter", "[fem]") {
  CHECK_THROWS_WITH(make_structured_mesh(1.0, 2.0, 0, 10), Catch::Contains("nx"));
  CHECK_THROWS_WITH(make_structured_mesh(-1.0, 2.0, 5, 10), Catch::Contains("width"));
  CHECK_THROWS_AS(make_structured_mesh(1.0, 2.0, 5, 1001), InputError);
}

TEST_CASE("Q8 shape functions: Kronecker property, partition of unity, exact derivatives", "[fem]") {
  for (int a = 0; a < 8; ++a) {
    const ShapeValues N = q8_shape(kQ8Nodes[a].x(), kQ8Nodes[a].y());
    for (int b = 0; b < 8; ++b) CHECK(N(b) == Approx(a == b ? 1.0 : 0.0).margin(1e-15));
  }
  const double xi = 0.3, eta = -0.7, h = 1e-6;
  CHECK(q8_shape(xi, eta).sum() == Approx(1.0).epsilon(1e-15));
  const ShapeGrads d = q8_shape_grads(xi, eta);
  CHECK(std::abs(d.col(0).sum()) < 1e-14);
  CHECK(std::abs(d.col(1).sum()) < 1e-14);
  const ShapeValues dxi = (q8_shape(xi + h, eta) - q8_shape(xi - h, eta)) / (2 * h);
  const ShapeValues deta = (q8_shape(xi, eta + h) - q8_shape(xi, eta - h)) / (2 * h);
  CHECK((dxi - d.col(0)).norm() < 1e-9);
  CHECK((deta - d.col(1)).norm() < 1e-9);
}

TEST_CASE("2x2 Gauss integrates bicubics exactly, 3x3 biquintics", "[fem]") {
  double i2 = 0, i3 = 0;
  for (const GaussPoint& g : kGauss2x2) i2 += g.weight * std::pow(g.xi, 2) * std::pow(g.eta, 2) * (1 + g.xi * g.eta);
  for (const GaussPoint& g : kGauss3x3) i3 += g.weight * std::pow(g.xi, 4) * std::pow(g.eta, 4);
  CHECK(i2 == Approx(4.0 / 9.0).epsilon(1e-14));  // ∫∫ξ²η² = 4/9, ξ³η³ integrates to 0
  CHECK(i3 == Approx(4.0 / 25.0).epsilon(1e-14));
}
