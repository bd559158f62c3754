#include "femxdem/fem/kinematics.hpp"

#include <Eigen/Dense>

namespace femxdem::fem {

PointGeometrySet point_geometry(const Mesh& mesh, const std::vector<Vec2>& x) {
  PointGeometrySet g;
  const int n = mesh.gauss_count();
  g.dNdX.resize(n);
  g.dV.resize(n);
  g.x.resize(n);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const NodeCoords xe = element_coordinates(x, mesh.elements[e]);
    for (int q = 0; q < 4; ++q) {
      const GaussPoint& gp = kGauss2x2[q];
      const PointGeometry pg = q8_geometry(xe, gp.xi, gp.eta);
      g.dNdX[4 * e + q] = pg.dNdx;
      g.dV[4 * e + q] = gp.weight * pg.detJ;
      g.x[4 * e + q] = pg.x;
    }
  }
  return g;
}

Eigen::Matrix<double, 8, 2> element_values(const Eigen::VectorXd& u, const Element& el) {
  Eigen::Matrix<double, 8, 2> ue;
  for (int a = 0; a < 8; ++a) {
    ue(a, 0) = u(2 * el[a]);
    ue(a, 1) = u(2 * el[a] + 1);
  }
  return ue;
}

void displacement_gradients(const Mesh& mesh, const PointGeometrySet& g, const Eigen::VectorXd& du,
                            std::vector<Mat2>& dF) {
  dF.resize(mesh.gauss_count());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Eigen::Matrix<double, 8, 2> ue = element_values(du, mesh.elements[e]);
    for (int q = 0; q < 4; ++q) dF[4 * e + q] = ue.transpose() * g.dNdX[4 * e + q];
  }
}

Mat2 first_piola(const Mat2& F, const Mat2& sigma) {
  return F.determinant() * sigma * F.inverse().transpose();
}

Tangent4 first_piola_tangent(const Mat2& F, const Mat2& sigma, const Tangent4& C) {
  const double J = F.determinant();
  const Mat2 Fi = F.inverse();
  const Mat2 sFiT = sigma * Fi.transpose();  // (σ F⁻ᵀ)_ij = σ_im F⁻¹_jm
  Tangent4 A;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) {
          double v = Fi(l, k) * sFiT(i, j) - sFiT(i, l) * Fi(j, k);
          for (int m = 0; m < 2; ++m) v += C(pair_index(i, m), pair_index(k, l)) * Fi(j, m);
          A(pair_index(i, j), pair_index(k, l)) = J * v;
        }
  return A;
}

}  // namespace femxdem::fem
