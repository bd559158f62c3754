#include "femxdem/fem/step_control.hpp"

#include <chrono>
#include <cstdint>
#include <optional>
#include <sstream>

#include "femxdem/error.hpp"

namespace femxdem::fem {

const char* attempt_outcome_name(AttemptOutcome o, bool converged) {
  switch (o) {
    case AttemptOutcome::Cut:
      return "cut";
    case AttemptOutcome::ToAeo:
      return "to_aeo";
    case AttemptOutcome::ToElastic:
      return "to_elastic";
    case AttemptOutcome::ToFullCto:
      return "to_full_cto";
    case AttemptOutcome::Unfrozen:
      return "unfrozen";
    case AttemptOutcome::Failed:
      return "failed";
    case AttemptOutcome::Committed:
      break;
  }
  return converged ? "converged" : "flagged";
}

void advance_load_step(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                       const TangentSettings& ts, TangentState& tangent, Material& material,
                       FemState& state, const Eigen::VectorXd& du_fixed,
                       const SubstepCallback& on_substep, const AttemptCallback& on_attempt,
                       const RedoCheck& redo) {
  using Clock = std::chrono::steady_clock;
  // Integer bookkeeping in units of 2^−max_cuts of the nominal step, so the
  // sub-steps add up to exactly one nominal step. Sizes are powers of 2 and
  // the remainder is always a multiple of the smallest, so they fit exactly.
  const std::int64_t total = std::int64_t{1} << ns.max_cuts;
  std::int64_t done = 0, size = total;
  int cuts = 0;
  auto t0 = Clock::now();
  StepSolution sol;
  // TangentSettings::elastic_on_aeo_failure: the operator settings of the
  // current attempt: the scene's, or, once the frozen AEO has failed at the
  // smallest cut, the elastic operator's for the rest of this load step (the
  // next one tries the AEO again: a failed AEO costs two attempts per load
  // step, not per sub-step).
  TangentSettings elastic_ts = ts;
  elastic_ts.operator_ = TangentStrategy::Elastic;
  bool elastic_retry = false;
  // TangentSettings::cto_update: a hardening attempt that fails on a held
  // (per_attempt) or Broyden-updated CTO is retried, same size, with a CTO at
  // every iteration, which then serves the rest of this load step: a stale
  // operator's failure is not the CTO's, and must neither freeze the AEO
  // (aeo_on_cto_failure) nor cut the step.
  TangentSettings full_cto_ts = ts;
  full_cto_ts.cto_update = CtoUpdate::EveryIteration;
  bool full_cto_retry = false;
  // RedoCheck: a sub-step is redone at most once (a CTO that then fails may
  // freeze the AEO again, aeo_on_cto_failure; that result is committed).
  bool redone = false;
  while (done < total) {
    while (size > total - done) size /= 2;  // the largest power of 2 that fits
    cuts = 0;  // halvings in effect: size = total / 2^cuts (sizes stay powers of 2)
    while ((size << cuts) < total) ++cuts;
    const double fraction = static_cast<double>(size) / static_cast<double>(total);
    begin_attempt(tangent);
    const Eigen::VectorXd du = du_fixed * fraction;
    // The second-gradient coupling at the committed state, rebuilt per
    // attempt (a committed sub-step moves q_n).
    std::optional<SgCoupling> sg;
    if (pb.second_gradient) sg = sg_coupling(pb, state);
    const TangentSettings& attempt_ts =
        elastic_retry ? elastic_ts : (full_cto_retry ? full_cto_ts : ts);
    StepReport rep = newton_solve_step(pb, dofs, ns, attempt_ts, tangent, material, state, du, sol,
                                       sg ? &*sg : nullptr);
    if (!rep.converged && rep.op == Operator::Cto && !elastic_retry && !full_cto_retry &&
        ts.cto_update != CtoUpdate::EveryIteration) {
      if (on_attempt) on_attempt(rep, fraction, AttemptOutcome::ToFullCto);
      full_cto_retry = true;
      continue;  // the same sub-step again, a CTO at every iteration
    }
    if (!rep.converged && rep.op == Operator::Cto && freeze_aeo_after_cto_failure(ts, tangent)) {
      if (on_attempt) on_attempt(rep, fraction, AttemptOutcome::ToAeo);
      continue;  // the same sub-step again, with the AEO (TangentSettings::aeo_on_cto_failure)
    }
    // Exhausted its iterations close to the tolerances: a noise floor, which
    // a cut would not lower (NewtonSettings::accept_within).
    const bool near_floor = ns.accept_unconverged && ns.accept_within > 0 && rep.usable &&
                            rep.failure_kind == FailureKind::MaxIterations &&
                            rep.force_ratio <= ns.accept_within * ns.tol_force &&
                            rep.disp_ratio <= ns.accept_within * ns.tol_disp;
    if (!rep.converged && size > 1 && !near_floor) {
      if (on_attempt) on_attempt(rep, fraction, AttemptOutcome::Cut);
      size /= 2;
      continue;
    }
    if (!rep.converged && !elastic_retry && ts.elastic_on_aeo_failure &&
        ts.operator_ == TangentStrategy::CtoThenAeo && tangent.frozen &&
        material.has_elastic_operator() && !ns.accept_unconverged) {
      if (on_attempt) on_attempt(rep, fraction, AttemptOutcome::ToElastic);
      elastic_retry = true;
      continue;  // the same sub-step again, with the elastic operator
    }
    // accept_limit: an unconverged iterate this far out of balance is no
    // solution, flagged or not.
    const bool acceptable =
        ns.accept_unconverged && rep.usable &&
        (ns.accept_limit <= 0 || rep.force_ratio <= ns.accept_limit * ns.tol_force);
    if (!rep.converged && !acceptable) {
      if (on_attempt) on_attempt(rep, fraction, AttemptOutcome::Failed);
      std::ostringstream msg;
      msg << "macro step " << state.step + 1 << ": Newton-Raphson failed with the load step cut "
          << cuts << " time(s) (newton.max_cuts = " << ns.max_cuts << ", sub-step = " << fraction
          << " of the nominal load step"
          << (elastic_retry ? ", the frozen AEO and then the elastic operator (tangent."
                              "elastic_on_aeo_failure)"
                            : "")
          << "): " << rep.failure;
      if (ns.accept_unconverged && rep.usable)
        msg << "; its best FNORM/RNORM " << rep.force_ratio
            << " is beyond what accept_unconverged may take "
            << "(newton.accept_limit = " << ns.accept_limit
            << " x tol_force = " << ns.accept_limit * ns.tol_force << ")";
      msg << ". Try: raise newton.max_iterations (now " << ns.max_iterations
          << ") or newton.max_cuts, reduce load_step, set material.trial_start \"last_iterate\" "
             "(a DEM material) and newton.predictor \"previous_step\", set newton.refresh_on_stall "
             "(5 in the standard and paper presets), change tangent.operator (docs/solver.md); "
          << (ns.accept_unconverged
                  ? "or raise newton.accept_limit (0 = no limit)."
                  : "newton.accept_unconverged would accept and flag such steps (for exploration "
                    "only: such a step is not a solution).");
      throw SimulationError(msg.str());
    }
    if (!redone && redo && redo(rep, sol)) {
      if (on_attempt) on_attempt(rep, fraction, AttemptOutcome::Unfrozen);
      redone = true;
      elastic_retry = false;  // the redo is the CTO's
      continue;               // the same sub-step again
    }
    if (on_attempt) on_attempt(rep, fraction, AttemptOutcome::Committed);
    commit_step(pb, material, state, sol);
    redone = false;
    const auto t1 = Clock::now();
    SubstepInfo info{fraction, cuts, std::chrono::duration<double>(t1 - t0).count()};
    t0 = t1;
    done += size;
    // A cut is needed where the response turns; once a sub-step converges
    // the next one tries twice the size again.
    if (rep.converged && size < total) size *= 2;
    if (on_substep) on_substep(rep, info);
  }
}

}  // namespace femxdem::fem
