#include "fem/newton_attempt.hpp"

#include <Eigen/Dense>
#include <limits>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/kinematics.hpp"

namespace femxdem::fem::newton {

Attempt::Attempt(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                 const TangentSettings& ts, TangentState& tangent, Material& material,
                 const FemState& state, const Eigen::VectorXd& du_fixed, StepSolution& sol,
                 const SgCoupling* sg)
    : pb_(pb),
      dofs_(dofs),
      ns_(ns),
      ts_(ts),
      tangent_(tangent),
      material_(material),
      state_(state),
      du_fixed_(du_fixed),
      sg_(sg),
      sol_(sol),
      continuing_(material.continues_trials()),
      system_(pb.mesh.gauss_count()) {
  if (du_fixed.size() != static_cast<Eigen::Index>(pb.fixed_dofs.size()))
    throw InputError("newton: du_fixed must have one entry per fixed DOF");
  sol_.du = Eigen::VectorXd::Zero(pb.mesh.dof_count());
  sol_.dF.assign(pb.mesh.gauss_count(), Mat2::Zero());
  sol_.sigma = state.sigma;
  sol_.residual = state.residual;
  const int nsg = sg ? sg->layout->dof_count() - sg->layout->v_offset() : 0;
  sol_.dsg = Eigen::VectorXd::Zero(nsg);
  delta_sg_ = Eigen::VectorXd::Zero(nsg);
  // The first linearisation needs the second gradient's u rows at q_n:
  // commit_step puts them in state.residual for a problem with the part;
  // a caller that keeps v and λ itself has the first-gradient one only.
  if (sg && !pb.second_gradient)
    sol_.residual += sg->residual(sol_.du, sol_.dsg).head(pb.mesh.dof_count());
  predicted_ = predicted_increment(ns, pb, state, du_fixed);
}

// The loop: iterate until an iteration converges or fails, or the
// iterations run out. The material's errors end the attempt as a failure.
StepReport Attempt::run() {
  material_.begin_attempt();
  try {
    for (int k = 1; k <= ns_.max_iterations; ++k)
      if (iterate(k) != Outcome::Next) return rep_;
  } catch (const SimulationError& e) {
    rep_.usable = false;
    fail(FailureKind::MaterialError, e.what());
    return rep_;
  }
  hand_back_best();
  rep_.failure_kind = FailureKind::MaxIterations;
  rep_.failure = out_of_iterations_message();
  return rep_;
}

// One iteration: choose the operator, correct, move, evaluate, judge.
Attempt::Outcome Attempt::iterate(int k) {
  iteration_start_ = std::chrono::steady_clock::now();
  counters_at_start_ = material_.work_counters();
  IterationNorms it = open_iteration();
  Eigen::VectorXd delta(pb_.mesh.dof_count());
  if (!correct(k, it, delta)) {
    rep_.usable = false;  // a CTO batch ran after the last residual evaluation
    return fail(FailureKind::SingularTangent,
                "the tangent matrix is singular (" + system_.error() + ")");
  }
  limit_correction(k, it, delta);
  move(k, it, delta);
  if (const int p = first_inverted(sol_.dF); p >= 0) return inverted(k, p, it);
  try {
    evaluate(it, delta);
  } catch (const SimulationError&) {
    // A refreshed CTO's correction that a VE cannot take (a runaway overlap
    // under a strain far past the band's) diverged like one that inverts an
    // element: back to the mark, on with the frozen operator. Anything else
    // ends the attempt (run()).
    if (!refresh_.active()) throw;
    return material_failed_under_refresh(it);
  }
  if (!finite_norms(it))
    return refresh_.active() ? take_back()
                             : fail(FailureKind::NonFiniteNorms,
                                    "non-finite norms at iteration " + std::to_string(k));
  rep_.usable = true;
  const bool diverges = diverging(it.force_ratio, best_.ratio, ns_);
  if (refresh_.active() && refresh_.diverged(it.force_ratio, diverges)) return take_back();
  if (converged(it, ns_)) return on_converged(it);
  if (it.force_ratio < best_.ratio)
    record_best(k, it);
  else if (diverges)
    return fail(FailureKind::Diverging, diverging_message(k, it));
  return Outcome::Next;
}

// The row of iteration k and its operator: the tangent strategy's, or the
// refreshed CTO's, which a stall of the frozen operator computes here.
IterationNorms Attempt::open_iteration() {
  IterationNorms it;
  it.op = current_operator(ts_, tangent_);
  it.restart = restart_next_;
  if (!restart_next_ && evaluated_ && refresh_.due(ns_, it.op, rep_.history)) {
    refresh_.refresh(material_, ts_.epsilon, sol_, rep_.history.back(), corrections_.size(), best_,
                     rep_.history.size());
    it.refreshed = true;
  }
  if (refresh_.active()) it.op = Operator::Cto;
  return it;
}

// The correction δu of iteration k: none for a re-run, the predictor's
// increment as the first iterate, else the linearised system's solution.
// False if the system is singular.
bool Attempt::correct(int k, IterationNorms& it, Eigen::VectorXd& delta) {
  delta_sg_.setZero();  // the predictor and a re-run move u only
  if (it.restart) {
    delta.setZero();
    restart_descent(it);
    return true;
  }
  if (k == 1 && predicted_) {
    delta = *predicted_;
    return true;
  }
  return system_.solve(pb_, dofs_, state_, sol_, operator_at_iterate(),
                       k == 1 ? &du_fixed_ : nullptr, delta, sg_, delta_sg_);
}

// The operator at the current iterate: the refreshed CTO in use, or the
// tangent strategy's. With continuing trials the CTO's unperturbed
// evaluation runs beside the perturbed ones (a zero correction from the
// iterate), so that the further relaxation every continued trial gets is
// not read as stiffness, unless TangentSettings::reuse_base.
// TangentSettings::cto_update: after the attempt's first CTO, the same
// operator again (per_attempt) or its Broyden update from the last solve's
// iterate to this one (broyden), instead of a new perturbation.
const std::vector<Tangent4>& Attempt::operator_at_iterate() {
  if (refresh_.active()) {
    C_ = refresh_.cto();
    cto_held_ = false;
    return C_;
  }
  const bool cto = current_operator(ts_, tangent_) == Operator::Cto;
  if (cto && cto_held_ && ts_.cto_update != CtoUpdate::EveryIteration) {
    if (ts_.cto_update == CtoUpdate::Broyden && evaluated_)
      for (std::size_t p = 0; p < C_.size(); ++p)
        broyden_update(C_[p], secant_dF_[p], secant_sigma_[p], sol_.dF[p], sol_.sigma[p],
                       ts_.epsilon);
  } else {
    compute_operator(ts_, tangent_, material_, sol_.dF,
                     evaluated_ && (!continuing_ || ts_.reuse_base)
                         ? std::span<const Mat2>(sol_.sigma)
                         : std::span<const Mat2>(),
                     C_);
    cto_held_ = cto;
  }
  if (ts_.cto_update == CtoUpdate::Broyden) {
    secant_dF_ = sol_.dF;
    secant_sigma_ = sol_.sigma;
  }
  return C_;
}

// NewtonSettings::final_restarts: the same ΔF again, from the committed VE.
// A refreshed CTO (and its mark) belonged to VEs the re-run forgets.
void Attempt::restart_descent(IterationNorms& it) {
  material_.begin_attempt();
  restart_next_ = false;
  cto_held_ = false;  // the held CTO belonged to the forgotten VEs too
  refresh_.restart(rep_.history.size());
  it.op = current_operator(ts_, tangent_);
}

// NewtonSettings::max_correction_ratio: a correction after the first is
// scaled down to at most that multiple of the first iteration's (one wild
// iterate of a noisy operator would ask the VEs for a strain they cannot
// take).
void Attempt::limit_correction(int k, const IterationNorms& it, Eigen::VectorXd& delta) {
  if (k == 1) {
    first_norm_ = delta.norm();
  } else if (ns_.max_correction_ratio > 0 && !it.restart) {
    const double limit = ns_.max_correction_ratio * first_norm_, size = delta.norm();
    if (size > limit && size > 0) {
      delta *= limit / size;
      delta_sg_ *= limit / size;
    }
  }
}

// Δu += δu and ΔF at the new iterate (not evaluated yet).
void Attempt::move(int k, const IterationNorms& it, const Eigen::VectorXd& delta) {
  sol_.du += delta;
  if (sg_) sol_.dsg += delta_sg_;
  rep_.iterations = k;
  rep_.op = it.op;
  rep_.usable = false;
  displacement_gradients(pb_.mesh, state_.geometry, sol_.du, sol_.dF);
}

// The material at the iterate (one VE call per point), the residual, the
// norms and the displacement test; the row enters the history.
void Attempt::evaluate(IterationNorms& it, const Eigen::VectorXd& delta) {
  material_.advance(sol_.dF, sol_.sigma);
  evaluated_ = true;
  Eigen::VectorXd fext;
  sol_.residual = u_residual(sol_.sigma, fext);
  measure(dofs_, sol_.residual, fext, delta, sol_.du, it);
  if (it.restart) corrections_.clear();  // a new descent from the re-run
  if (ns_.disp_test == DispTest::EstimatedError && !it.restart) {
    corrections_.push_back(it.unorm);
    it.disp_error = estimated_disp_error(corrections_, it.disp_ratio, ns_.tol_disp);
  }
  stamp_cost(it);
  rep_.history.push_back(it);
  rep_.force_ratio = it.force_ratio;
  rep_.disp_ratio = it.disp_ratio;
  rep_.disp_error = it.disp_error;
}

// The iteration's row gets what it cost since iterate() began.
void Attempt::stamp_cost(IterationNorms& it) const {
  const Material::WorkCounters now = material_.work_counters();
  it.ve_calls = now.ve_calls - counters_at_start_.ve_calls;
  it.dem_steps = now.dem_steps - counters_at_start_.dem_steps;
  it.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - iteration_start_).count();
}

