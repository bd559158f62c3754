#pragma once
// Which material operator C = ∂σ/∂F the Newton iterations use (paper §2.1,
// eqs. 1–3), and the state needed to build the Auxiliary Elastic Operator.
//
// Operators (names written in macro.csv):
//   cto       forward-difference perturbation of eq. (3) at the current ΔF:
//             C_ijkl = [σ_ij(ΔF + ε E_kl) − σ_ij(ΔF)]/ε, E_kl the unit tensor
//             with a 1 in position kl: 5 material evaluations per Gauss point
//             (the unperturbed one is shared with the residual when the
//             iterate has been evaluated already).
//   aeo       a frozen per-point operator (below).
//   elastic   the material's elastic operator from the committed state.
//   analytic  the material's exact ∂σ/∂ΔF at the current ΔF.
//
// Strategies (scene key tangent.operator):
//   cto_aeo   the paper: CTO while hardening; from the peak on the AEO, frozen.
//             AEO of a point = arithmetic mean of all CTOs of that point (one
//             per Newton iteration) over the converged steps of the hardening
//             regime. The peak is the first converged step whose q/σ3 is
//             below the largest value so far by more than peak_drop of it (0:
//             any drop below the previous step); that step's own CTOs are not
//             averaged in. Each Gauss point has
//             its own AEO (the VEs drift apart once deformation localises).
//   cto, elastic, analytic   that operator throughout.
//   aeo       the AEO from the start: the CTO of the first Newton iteration of
//             the first step, frozen for the whole run.
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "femxdem/fem/material.hpp"

