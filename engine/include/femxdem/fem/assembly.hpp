#pragma once
// Global vectors and matrices of one step: internal force, external loads
// (follower pressure, body force), and the tangent with its load stiffness.
// Element kernels may run in parallel (one output slot per element); the
// global sums are always done serially in element order, so results do not
// depend on the thread count.
#include <vector>

#include <Eigen/Sparse>

#include "femxdem/fem/problem.hpp"

namespace femxdem::fem {

using Triplet = Eigen::Triplet<double>;

// f_int,a = Σ_q dV_q · P_q · ∇_n N_a(q), P = J σ F⁻ᵀ, F = I + ΔF.
Eigen::VectorXd internal_force(const Problem& pb, const PointGeometrySet& gn, std::span<const Mat2> dF,
                               std::span<const Mat2> sigma);

// External loads at the current coordinates x = x_n + Δu: the follower
// pressure f_a = −p ∫ N_a n ds on the current edges, plus the body force on
// x_n if any.
Eigen::VectorXd external_force(const Problem& pb, const std::vector<Vec2>& xn, const Eigen::VectorXd& du);

// Tangent of the residual f_int − f_ext w.r.t. Δu: material + geometric part
// from A = ∂P/∂F (one per point), and the follower-load stiffness
// −∂f_ext/∂x (non-symmetric in general; constant, since the pressure force
// of a quadratic edge is linear in its node coordinates). Triplets in a
// fixed order.
std::vector<Triplet> tangent_triplets(const Problem& pb, const PointGeometrySet& gn,
                                      std::span<const Tangent4> A);

// f_int − f_ext at the committed state (Δu = 0, σ = committed stress): the
// out-of-balance carried into the next step and, on fixed DOFs, the reactions.
Eigen::VectorXd residual_at_committed(const Problem& pb, const FemState& s);

// Area of the deformed mesh, exact for the quadratic edges (boundary
// integral ½∮(x dy − y dx) element by element, 3-point Gauss per edge).
double mesh_area(const Mesh& mesh, const std::vector<Vec2>& x);
double element_area(const NodeCoords& xe);

}  // namespace femxdem::fem