// A correction that inverts an element: a refreshed CTO's diverged (nothing
// was evaluated at it; its row shows infinite norms), anything else's ends
// the attempt.
Attempt::Outcome Attempt::inverted(int k, int point, IterationNorms& it) {
  if (refresh_.active()) {
    it.force_ratio = it.disp_ratio = it.disp_error = std::numeric_limits<double>::infinity();
    stamp_cost(it);
    rep_.history.push_back(it);
    return take_back();
  }
  return fail(FailureKind::InvertedElement,
              "det F <= 0 at Gauss point " + std::to_string(point % 4 + 1) + " of element " +
                  std::to_string(point / 4 + 1) + " (iteration " + std::to_string(k) + ")");
}

// The VE call of a refreshed CTO's iterate failed (nothing was evaluated:
// the material keeps its iterate when a batch throws); its row shows
// infinite norms and the reason, and the attempt goes back to the mark.
Attempt::Outcome Attempt::material_failed_under_refresh(IterationNorms& it) {
  it.force_ratio = it.disp_ratio = it.disp_error = std::numeric_limits<double>::infinity();
  it.material_failed = true;
  stamp_cost(it);
  rep_.history.push_back(it);
  return take_back();
}

// Converged. With final_restarts, a converged continued iterate is re-run
// from the committed state first, as a new descent; a converged re-run
// itself needs no other.
Attempt::Outcome Attempt::on_converged(const IterationNorms& it) {
  if (!continuing_ || it.restart || restarts_ >= ns_.final_restarts) {
    rep_.converged = true;
    if (ns_.restart_check) check_restart();
    return Outcome::Converged;
  }
  ++restarts_;
  restart_next_ = true;
  best_.ratio = std::numeric_limits<double>::infinity();  // the re-run starts a new descent
  return Outcome::Next;
}

