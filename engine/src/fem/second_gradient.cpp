#include "femxdem/fem/second_gradient.hpp"

#include <Eigen/Dense>
#include <string>

#include "femxdem/error.hpp"

namespace femxdem::fem {

Eigen::Vector4d bilinear_shape(double xi, double eta) {
  Eigen::Vector4d M;
  for (int b = 0; b < 4; ++b)
    M(b) = 0.25 * (1 + xi * kQ8Nodes[b].x()) * (1 + eta * kQ8Nodes[b].y());
  return M;
}

Eigen::Matrix<double, 4, 2> bilinear_shape_grads(double xi, double eta) {
  Eigen::Matrix<double, 4, 2> d;
  for (int b = 0; b < 4; ++b) {
    const double xb = kQ8Nodes[b].x(), yb = kQ8Nodes[b].y();
    d(b, 0) = 0.25 * xb * (1 + eta * yb);
    d(b, 1) = 0.25 * yb * (1 + xi * xb);
  }
  return d;
}

SgElementMatrix second_gradient_element_matrix(const NodeCoords& xe, double D) {
  SgElementMatrix K = SgElementMatrix::Zero();
  for (const GaussPoint& gp : kGauss2x2) {
    // The geometry is the Q8 map (v is sub-parametric): ∂M/∂x = ∂M/∂ξ · J⁻¹
    // with the same J as the displacements, so a constant v has ∇v = 0 on
    // any element shape, curved edges included.
    const PointGeometry g = q8_geometry(xe, gp.xi, gp.eta);
    const Mat2 J = xe.transpose() * q8_shape_grads(gp.xi, gp.eta);
    const Eigen::Vector4d M = bilinear_shape(gp.xi, gp.eta);
    const Eigen::Matrix<double, 4, 2> dM = bilinear_shape_grads(gp.xi, gp.eta) * J.inverse();
    const double dV = gp.weight * g.detJ;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const int l = sg_lambda_row(i, j);
        for (int b = 0; b < 4; ++b) {
          // Double stress Σ_ijk = D ∂v_ij/∂x_k: each component of v is
          // penalised by its own Laplacian-like term.
          for (int c = 0; c < 4; ++c)
            K(sg_v_row(b, i, j), sg_v_row(c, i, j)) += dV * D * dM.row(b).dot(dM.row(c));
          // + λ_ij v*_ij and + λ*_ij v_ij.
          K(sg_v_row(b, i, j), l) += dV * M(b);
          K(l, sg_v_row(b, i, j)) += dV * M(b);
        }
        // − λ_ij ∂u*_i/∂x_j and − λ*_ij ∂u_i/∂x_j.
        for (int a = 0; a < 8; ++a) {
          K(sg_u_row(a, i), l) -= dV * g.dNdx(a, j);
          K(l, sg_u_row(a, i)) -= dV * g.dNdx(a, j);
        }
      }
  }
  return K;
}

