#pragma once
// The local second-gradient element (Chambon, Caillerie & Matsushima 2001;
// Matsushima, Chambon & Caillerie 2002), its second-gradient and constraint
// part: docs/second-gradient.md. Unknowns per element:
//   u     displacement at the 8 Q8 nodes (as in the first-gradient model),
//   v_ij  the microkinematic gradient, 4 components at the 4 corner nodes,
//         bilinear in the parent coordinates and continuous between elements,
//   λ_ij  Lagrange multipliers, 4 per element, constant over it,
// with the internal virtual work of this part
//   ∫ D ∂v_ij/∂x_k ∂v*_ij/∂x_k − λ_ij (∂u*_i/∂x_j − v*_ij) − λ*_ij (∂u_i/∂x_j − v_ij) dV
// on the initial configuration x0 (small-strain form). It is linear in
// (u, v, λ): its tangent is the constant, symmetric element matrix below and
// its residual that matrix times the element's unknowns. The first-gradient
// stress work ∫ σ_ij ∂u*_i/∂x_j is added by the caller (assembly.hpp).
#include <Eigen/Sparse>
#include <array>
#include <vector>

#include "femxdem/fem/mesh.hpp"
#include "femxdem/fem/q8.hpp"

namespace femxdem::fem {

// Element unknowns, in this order (36 in all):
//   u   rows 2a + i            (a = 0 … 7 the Q8 node, i = 0, 1)
//   v   rows 16 + 4b + 2i + j  (b = 0 … 3 the corner node, v_ij)
//   λ   rows 32 + 2i + j
constexpr int kSgElementDofs = 36;
constexpr int sg_u_row(int a, int i) {
  return 2 * a + i;
}
constexpr int sg_v_row(int b, int i, int j) {
  return 16 + 4 * b + 2 * i + j;
}
constexpr int sg_lambda_row(int i, int j) {
  return 32 + 2 * i + j;
}
using SgElementMatrix = Eigen::Matrix<double, kSgElementDofs, kSgElementDofs>;
using SgElementVector = Eigen::Matrix<double, kSgElementDofs, 1>;

// Bilinear shape functions of the 4 corners (local nodes 0 … 3 of mesh.hpp)
// and their parent derivatives.
Eigen::Vector4d bilinear_shape(double xi, double eta);
Eigen::Matrix<double, 4, 2> bilinear_shape_grads(double xi, double eta);

// The element matrix of the second-gradient and constraint part, for an
// element with nodes xe (on x0) and second-gradient modulus D [N], by the
// 2×2 Gauss rule of q8.hpp. Symmetric; zero (u, u) block. Throws
// SimulationError for an inverted element.
SgElementMatrix second_gradient_element_matrix(const NodeCoords& xe, double D);

// Global numbering of a second-gradient problem: [u | v | λ].
//   u   DOF 2n + i of node n, as in mesh.hpp (so the first-gradient vectors
//       and triplets of assembly.hpp apply to the leading block unchanged);
//   v   DOF v_offset() + 4c + 2i + j for corner c (corners numbered in node
//       order: corner_of_node);
//   λ   DOF lambda_offset() + 4e + 2i + j for element e.
struct SgLayout {
  int nodes = 0, corners = 0, elements = 0;
  std::vector<int> corner_of_node;  // [nodes] corner index, −1 for a midside node
  std::vector<int> node_of_corner;  // [corners]

  int v_offset() const { return 2 * nodes; }
  int lambda_offset() const { return 2 * nodes + 4 * corners; }
  int dof_count() const { return 2 * nodes + 4 * corners + 4 * elements; }
  int v_dof(int corner, int i, int j) const { return v_offset() + 4 * corner + 2 * i + j; }
  int lambda_dof(int element, int i, int j) const {
    return lambda_offset() + 4 * element + 2 * i + j;
  }
  // The 36 global DOFs of element e, in the element order above.
  std::array<int, kSgElementDofs> element_dofs(const Mesh& mesh, int e) const;
};

SgLayout make_sg_layout(const Mesh& mesh);

// What a regularised state looks like at the Gauss points of the 2×2 rule
// (point 4e + q, as the Gauss records), on x0 as the element matrix:
//   double_stress  |Σ| = D |∇v| = D (Σ_ijk (∂v_ij/∂x_k)²)^½ [N/m], where the
//                  second gradient works (across a band's edges);
//   gradient_gap   |v − ∇u| (Frobenius), zero in each element's mean (the
//                  multipliers' constraint) but not pointwise.
// u is the [nodes × 2] displacement, sg the [v | λ] part (FemState::sg).
struct SgPointFields {
  std::vector<double> double_stress, gradient_gap;
};
SgPointFields second_gradient_point_fields(const Mesh& mesh, const SgLayout& layout, double D,
                                           const Eigen::VectorXd& u, const Eigen::VectorXd& sg);

// The global matrix of the second-gradient and constraint part (dof_count()
// square) on x0, assembled in element order (deterministic).
Eigen::SparseMatrix<double> second_gradient_matrix(const Mesh& mesh, const SgLayout& layout,
                                                   double D);

}  // namespace femxdem::fem