// NewtonSettings::restart_check: the converged ΔF once more, in one ramp
// from the committed state, beside the attempt (its iterate, which the caller
// commits, is left as it is). A material whose trials do not continue
// evaluated exactly that already. A VE that cannot take the ramp leaves the
// ratio unmeasured (NaN) rather than failing a converged step: the
// diagnostic must not change what is committed.
void Attempt::check_restart() {
  if (!continuing_) {
    rep_.restart_force_ratio = rep_.force_ratio;
    return;
  }
  std::vector<Mat2> sigma(sol_.dF.size());
  try {
    rep_.restart_cost = material_.evaluate_from_committed(sol_.dF, sigma);
  } catch (const SimulationError&) {
    return;
  }
  Eigen::VectorXd fext;
  const Eigen::VectorXd residual = u_residual(sigma, fext);
  IterationNorms norms;
  measure(dofs_, residual, fext, Eigen::VectorXd::Zero(residual.size()), sol_.du, norms);
  rep_.restart_force_ratio = norms.force_ratio;
}

// f_int − f_ext at the iterate's Δu for the stresses sigma, plus the u rows
// of the second-gradient residual if there is one; fext is set to f_ext.
Eigen::VectorXd Attempt::u_residual(const std::vector<Mat2>& sigma, Eigen::VectorXd& fext) const {
  fext = external_force(pb_, state_.x, sol_.du);
  Eigen::VectorXd r = internal_force(pb_, state_.geometry, sol_.dF, sigma) - fext;
  if (sg_) r += sg_->residual(sol_.du, sol_.dsg).head(pb_.mesh.dof_count());
  return r;
}

