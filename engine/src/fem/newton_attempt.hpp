#pragma once
// One Newton attempt at a load step (newton_solve_step) as an object: its
// state in one place — the iterate, the best iterate, the stall refresh and
// its mark, the corrections so far, the re-runs — and its loop as a short
// sequence of named steps over that state, as Ceres' trust-region minimizer
// is written (../shared/design/style.md). The strategies it composes live
// beside it, each in its own file:
//   newton_correction  the predictor and the linearised system;
//   newton_refresh     the stall refresh of a frozen operator and its take-back;
//   newton_criteria    the norms and the tests of an iterate, the best iterate.
// The operator of each iteration is chosen here (operator_at_iterate): the
// refreshed CTO if one is in use, else the tangent strategy's
// (compute_operator: CTO, AEO, elastic, analytic).
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "fem/newton_correction.hpp"
#include "fem/newton_criteria.hpp"
#include "fem/newton_refresh.hpp"
#include "femxdem/fem/newton.hpp"

namespace femxdem::fem::newton {

class Attempt {
 public:
  // sol is the attempt's iterate: reset to the committed state here, handed
  // back by run() (newton_solve_step). Throws InputError if du_fixed does
  // not have one entry per fixed DOF.
  Attempt(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
          const TangentSettings& ts, TangentState& tangent, Material& material,
          const FemState& state, const Eigen::VectorXd& du_fixed, StepSolution& sol,
          const SgCoupling* sg = nullptr);

  StepReport run();

 private:
  enum class Outcome { Next, Converged, Failed };  // what an iteration ended in

  Outcome iterate(int k);
  IterationNorms open_iteration();
  bool correct(int k, IterationNorms& it, Eigen::VectorXd& delta);
  const std::vector<Tangent4>& operator_at_iterate();
  void restart_descent(IterationNorms& it);
  void limit_correction(int k, const IterationNorms& it, Eigen::VectorXd& delta);
  void move(int k, const IterationNorms& it, const Eigen::VectorXd& delta);
  void evaluate(IterationNorms& it, const Eigen::VectorXd& delta);
  Outcome material_failed_under_refresh(IterationNorms& it);
  Outcome inverted(int k, int point, IterationNorms& it);
  Outcome on_converged(const IterationNorms& it);
  void check_restart();
  void record_best(int k, const IterationNorms& it);
  Outcome take_back();
  Outcome fail(FailureKind kind, std::string why);
  void hand_back_best();
  std::string diverging_message(int k, const IterationNorms& it) const;
  std::string out_of_iterations_message() const;

  // The problem (read only) and what the attempt drives.
  const Problem& pb_;
  const DofMap& dofs_;
  const NewtonSettings& ns_;
  const TangentSettings& ts_;
  TangentState& tangent_;
  Material& material_;
  const FemState& state_;
  const Eigen::VectorXd& du_fixed_;  // [fixed DOFs] the prescribed increment
  const SgCoupling* sg_;             // the second-gradient part, or null

  // The attempt's state.
  StepSolution& sol_;       // the current iterate
  StepReport rep_;          // the report so far (history: one row per iteration)
  bool continuing_;         // Material::continues_trials: the material holds only its last iterate
  bool evaluated_ = false;  // sol_.sigma is a trial at sol_.dF (not the committed stress)
  // Where the current iteration began: its cost is what changed since.
  std::chrono::steady_clock::time_point iteration_start_;
  Material::WorkCounters counters_at_start_;
  void stamp_cost(IterationNorms& it) const;
  double first_norm_ = 0;  // size of the first iteration's displacement (max_correction_ratio)
  BestIterate best_;       // divergence test, hand-back of an unconverged attempt
  std::vector<double> corrections_;  // UNORM of each iteration (DispTest::EstimatedError)
  int restarts_ = 0;                 // NewtonSettings::final_restarts done so far
  bool restart_next_ = false;        // the next iteration re-runs sol_.dF from the committed state
  std::optional<Eigen::VectorXd> predicted_;  // NewtonSettings::predictor: the first iterate
  StallRefresh refresh_;
  LinearizedSystem system_;
  std::vector<Tangent4> C_;   // [points] this iteration's operator
  // TangentSettings::cto_update: C_ holds a CTO of this attempt to reuse or
  // update, and the iterate the Broyden secant runs from (the committed
  // state, ΔF = 0, before the first evaluation).
  bool cto_held_ = false;
  std::vector<Mat2> secant_dF_, secant_sigma_;
  Eigen::VectorXd delta_sg_;  // this iteration's correction of [v | λ] (second gradient)
  Eigen::VectorXd u_residual(const std::vector<Mat2>& sigma, Eigen::VectorXd& fext) const;
};

}  // namespace femxdem::fem::newton