namespace femxdem::fem {

enum class Operator { Cto, Aeo, Elastic, Analytic };

// When cto_aeo freezes the AEO (scene key tangent.freeze):
//   first_drop  at the first converged step below the largest q/σ3 so far
//               (by more than peak_drop of it): the paper's switch at the
//               peak, read as the first drop;
//   confirmed   only once q/σ3 has stayed below its running maximum by more
//               than confirm_drop of it for confirm_steps steps in a row
//               (the CTO serves until then); the AEO is the mean of the CTOs
//               up to the step of that maximum (those of the dip after it
//               are not averaged in, unless q climbs past it again). Frozen,
//               a step whose q/σ3 rises above the level it froze at (the
//               running maximum then) by more than confirm_drop of it
//               unfreezes the operator: the CTO serves again, and the AEO
//               freezes anew once the new peak is confirmed.
// A DEM run's q dips and recovers before its true peak (a bond breaking in
// one VE): first_drop freezes at the dip and the true peak is then climbed
// on the frozen operator (docs/solver.md).
enum class FreezeRule { FirstDrop, Confirmed };
const char* freeze_rule_name(FreezeRule r);  // "first_drop", "confirmed"
enum class TangentStrategy { CtoThenAeo, Cto, Aeo, Elastic, Analytic };

const char* operator_name(Operator op);        // "cto", "aeo", "elastic", "analytic"
const char* strategy_name(TangentStrategy s);  // "cto_aeo", "cto", "aeo", "elastic", "analytic"
TangentStrategy parse_strategy(const std::string& s);  // InputError on anything else

struct TangentSettings {
  TangentStrategy strategy = TangentStrategy::CtoThenAeo;
  double epsilon = 1e-6;  // perturbation ε of eq. (3) on ΔF components, in (0, 0.01]
  double peak_drop =
      0.0;  // relative drop of q/σ3 below its largest value that marks the peak, in [0, 1)
  // cto_aeo: an attempt that does not converge with the CTO freezes the AEO
  // at once (the mean of the hardening CTOs so far) and is retried, same
  // size, with it. Near the peak a VE's perturbation tangent can lose all
  // meaning (a point at the onset of softening, a bond about to break): the
  // paper's switch at the first drop of q comes one step too late for it.
  bool aeo_on_cto_failure = true;
  // cto_aeo, the frozen AEO: a sub-step that does not converge with it at the
  // smallest cut (where the run would stop) is tried once more, same size,
  // with the material's elastic operator, which then serves the rest of the
  // load step (for a DEM VE its contact-stiffness operator, stiffer than any
  // tangent of the VE, where the AEO, averaged over many soft CTOs near the
  // peak, can be too soft and overshoot); a refresh_on_stall CTO still comes
  // where that stalls. Runs that converge without it are unchanged.
  bool elastic_on_aeo_failure = true;
  // A material whose trials continue from the last iterate (DEM,
  // trial_start "last_iterate"): the CTO at an evaluated iterate takes the
  // iterate's own stress as its unperturbed base instead of running the
  // iterate again with a zero correction (4 VE calls per point, not 5). The
  // base then lacks the further relaxation each perturbed call gets, which
  // the CTO reads as stiffness; docs/performance.md measures what that costs
  // and saves. Off: the base runs beside the perturbations.
  bool reuse_base = false;
  FreezeRule freeze = FreezeRule::FirstDrop;
  double confirm_drop = 0.01;  // confirmed: relative drop below the running maximum, [0, 0.5]
  int confirm_steps = 2;       // confirmed: steps in a row below it, [1, 1000]
};

void validate(const TangentSettings& s);

// Whether q (q/σ3 of the step just converged) marks the peak after the
// values of the steps before it: below their largest by more than
// peak_drop of it. Before the first drop q has only risen, so with
// peak_drop = 0 this is any drop below the previous step; with peak_drop > 0
// a dip smaller than it does not count, and a slow decline adds up.
bool below_peak(std::span<const double> q_before, double q, double peak_drop);

// Checks that the material provides what the strategy needs (InputError).
void check_material_supports(const TangentSettings& s, const Material& m);

struct TangentState {
  bool frozen = false;                  // the AEO is in use from now on
  std::vector<Tangent4> aeo;            // [points] the frozen AEO (once frozen)
  std::vector<Tangent4> hardening_sum;  // [points] Σ CTO over converged hardening steps
  long hardening_count = 0;             // number of CTOs in hardening_sum
  std::vector<Tangent4> attempt_sum;    // [points] Σ CTO of the current step attempt
  long attempt_count = 0;
  // FreezeRule::Confirmed: the running maximum of q/σ3 over the committed
  // steps (−∞ before the first), the steps in a row below it by more than
  // confirm_drop, the CTOs of the steps since it (averaged in only if q
  // climbs past it), and the level the AEO froze at (the running maximum
  // then; also set by the first_drop rule and aeo_on_cto_failure).
  double q_max = -std::numeric_limits<double>::infinity();
  int steps_below = 0;
  std::vector<Tangent4> pending_sum;
  long pending_count = 0;
  double frozen_level = std::numeric_limits<double>::quiet_NaN();
};

TangentState make_tangent_state(int points);

// The operator the next iteration uses.
Operator current_operator(const TangentSettings& s, const TangentState& t);

// Computes C at every point for the iterate dF (one per point). base_sigma is
// the unperturbed trial stress at dF, or empty if the iterate has not been
// evaluated (then the CTO runs the 5th evaluation itself). Records CTOs in
// the attempt sum; in strategy aeo, freezes the first CTO.
void compute_operator(const TangentSettings& s, TangentState& t, Material& m,
                      std::span<const Mat2> dF, std::span<const Mat2> base_sigma,
                      std::vector<Tangent4>& C);

// The CTO alone (eq. 3), for tests and for compute_operator.
void perturbation_cto(Material& m, std::span<const Mat2> dF, std::span<const Mat2> base_sigma,
                      double epsilon, std::vector<Tangent4>& C);

// A new attempt at a step starts: forget the CTOs of a failed attempt.
void begin_attempt(TangentState& t);

// A sub-step was committed; peak_passed says whether q dropped. Only the
// CTOs of a converged sub-step count towards the AEO: those of an accepted
// unconverged one (accept_unconverged) are not a tangent of the material.
void end_step(const TangentSettings& s, TangentState& t, bool peak_passed, bool converged);

// FreezeRule::Confirmed, in place of end_step: a sub-step was committed with
// q/σ3 = q. Updates the running maximum and the CTO sums, freezes the AEO
// once the peak is confirmed, and unfreezes it if q climbs past the level it
// froze at (see FreezeRule).
void end_step_confirmed(const TangentSettings& s, TangentState& t, double q, bool converged);

// aeo_on_cto_failure: freezes the AEO now if the strategy is cto_aeo, it is
// not frozen yet and there are hardening CTOs to average. Returns whether it
// froze (the caller then retries the attempt).
bool freeze_aeo_after_cto_failure(const TangentSettings& s, TangentState& t);

}  // namespace femxdem::fem