void Attempt::record_best(int k, const IterationNorms& it) {
  best_.ratio = it.force_ratio;
  best_.disp = it.disp_ratio;
  best_.iteration = k;
  if (!continuing_) best_.sol = sol_;  // a continued attempt hands back its last iterate
}

// StallRefresh::take_back: the attempt returns to the refresh's mark and
// forgets what the taken-back iterates taught it (their corrections feed the
// estimated displacement error, their best iterate the divergence test and
// the hand-back).
Attempt::Outcome Attempt::take_back() {
  const RefreshMark& mark = refresh_.take_back(material_);
  sol_ = mark.iterate;
  evaluated_ = true;
  rep_.force_ratio = mark.norms.force_ratio;
  rep_.disp_ratio = mark.norms.disp_ratio;
  rep_.disp_error = mark.norms.disp_error;
  rep_.op = mark.norms.op;
  rep_.usable = true;
  corrections_.resize(mark.corrections);
  best_ = mark.best;
  rep_.history.back().returned = true;
  return Outcome::Next;
}

Attempt::Outcome Attempt::fail(FailureKind kind, std::string why) {
  rep_.failure = std::move(why);
  rep_.failure_kind = kind;
  hand_back_best();
  return Outcome::Failed;
}

// An unconverged attempt, whatever ended it, hands back its best evaluated
// iterate, not its last; one whose material continues its trials, its last.
void Attempt::hand_back_best() {
  if (best_.iteration == 0 || continuing_) return;
  sol_ = std::move(best_.sol);
  rep_.force_ratio = best_.ratio;
  rep_.disp_ratio = best_.disp;
  rep_.usable = true;
  best_.iteration = 0;
}

std::string Attempt::diverging_message(int k, const IterationNorms& it) const {
  std::ostringstream msg;
  msg << "diverging at iteration " << k << " (FNORM/RNORM = " << it.force_ratio << ", best "
      << best_.ratio << " at iteration " << best_.iteration << ")";
  return msg.str();
}

std::string Attempt::out_of_iterations_message() const {
  std::ostringstream msg;
  msg << "no convergence in " << ns_.max_iterations
      << " iterations (FNORM/RNORM = " << rep_.force_ratio << " vs tol " << ns_.tol_force
      << ", UNORM/DNORM = " << rep_.disp_ratio;
  if (ns_.disp_test == DispTest::EstimatedError)
    msg << ", estimated displacement error / DNORM = " << rep_.disp_error;
  msg << " vs tol " << ns_.tol_disp << ")";
  return msg.str();
}

}  // namespace femxdem::fem::newton
