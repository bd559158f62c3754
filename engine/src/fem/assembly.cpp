#include "femxdem/fem/assembly.hpp"

namespace femxdem::fem {

namespace {

using ElementVector = Eigen::Matrix<double, 16, 1>;
using ElementMatrix = Eigen::Matrix<double, 16, 16>;

// Scatter-add of element vectors in element order (serial: fixed sum order).
void scatter(const Mesh& mesh, const std::vector<ElementVector>& fe, Eigen::VectorXd& f) {
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 2; ++i) f(2 * mesh.elements[e][a] + i) += fe[e](2 * a + i);
}

std::vector<Vec2> displaced(const std::vector<Vec2>& xn, const Eigen::VectorXd& du) {
  std::vector<Vec2> x(xn.size());
  for (std::size_t n = 0; n < xn.size(); ++n) x[n] = xn[n] + Vec2(du(2 * n), du(2 * n + 1));
  return x;
}

// Tangent vector dx/ds of a 3-node edge at s.
Vec2 edge_tangent(const std::vector<Vec2>& x, const Edge3& edge, double s) {
  const auto dN = edge3_shape_grads(s);
  return dN[0] * x[edge[0]] + dN[1] * x[edge[1]] + dN[2] * x[edge[2]];
}

}  // namespace

Eigen::VectorXd internal_force(const Problem& pb, const PointGeometrySet& gn, std::span<const Mat2> dF,
                               std::span<const Mat2> sigma) {
  const Mesh& mesh = pb.mesh;
  std::vector<ElementVector> fe(mesh.element_count());
  const int ne = mesh.element_count();
#pragma omp parallel for schedule(static) if (ne >= 64)  // small meshes: threads cost more than they save
  for (int e = 0; e < ne; ++e) {
    fe[e].setZero();
    for (int q = 0; q < 4; ++q) {
      const int p = 4 * e + q;
      const Mat2 P = first_piola(Mat2::Identity() + dF[p], sigma[p]);
      const Eigen::Matrix<double, 8, 2> g = gn.dNdX[p] * P.transpose();  // g(a, i) = Σ_j P_ij ∂N_a/∂X_j
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 2; ++i) fe[e](2 * a + i) += gn.dV[p] * g(a, i);
    }
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(mesh.dof_count());
  scatter(mesh, fe, f);
  return f;
}

Eigen::VectorXd external_force(const Problem& pb, const std::vector<Vec2>& xn, const Eigen::VectorXd& du) {
  const Mesh& mesh = pb.mesh;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(mesh.dof_count());
  if (pb.pressure != 0 && !pb.pressure_edges.empty()) {
    const std::vector<Vec2> x = displaced(xn, du);
    for (const Edge3& edge : pb.pressure_edges) {
      for (const auto& [s, w] : kGaussLine3) {
        const Vec2 t = edge_tangent(x, edge, s);
        const Vec2 nds(t.y(), -t.x());  // outward normal times ds/dξ
        const auto N = edge3_shape(s);
        for (int a = 0; a < 3; ++a) {
          f(2 * edge[a]) -= pb.pressure * w * N[a] * nds.x();
          f(2 * edge[a] + 1) -= pb.pressure * w * N[a] * nds.y();
        }
      }
    }
  }
  if (pb.body_force) {
    for (int e = 0; e < mesh.element_count(); ++e) {
      const NodeCoords xe = element_coordinates(xn, mesh.elements[e]);
      for (const GaussPoint& gp : kGauss3x3) {
        const PointGeometry g = q8_geometry(xe, gp.xi, gp.eta);
        const Vec2 b = pb.body_force(g.x);
        for (int a = 0; a < 8; ++a) {
          f(2 * mesh.elements[e][a]) += gp.weight * g.detJ * g.N(a) * b.x();
          f(2 * mesh.elements[e][a] + 1) += gp.weight * g.detJ * g.N(a) * b.y();
        }
      }
    }
  }
  return f;
}

