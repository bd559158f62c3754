#include "femxdem/fem/newton.hpp"

#include "fem/newton_attempt.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/kinematics.hpp"

// The attempt (the loop and its state) is newton::Attempt
// (newton_attempt.hpp); its strategies are in newton_correction.hpp,
// newton_refresh.hpp and newton_criteria.hpp.

namespace femxdem::fem {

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
  FEMXDEM_CHECK_SETTINGS("macro.newton", s, FEMXDEM_NEWTON_SETTINGS);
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
    // The best iterate an unconverged attempt hands back, the stall
    // refresh's mark and the iterate are StepSolutions, [Δv | Δλ] included,
    // so accept_unconverged commits the [u | v | λ] it reports
    // (fem_second_gradient_run_test.cpp).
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
