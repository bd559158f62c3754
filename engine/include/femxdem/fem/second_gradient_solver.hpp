#pragma once
// A quasi-static Newton solve of the local second-gradient problem with any
// Material for the first-gradient stress (docs/second-gradient.md): the
// verification driver of the element of second_gradient.hpp: a plain Newton,
// apart from the production one on purpose (newton.hpp: operator
// strategies, predictors, restarts), which takes the same part through
// SgCoupling and is checked against this driver.
//
// One load step, from the committed state:
//   unknowns  Δq = [Δu | Δv | Δλ] (second_gradient.hpp numbering);
//   residual  R = f_int(σ(ΔF)) − f_ext          (u rows, assembly.hpp: the
//               updated-Lagrangian first-gradient part exactly as the
//               production solver computes it, ΔF = ∂Δu/∂x_n)
//             + K_sg · (q_n + Δq)               (second-gradient and
//               constraint part, linear, on x0);
//   tangent   K = K_fg(A = ∂P/∂F from the material's analytic tangent, or
//               its perturbation CTO if it has none) + K_sg.
// Iteration 1 linearises at the committed state and applies the prescribed
// increments of the fixed DOFs through the tangent (as newton.hpp does);
// later iterations correct the free DOFs. Every residual evaluation is one
// Material::advance. The v and λ rows are linear, so every solve satisfies
// them to round-off; convergence is judged on the u rows:
//   ‖R_u,free‖ ≤ tol_force · ‖R_u,fixed‖ (reactions; ‖f_ext‖ if those are 0)
//   and ‖δu‖ ≤ tol_disp · ‖Δu‖ for the last correction.
// The linear solver is SparseLU (COLAMD): the system is a saddle point (a
// zero λ block), indefinite, and non-symmetric with a CTO or a follower load.
#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "femxdem/fem/problem.hpp"
#include "femxdem/fem/second_gradient.hpp"

namespace femxdem::fem {

struct SecondGradientProblem {
  Problem base;        // mesh, fixed u DOFs, loads: the first-gradient problem as today
  double modulus = 0;  // D [N] (Pa·m²) of Σ_ijk = D ∂v_ij/∂x_k, > 0 and finite
  // Fixed v DOFs, global numbers of SgLayout (v_dof), sorted and unique.
  // None: the double traction Σ_ijk n_k vanishes on the whole boundary.
  std::vector<int> fixed_v_dofs;
};

struct SgNewtonSettings {
  double tol_force = 1e-10;   // in (0, 1)
  double tol_disp = 1e-10;    // in (0, 1)
  int max_iterations = 25;    // in [1, 1000]
  double cto_epsilon = 1e-6;  // perturbation of the CTO, for a material without analytic tangent
};

struct SgStepReport {
  bool converged = false;
  int iterations = 0;  // linear solves
  double force_ratio = 0, disp_ratio = 0;
  std::string failure;  // why not converged (empty if converged)
};

struct SecondGradientState {
  FemState fem;            // x_n, u, σ, geometry of x_n … as for the first-gradient problem
  Eigen::VectorXd v;       // [4·corners] v_ij at the corners (SgLayout order, without the offset)
  Eigen::VectorXd lambda;  // [4·elements] λ_ij per element
};

class SecondGradientSolver {
 public:
  // Validates (InputError naming what is wrong), allocates the material and
  // assembles K_sg once. The material must outlive the solver.
  SecondGradientSolver(SecondGradientProblem problem, Material& material,
                       SgNewtonSettings settings = {});

  // Solves one load step with the prescribed increments of the fixed u DOFs
  // (order of base.fixed_dofs) and of the fixed v DOFs (order of
  // fixed_v_dofs; empty = all zero) and commits it if it converged. An
  // unconverged step commits nothing.
  SgStepReport step(const Eigen::VectorXd& du_fixed, const Eigen::VectorXd& dv_fixed = {});

  const SecondGradientProblem& problem() const { return problem_; }
  const SgLayout& layout() const { return layout_; }
  const SecondGradientState& state() const { return state_; }
  // The committed [u | v | λ] as one vector of SgLayout.
  Eigen::VectorXd committed_unknowns() const;
  // The residual of the second-gradient and constraint part, K_sg · q, for
  // any [u | v | λ] vector q (e.g. committed_unknowns()).
  Eigen::VectorXd second_gradient_residual(const Eigen::VectorXd& q) const { return Ksg_ * q; }

 private:
  SecondGradientProblem problem_;
  Material& material_;
  SgNewtonSettings settings_;
  SgLayout layout_;
  Eigen::SparseMatrix<double> Ksg_;
  std::vector<int> fixed_;        // all fixed DOFs of [u | v | λ], u ones first
  std::vector<int> free_index_;   // [dofs] position among the free DOFs or −1
  std::vector<int> fixed_index_;  // [dofs] position in fixed_ or −1
  int free_count_ = 0;
  SecondGradientState state_;
};

}  // namespace femxdem::fem