SgPointFields second_gradient_point_fields(const Mesh& mesh, const SgLayout& layout, double D,
                                           const Eigen::VectorXd& u, const Eigen::VectorXd& sg) {
  if (u.size() != mesh.dof_count() || sg.size() != layout.dof_count() - layout.v_offset())
    throw SimulationError("second_gradient_point_fields: u or [v | λ] does not match the mesh");
  SgPointFields f;
  f.double_stress.resize(mesh.gauss_count());
  f.gradient_gap.resize(mesh.gauss_count());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Element& el = mesh.elements[e];
    NodeCoords xe;
    for (int a = 0; a < 8; ++a) xe.row(a) = mesh.x0[el[a]].transpose();
    Eigen::Matrix<double, 4, 4> ve;  // row b: corner b's v11 v12 v21 v22
    for (int b = 0; b < 4; ++b)
      for (int k = 0; k < 4; ++k)
        ve(b, k) = sg(layout.v_dof(layout.corner_of_node[el[b]], k / 2, k % 2) - layout.v_offset());
    for (int q = 0; q < 4; ++q) {
      const GaussPoint& gp = kGauss2x2[q];
      const PointGeometry g = q8_geometry(xe, gp.xi, gp.eta);
      const Mat2 J = xe.transpose() * q8_shape_grads(gp.xi, gp.eta);
      const Eigen::Vector4d M = bilinear_shape(gp.xi, gp.eta);
      const Eigen::Matrix<double, 4, 2> dM = bilinear_shape_grads(gp.xi, gp.eta) * J.inverse();
      const Eigen::Matrix<double, 4, 2> grad_v = ve.transpose() * dM;  // row ij, column k
      const Eigen::Vector4d v = ve.transpose() * M;
      Mat2 grad_u = Mat2::Zero();
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 2; ++i) grad_u.row(i) += u(2 * el[a] + i) * g.dNdx.row(a);
      const Eigen::Vector4d gap(v(0) - grad_u(0, 0), v(1) - grad_u(0, 1), v(2) - grad_u(1, 0),
                                v(3) - grad_u(1, 1));
      f.double_stress[4 * e + q] = D * grad_v.norm();
      f.gradient_gap[4 * e + q] = gap.norm();
    }
  }
  return f;
}

std::array<int, kSgElementDofs> SgLayout::element_dofs(const Mesh& mesh, int e) const {
  std::array<int, kSgElementDofs> d{};
  const Element& el = mesh.elements[e];
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 2; ++i) d[sg_u_row(a, i)] = 2 * el[a] + i;
  for (int b = 0; b < 4; ++b)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) d[sg_v_row(b, i, j)] = v_dof(corner_of_node[el[b]], i, j);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) d[sg_lambda_row(i, j)] = lambda_dof(e, i, j);
  return d;
}

SgLayout make_sg_layout(const Mesh& mesh) {
  SgLayout L;
  L.nodes = mesh.node_count();
  L.elements = mesh.element_count();
  std::vector<char> is_corner(L.nodes, 0);
  for (const Element& el : mesh.elements)
    for (int b = 0; b < 4; ++b) is_corner[el[b]] = 1;
  L.corner_of_node.assign(L.nodes, -1);
  for (int n = 0; n < L.nodes; ++n)
    if (is_corner[n]) {
      L.corner_of_node[n] = L.corners++;
      L.node_of_corner.push_back(n);
    }
  // A node that is a corner of one element and a midside of another would
  // make v discontinuous (a hanging node): the structured meshes have none.
  for (const Element& el : mesh.elements)
    for (int a = 4; a < 8; ++a)
      if (is_corner[el[a]])
        throw InputError("second-gradient mesh: node " + std::to_string(el[a]) +
                         " is a corner of one element and a midside of another");
  return L;
}

Eigen::SparseMatrix<double> second_gradient_matrix(const Mesh& mesh, const SgLayout& layout,
                                                   double D) {
  const int ne = mesh.element_count();
  std::vector<SgElementMatrix> ke(ne);
  // Once per problem, serially: q8_geometry may throw (an inverted element).
  for (int e = 0; e < ne; ++e)
    ke[e] = second_gradient_element_matrix(element_coordinates(mesh.x0, mesh.elements[e]), D);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(ne) * (16 * 16 + 2 * 16 * 4 + 2 * 16 * 4));
  for (int e = 0; e < ne; ++e) {
    const auto dofs = layout.element_dofs(mesh, e);
    for (int r = 0; r < kSgElementDofs; ++r)
      for (int c = 0; c < kSgElementDofs; ++c)
        if (ke[e](r, c) != 0) t.emplace_back(dofs[r], dofs[c], ke[e](r, c));
  }
  Eigen::SparseMatrix<double> K(layout.dof_count(), layout.dof_count());
  K.setFromTriplets(t.begin(), t.end());  // duplicates summed in triplet order
  return K;
}

}  // namespace femxdem::fem
