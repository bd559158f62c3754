#pragma once
// Updated-Lagrangian kinematics of one step. The reference is x_n, the
// configuration at the start of the step; within the step
//   F = I + ΔF,  ΔF = ∂Δu/∂x_n,   P = J·σ·F⁻ᵀ  (first Piola–Kirchhoff w.r.t. x_n),
// and the internal force is f_int,a = ∫_{Ω_n} P·∇_n N_a dV.
#include <vector>

#include "femxdem/fem/material.hpp"
#include "femxdem/fem/mesh.hpp"
#include "femxdem/fem/q8.hpp"

namespace femxdem::fem {

// Per Gauss point data of a fixed configuration (x_n for a step, or x0 for
// total strains), point p = 4·e + g.
struct PointGeometrySet {
  std::vector<ShapeGrads> dNdX;  // [points] ∂N_a/∂X on that configuration
  std::vector<double> dV;        // [points] Gauss weight × det J [m² × 1 m]
  std::vector<Vec2> x;           // [points] Gauss-point positions [m]
};

// Throws SimulationError if an element is inverted.
PointGeometrySet point_geometry(const Mesh& mesh, const std::vector<Vec2>& x);

// Element nodal values (8 × 2) of a DOF vector (DOF 2n = ux, 2n+1 = uy).
Eigen::Matrix<double, 8, 2> element_values(const Eigen::VectorXd& u, const Element& el);

// ΔF_ij = Σ_a Δu_a,i ∂N_a/∂X_j for every Gauss point.
void displacement_gradients(const Mesh& mesh, const PointGeometrySet& g, const Eigen::VectorXd& du,
                            std::vector<Mat2>& dF);

// P = det(F)·σ·F⁻ᵀ.
Mat2 first_piola(const Mat2& F, const Mat2& sigma);

// A_ijkl = ∂P_ij/∂F_kl for P = J σ F⁻ᵀ with C_imkl = ∂σ_im/∂F_kl:
//   A = J [F⁻¹_lk σ_im F⁻¹_jm + C_imkl F⁻¹_jm − σ_im F⁻¹_jk F⁻¹_lm]
// (the first term from ∂J, the last from ∂F⁻ᵀ: the geometric terms).
Tangent4 first_piola_tangent(const Mat2& F, const Mat2& sigma, const Tangent4& C);

}  // namespace femxdem::fem
