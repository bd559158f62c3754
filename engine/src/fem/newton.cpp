#include "femxdem/fem/newton.hpp"

#include "fem/newton_attempt.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/kinematics.hpp"

// The attempt (the loop and its state) is newton::Attempt
// (newton_attempt.hpp); its strategies are in newton_correction.hpp,
// newton_refresh.hpp and newton_criteria.hpp.

namespace femxdem::fem {

const char* predictor_name(Predictor p) {
  return p == Predictor::PreviousStep ? "previous_step" : "tangent";
}

const char* disp_test_name(DispTest t) {
  return t == DispTest::EstimatedError ? "estimated_error" : "correction";
}

const char* stall_test_name(StallTest t) {
  return t == StallTest::Best ? "best" : "last";
}

const char* failure_kind_name(FailureKind k) {
  switch (k) {
    case FailureKind::None:
      return "";
    case FailureKind::SingularTangent:
      return "singular_tangent";
    case FailureKind::InvertedElement:
      return "inverted_element";
    case FailureKind::NonFiniteNorms:
      return "non_finite_norms";
    case FailureKind::MaterialError:
      return "material_error";
    case FailureKind::Diverging:
      return "diverging";
    case FailureKind::MaxIterations:
      return "max_iterations";
  }
  return "";
}

void validate(const NewtonSettings& s) {
  if (!(s.tol_force > 0 && s.tol_force < 1))
    throw InputError("newton.tol_force must be in (0, 1), got " + std::to_string(s.tol_force));
  if (!(s.tol_disp > 0 && s.tol_disp < 1))
    throw InputError("newton.tol_disp must be in (0, 1), got " + std::to_string(s.tol_disp));
  if (s.max_iterations < 1 || s.max_iterations > 1000)
    throw InputError("newton.max_iterations must be in [1, 1000], got " +
                     std::to_string(s.max_iterations));
  if (s.max_cuts < 0 || s.max_cuts > 30)
    throw InputError("newton.max_cuts must be in [0, 30], got " + std::to_string(s.max_cuts));
  if (!(s.divergence_factor >= 0))
    throw InputError("newton.divergence_factor must be >= 0, got " +
                     std::to_string(s.divergence_factor));
  if (!(s.accept_within >= 0 && s.accept_within <= 1e6))
    throw InputError("newton.accept_within must be in [0, 1e6], got " +
                     std::to_string(s.accept_within));
  if (!(s.accept_limit >= 0 && s.accept_limit <= 1e6))
    throw InputError("newton.accept_limit must be in [0, 1e6], got " +
                     std::to_string(s.accept_limit));
  if (s.final_restarts < 0 || s.final_restarts > 10)
    throw InputError("newton.final_restarts must be in [0, 10], got " +
                     std::to_string(s.final_restarts));
  if (s.refresh_on_stall < 0 || s.refresh_on_stall > 100)
    throw InputError("newton.refresh_on_stall must be in [0, 100], got " +
                     std::to_string(s.refresh_on_stall));
}

StepReport newton_solve_step(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                             const TangentSettings& ts, TangentState& tangent, Material& material,
                             const FemState& state, const Eigen::VectorXd& du_fixed,
                             StepSolution& sol) {
  return newton::Attempt(pb, dofs, ns, ts, tangent, material, state, du_fixed, sol).run();
}

StepReport newton_solve_step(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                             const TangentSettings& ts, TangentState& tangent, Material& material,
                             const FemState& state, const Eigen::VectorXd& du_fixed,
                             StepSolution& sol, const SgCoupling* sg) {
  if (sg) {
    if (!sg->layout || !sg->K || sg->committed.size() != sg->layout->dof_count() ||
        sg->layout->nodes != pb.mesh.node_count())
      throw InputError("newton: the second-gradient coupling does not match the problem");
    // The refresh's take-back and the hand-back of an accepted unconverged
    // iterate are not verified with a second gradient yet.
    if (ns.refresh_on_stall > 0 || ns.accept_unconverged)
      throw InputError(
          "newton.refresh_on_stall and newton.accept_unconverged are not supported with a "
          "second-gradient part yet");
  }
  return newton::Attempt(pb, dofs, ns, ts, tangent, material, state, du_fixed, sol, sg).run();
}

SgCoupling sg_coupling(const Problem& pb, const FemState& state) {
  if (!pb.second_gradient) throw SimulationError("sg_coupling: the problem has no second gradient");
  SgCoupling c;
  c.layout = &pb.second_gradient->layout;
  c.K = &pb.second_gradient->K;
  c.committed.resize(c.layout->dof_count());
  c.committed << state.u, state.sg;
  return c;
}

Eigen::VectorXd SgCoupling::residual(const Eigen::VectorXd& du, const Eigen::VectorXd& dsg) const {
  Eigen::VectorXd dq(committed.size());
  dq << du, dsg;
  return *K * (committed + dq);
}

void commit_step(const Problem& pb, Material& material, FemState& state, const StepSolution& sol) {
  for (int n = 0; n < pb.mesh.node_count(); ++n)
    state.x[n] += Vec2(sol.du(2 * n), sol.du(2 * n + 1));
  state.u += sol.du;
  state.du_last = sol.du;
  state.dF_last = sol.dF;
  material.commit(sol.dF);
  std::vector<Mat2> sigma(state.sigma.size());
  material.committed_stress(sigma);
  for (std::size_t p = 0; p < sigma.size(); ++p) state.dsigma_last[p] = sigma[p] - state.sigma[p];
  state.sigma = std::move(sigma);
  state.geometry = point_geometry(pb.mesh, state.x);
  state.residual = residual_at_committed(pb, state);
  if (pb.second_gradient) {
    if (sol.dsg.size() != state.sg.size())
      throw SimulationError("commit_step: the step was solved without the second-gradient part");
    state.sg += sol.dsg;
    const SgCoupling c = sg_coupling(pb, state);
    state.residual +=
        c.residual(Eigen::VectorXd::Zero(state.u.size()), Eigen::VectorXd::Zero(state.sg.size()))
            .head(pb.mesh.dof_count());
  }
  ++state.step;
}

}  // namespace femxdem::fem
