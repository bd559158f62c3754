#include "femxdem/frame/q8.hpp"

#include <cmath>

namespace femxdem::frame {

void q8_shape(double xi, double eta, double n[8]) {
  for (int k = 0; k < 4; ++k) {
    const double a = kQ8Xi[k] * xi, b = kQ8Eta[k] * eta;
    n[k] = 0.25 * (1 + a) * (1 + b) * (a + b - 1);
  }
  n[4] = 0.5 * (1 - xi * xi) * (1 - eta);
  n[5] = 0.5 * (1 + xi) * (1 - eta * eta);
  n[6] = 0.5 * (1 - xi * xi) * (1 + eta);
  n[7] = 0.5 * (1 - xi) * (1 - eta * eta);
}

void q8_shape_derivs(double xi, double eta, double dxi[8], double deta[8]) {
  for (int k = 0; k < 4; ++k) {
    const double xk = kQ8Xi[k], ek = kQ8Eta[k];
    dxi[k] = 0.25 * xk * (1 + ek * eta) * (2 * xk * xi + ek * eta);
    deta[k] = 0.25 * ek * (1 + xk * xi) * (xk * xi + 2 * ek * eta);
  }
  dxi[4] = -xi * (1 - eta);
  deta[4] = -0.5 * (1 - xi * xi);
  dxi[5] = 0.5 * (1 - eta * eta);
  deta[5] = -(1 + xi) * eta;
  dxi[6] = -xi * (1 + eta);
  deta[6] = 0.5 * (1 - xi * xi);
  dxi[7] = -0.5 * (1 - eta * eta);
  deta[7] = -(1 - xi) * eta;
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
    double dxi[8], deta[8];
    q8_shape_derivs(xi, eta, dxi, deta);
    Mat2 j = Mat2::Zero();
    for (int k = 0; k < 8; ++k) {
      j.col(0) += dxi[k] * x[k];
      j.col(1) += deta[k] * x[k];
    }
    const double det = j.determinant();
    if (!(std::fabs(det) > 1e-300)) return false;
    const Vec2 d = j.inverse() * r;
    xi -= d.x();
    eta -= d.y();
    // Far outside the element: stop (not inside, and Newton may wander).
    if (std::fabs(xi) > 4 || std::fabs(eta) > 4) return false;
  }
  return (q8_map(x, xi, eta) - p).norm() <= 1e-9 * scale;
}

}  // namespace femxdem::frame
