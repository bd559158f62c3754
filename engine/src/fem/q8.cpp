#include "femxdem/fem/q8.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "femxdem/error.hpp"

namespace femxdem::fem {

const std::array<Vec2, 8> kQ8Nodes = {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1),
                                      Vec2(0, -1),  Vec2(1, 0),  Vec2(0, 1), Vec2(-1, 0)};

namespace {
const double kG2 = 1.0 / std::sqrt(3.0);
const double kG3 = std::sqrt(0.6);
}  // namespace

const std::array<GaussPoint, 4> kGauss2x2 = {GaussPoint{-kG2, -kG2, 1.0},
                                             GaussPoint{kG2, -kG2, 1.0}, GaussPoint{-kG2, kG2, 1.0},
                                             GaussPoint{kG2, kG2, 1.0}};

namespace {
std::array<GaussPoint, 9> make_gauss3x3() {
  const double s[3] = {-kG3, 0.0, kG3};
  const double w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  std::array<GaussPoint, 9> g{};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) g[3 * j + i] = GaussPoint{s[i], s[j], w[i] * w[j]};
  return g;
}
}  // namespace

const std::array<GaussPoint, 9> kGauss3x3 = make_gauss3x3();

const std::array<std::array<double, 2>, 3> kGaussLine3 = {std::array<double, 2>{-kG3, 5.0 / 9.0},
                                                          std::array<double, 2>{0.0, 8.0 / 9.0},
                                                          std::array<double, 2>{kG3, 5.0 / 9.0}};

ShapeValues q8_shape(double xi, double eta) {
  ShapeValues N;
  for (int a = 0; a < 8; ++a) {
    const double xa = kQ8Nodes[a].x(), ya = kQ8Nodes[a].y();
    if (a < 4) {
      N(a) = 0.25 * (1 + xi * xa) * (1 + eta * ya) * (xi * xa + eta * ya - 1);
    } else if (xa == 0) {
      N(a) = 0.5 * (1 - xi * xi) * (1 + eta * ya);
    } else {
      N(a) = 0.5 * (1 + xi * xa) * (1 - eta * eta);
    }
  }
  return N;
}

ShapeGrads q8_shape_grads(double xi, double eta) {
  ShapeGrads d;
  for (int a = 0; a < 8; ++a) {
    const double xa = kQ8Nodes[a].x(), ya = kQ8Nodes[a].y();
    if (a < 4) {
      d(a, 0) = 0.25 * xa * (1 + eta * ya) * (2 * xi * xa + eta * ya);
      d(a, 1) = 0.25 * ya * (1 + xi * xa) * (xi * xa + 2 * eta * ya);
    } else if (xa == 0) {
      d(a, 0) = -xi * (1 + eta * ya);
      d(a, 1) = 0.5 * ya * (1 - xi * xi);
    } else {
      d(a, 0) = 0.5 * xa * (1 - eta * eta);
      d(a, 1) = -eta * (1 + xi * xa);
    }
  }
  return d;
}

PointGeometry q8_geometry(const NodeCoords& xe, double xi, double eta) {
  PointGeometry g;
  g.N = q8_shape(xi, eta);
  const ShapeGrads dNdxi = q8_shape_grads(xi, eta);
  const Mat2 J = xe.transpose() * dNdxi;  // J_ij = ∂x_i/∂ξ_j
  g.detJ = J.determinant();
  if (!(g.detJ > 0)) {
    std::ostringstream msg;
    msg << "Q8 element with det J = " << g.detJ << " <= 0 at (xi, eta) = (" << xi << ", " << eta
        << "): the element is inverted or degenerate";
    throw SimulationError(msg.str());
  }
  g.dNdx = dNdxi * J.inverse();
  g.x = xe.transpose() * g.N;
  return g;
}

std::array<double, 3> edge3_shape(double s) {
  return {0.5 * s * (s - 1), 1 - s * s, 0.5 * s * (s + 1)};
}

std::array<double, 3> edge3_shape_grads(double s) {
  return {s - 0.5, -2 * s, s + 0.5};
}

}  // namespace femxdem::fem
