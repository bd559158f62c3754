#include "femxdem/frame/q8.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "femxdem/fem/q8.hpp"

// The element is the solver's (fem/q8.hpp): the explorer draws and picks
// with the very shape functions the stresses were computed with, and one
// formula is kept, not two that could drift apart. frame's node order and
// kQ8Xi/kQ8Eta are fem::kQ8Nodes' (tests/unit/frame_pick_test.cpp checks
// N_k(node j) = δ_kj through this interface).
namespace femxdem::frame {

void q8_shape(double xi, double eta, double n[8]) {
  const fem::ShapeValues v = fem::q8_shape(xi, eta);
  for (int k = 0; k < 8; ++k) n[k] = v(k);
}

Vec2 q8_map(const Q8Nodes& x, double xi, double eta) {
  double n[8];
  q8_shape(xi, eta, n);
  Vec2 p = Vec2::Zero();
  for (int k = 0; k < 8; ++k) p += n[k] * x[k];
  return p;
}

bool q8_inverse(const Q8Nodes& x, const Vec2& p, double& xi, double& eta) {
  xi = 0;
  eta = 0;
  double scale = 0;
  for (int k = 1; k < 8; ++k) scale = std::max(scale, (x[k] - x[0]).norm());
  if (!(scale > 0)) return false;
  for (int it = 0; it < 30; ++it) {
    const Vec2 r = q8_map(x, xi, eta) - p;
    if (r.norm() <= 1e-12 * scale) return true;
    const fem::ShapeGrads d = fem::q8_shape_grads(xi, eta);  // row k: ∂N_k/∂ξ, ∂N_k/∂η
    Mat2 j = Mat2::Zero();
    for (int k = 0; k < 8; ++k) {
      j.col(0) += d(k, 0) * x[k];
      j.col(1) += d(k, 1) * x[k];
    }
    const double det = j.determinant();
    if (!(std::fabs(det) > 1e-300)) return false;
    const Vec2 dx = j.inverse() * r;
    xi -= dx.x();
    eta -= dx.y();
    // Far outside the element: stop (not inside, and Newton may wander).
    if (std::fabs(xi) > 4 || std::fabs(eta) > 4) return false;
  }
  return (q8_map(x, xi, eta) - p).norm() <= 1e-9 * scale;
}

}  // namespace femxdem::frame
