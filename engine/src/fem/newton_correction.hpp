#pragma once
// Where an iteration's displacement correction δu comes from: the predictor
// (the first iterate) or the linearised system (every other iterate). No
// accelerator: Aitken's and Anderson's were measured and removed (docs/solver.md).
#include <Eigen/Sparse>
#include <optional>
#include <string>
#include <vector>

#include "femxdem/fem/newton.hpp"

namespace femxdem::fem::newton {

// NewtonSettings::predictor previous_step: the last committed step's
// displacement increment, scaled so that its fixed DOFs move by this step's
// prescribed increment du_fixed (least squares over the fixed DOFs, which
// are then set exactly). After the peak a band goes on sliding as it did,
// so the last step's pattern is a better first iterate than the hardening
// operator's spread of the increment (a third fewer iterations,
// docs/solver.md). Empty with the tangent predictor, on the first
// step, or if the last step did not move the fixed DOFs: the first iterate
// is then the linearised system's, with the prescribed increment on the
// fixed DOFs.
std::optional<Eigen::VectorXd> predicted_increment(const NewtonSettings& ns, const Problem& pb,
                                                   const FemState& state,
                                                   const Eigen::VectorXd& du_fixed);

// The linearised system at an iterate, K_ff δu_f = −R_f − K_fd δu_d, with
// A = ∂P/∂F from the operator C at each point. δu_d is the prescribed
// increment on the first iteration (which linearises at the committed
// state) and 0 after: later iterations correct the free DOFs only.
// SparseLU (COLAMD): the perturbation CTO and the follower pressure make
// the tangent non-symmetric (newton.hpp).
class LinearizedSystem {
 public:
  explicit LinearizedSystem(int points) : A_(points) {}
  // Fills delta [dofs] and returns true, or returns false if K_ff is
  // singular (error() says why). du_fixed: null after the first iteration.
  // With a second-gradient part (sg not null): the system over the free u
  // DOFs and all of v and λ (numbered after the free u DOFs), with K_sg added
  // to the tangent and the v and λ rows of its residual on the right-hand
  // side; delta_sg receives the correction of [v | λ].
  bool solve(const Problem& pb, const DofMap& dofs, const FemState& state, const StepSolution& sol,
             const std::vector<Tangent4>& C, const Eigen::VectorXd* du_fixed,
             Eigen::VectorXd& delta, const SgCoupling* sg, Eigen::VectorXd& delta_sg);
  const std::string& error() const { return error_; }

 private:
  bool solve_free(const DofMap& dofs, const Eigen::VectorXd* du_fixed, Eigen::VectorXd& rhs,
                  Eigen::VectorXd& delta, Eigen::VectorXd& delta_f);
  bool solve_second_gradient(const Problem& pb, const DofMap& dofs, const FemState& state,
                             const StepSolution& sol, const Eigen::VectorXd* du_fixed,
                             Eigen::VectorXd& delta, const SgCoupling& sg,
                             Eigen::VectorXd& delta_sg);
  std::vector<Tangent4> A_;  // [points] ∂P/∂F
  Eigen::SparseMatrix<double> Kff_, Kfd_;
  std::string error_;
};

}  // namespace femxdem::fem::newton