std::vector<Triplet> tangent_triplets(const Problem& pb, const PointGeometrySet& gn,
                                      std::span<const Tangent4> A) {
  const Mesh& mesh = pb.mesh;
  const int ne = mesh.element_count();
  std::vector<ElementMatrix> ke(ne);
#pragma omp parallel for schedule(static) if (ne >= 64)  // small meshes: threads cost more than they save
  for (int e = 0; e < ne; ++e) {
    ke[e].setZero();
    for (int q = 0; q < 4; ++q) {
      const int p = 4 * e + q;
      const ShapeGrads& d = gn.dNdX[p];
      for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b)
          for (int i = 0; i < 2; ++i)
            for (int k = 0; k < 2; ++k) {
              double v = 0;
              for (int j = 0; j < 2; ++j)
                for (int l = 0; l < 2; ++l) v += d(a, j) * A[p](pair_index(i, j), pair_index(k, l)) * d(b, l);
              ke[e](2 * a + i, 2 * b + k) += gn.dV[p] * v;
            }
    }
  }
  std::vector<Triplet> t;
  t.reserve(static_cast<std::size_t>(ne) * 256 + pb.pressure_edges.size() * 36);
  for (int e = 0; e < ne; ++e)
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 2; ++i)
        for (int b = 0; b < 8; ++b)
          for (int k = 0; k < 2; ++k)
            t.emplace_back(2 * mesh.elements[e][a] + i, 2 * mesh.elements[e][b] + k, ke[e](2 * a + i, 2 * b + k));

  // Follower pressure: f_a,i = −p Σ_g w N_a (R t)_i with t = Σ_b N_b' x_b and
  // R = [[0, 1], [−1, 0]], so −∂f_a,i/∂x_b,k = p Σ_g w N_a R_ik N_b'.
  if (pb.pressure != 0) {
    const double R[2][2] = {{0, 1}, {-1, 0}};
    for (const Edge3& edge : pb.pressure_edges) {
      double k3[3][3] = {};
      for (const auto& [s, w] : kGaussLine3) {
        const auto N = edge3_shape(s);
        const auto dN = edge3_shape_grads(s);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) k3[a][b] += pb.pressure * w * N[a] * dN[b];
      }
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 2; ++i)
          for (int b = 0; b < 3; ++b)
            for (int k = 0; k < 2; ++k)
              if (R[i][k] != 0) t.emplace_back(2 * edge[a] + i, 2 * edge[b] + k, k3[a][b] * R[i][k]);
    }
  }
  return t;
}

Eigen::VectorXd residual_at_committed(const Problem& pb, const FemState& s) {
  const std::vector<Mat2> zero(pb.mesh.gauss_count(), Mat2::Zero());
  const Eigen::VectorXd du = Eigen::VectorXd::Zero(pb.mesh.dof_count());
  return internal_force(pb, s.geometry, zero, s.sigma) - external_force(pb, s.x, du);
}

double element_area(const NodeCoords& xe) {
  static const int kEdges[4][3] = {{0, 4, 1}, {1, 5, 2}, {2, 6, 3}, {3, 7, 0}};
  double a = 0;
  for (const auto& edge : kEdges) {
    for (const auto& [s, w] : kGaussLine3) {
      const auto N = edge3_shape(s);
      const auto dN = edge3_shape_grads(s);
      Vec2 x = Vec2::Zero(), t = Vec2::Zero();
      for (int k = 0; k < 3; ++k) {
        x += N[k] * xe.row(edge[k]).transpose();
        t += dN[k] * xe.row(edge[k]).transpose();
      }
      a += 0.5 * w * (x.x() * t.y() - x.y() * t.x());
    }
  }
  return a;
}

double mesh_area(const Mesh& mesh, const std::vector<Vec2>& x) {
  double a = 0;
  for (const Element& el : mesh.elements) a += element_area(element_coordinates(x, el));
  return a;
}

}  // namespace femxdem::fem
