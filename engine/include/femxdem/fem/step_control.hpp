#pragma once
// Load stepping with cuts. One nominal load step (a prescribed increment of
// the fixed DOFs) is tried whole; if Newton fails, the step size is halved
// and the attempt restarts from the committed state (materials are only ever
// trial-evaluated, so nothing needs restoring). Sub-steps that converge are
// committed one by one; after each converged sub-step the size doubles again
// (never past what is left of the nominal step), so one hard sub-step does
// not make the rest of the step small; the next nominal step starts again at
// full size. After max_cuts halvings a failure throws SimulationError, unless
// accept_unconverged is set: then the attempt's best iterate (smallest
// FNORM/RNORM) is committed and reported with converged = false. A
// non-converged step is never accepted silently.
#include <functional>

#include "femxdem/fem/newton.hpp"

namespace femxdem::fem {

struct SubstepInfo {
  double fraction = 1;  // this sub-step's share of the nominal load step
  int cuts = 0;         // halvings in effect (fraction = 2^−cuts)
  double wall_s = 0;    // wall time since the previous committed sub-step [s]
};

// Called after each committed sub-step (state and material already updated).
using SubstepCallback = std::function<void(const StepReport&, const SubstepInfo&)>;

// Called after every Newton attempt, committed or not (diagnostics: the
// iteration norms of cut attempts appear nowhere else).
enum class AttemptOutcome { Committed, Cut, ToAeo, ToElastic, ToFullCto, Unfrozen, Failed };
using AttemptCallback = std::function<void(const StepReport&, double fraction, AttemptOutcome)>;
// How an attempt ended, as the newton log and the explorer name it: "cut",
// "to_aeo", "to_elastic", "to_full_cto", "unfrozen", "failed", and for a committed one "converged"
// or "flagged" (accepted unconverged, newton.accept_unconverged).
const char* attempt_outcome_name(AttemptOutcome o, bool converged);

// Called with a solved sub-step before it is committed; returning true
// solves the same sub-step again instead (at most once per sub-step; the
// callback changes what the next attempt does, e.g. unfreeze_on_climb, and
// the attempt is logged as AttemptOutcome::Unfrozen).
using RedoCheck = std::function<bool(const StepReport&, const StepSolution&)>;

void advance_load_step(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                       const TangentSettings& ts, TangentState& tangent, Material& material,
                       FemState& state, const Eigen::VectorXd& du_fixed,
                       const SubstepCallback& on_substep, const AttemptCallback& on_attempt = {},
                       const RedoCheck& redo = {});

}  // namespace femxdem::fem
