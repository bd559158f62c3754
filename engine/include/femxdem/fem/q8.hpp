#pragma once
// The 8-node serendipity quadrilateral: shape functions, their derivatives,
// the 2×2 Gauss rule used for all element integrals, and the 3-node edge used
// for boundary loads. Plane strain, unit thickness: a "volume" is an area
// times 1 m.
#include <array>

#include "femxdem/linalg.hpp"

namespace femxdem::fem {

using ShapeValues = Eigen::Matrix<double, 8, 1>;  // N_a
using ShapeGrads = Eigen::Matrix<double, 8, 2>;   // ∂N_a/∂(ξ, η) or ∂N_a/∂(x, y)
using NodeCoords = Eigen::Matrix<double, 8, 2>;   // row a = (x_a, y_a)

// Parent coordinates of the 8 nodes, in the local order of mesh.hpp.
extern const std::array<Vec2, 8> kQ8Nodes;

ShapeValues q8_shape(double xi, double eta);
ShapeGrads q8_shape_grads(double xi, double eta);

struct GaussPoint {
  double xi, eta, weight;
};

// 2×2 Gauss–Legendre points ±1/√3, weight 1, ordered row by row like the
// elements: g = 0 (−,−), 1 (+,−), 2 (−,+), 3 (+,+). Files number them g + 1.
extern const std::array<GaussPoint, 4> kGauss2x2;

// 3×3 Gauss–Legendre rule (exact to degree 5 per direction), for loads and
// error norms where the 2×2 rule of the stiffness is not enough.
extern const std::array<GaussPoint, 9> kGauss3x3;

// The isoparametric map at one parent point of an element with nodes xe.
struct PointGeometry {
  ShapeValues N;    // shape functions
  ShapeGrads dNdx;  // ∂N_a/∂x_j
  double detJ;      // det ∂x/∂ξ (area ratio)
  Vec2 x;           // position
};

// Throws SimulationError if det J ≤ 0 (an inverted or degenerate element).
PointGeometry q8_geometry(const NodeCoords& xe, double xi, double eta);

// 3-node edge (ends at s = ∓1, midside at s = 0), shape functions along s, and
// the 3-point Gauss rule on [−1, 1] (exact for the cubic integrands of the
// follower pressure).
std::array<double, 3> edge3_shape(double s);
std::array<double, 3> edge3_shape_grads(double s);
extern const std::array<std::array<double, 2>, 3> kGaussLine3;  // {s, weight}

}  // namespace femxdem::fem
