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
#include "femxdem/settings_table.hpp"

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
//               a sub-step whose q/σ3 rises above the level it froze at
//               (the running maximum then) by more than confirm_drop of it
//               unfreezes the operator and is solved again on the CTO
//               before it is committed (unfreeze_on_climb), so no committed
//               step climbs on an operator frozen below its peak; the AEO
//               freezes anew once the new peak is confirmed.
// A DEM run's q dips and recovers before its true peak (a bond breaking in
// one VE): first_drop freezes at the dip and the true peak is then climbed
// on the frozen operator (docs/solver.md).
enum class FreezeRule { FirstDrop, Confirmed };
FEMXDEM_SETTING_CHOICES(FreezeRule, {FreezeRule::FirstDrop, "first_drop"},
                        {FreezeRule::Confirmed, "confirmed"})
// How often the perturbation CTO is computed within a Newton attempt (scene
// key tangent.cto_update):
//   every_iteration  at every iteration (the paper's eq. 3 at each iterate);
//   per_attempt      once, at the attempt's first solve, then reused (a
//                    modified Newton: no perturbation calls after it);
//   broyden          once, then updated at every later iterate by the good
//                    Broyden rank-one update of each point's own tangent from
//                    the change of its ΔF and σ between iterates
//                    (C += (Δσ − CΔF)ΔFᵀ/|ΔF|², a secant at no VE cost).
// Once per descent: a final_restarts re-run computes its own. Only the
// computed CTOs are averaged into the AEO. A hardening attempt that fails
// on such an operator is retried with every_iteration for the rest of the
// load step (advance_load_step, "to_full_cto" in the Newton log) before any
// AEO freeze or cut. A held CTO is not a frozen operator to refresh_on_stall
// (the stall refresh serves the AEO and the elastic operator). A cheaper
// operator is paid for in iterations: docs/performance.md measures both.
enum class CtoUpdate { EveryIteration, PerAttempt, Broyden };
FEMXDEM_SETTING_CHOICES(CtoUpdate, {CtoUpdate::EveryIteration, "every_iteration"},
                        {CtoUpdate::PerAttempt, "per_attempt"}, {CtoUpdate::Broyden, "broyden"})
enum class TangentStrategy { CtoThenAeo, Cto, Aeo, Elastic, Analytic };
FEMXDEM_SETTING_CHOICES(TangentStrategy, {TangentStrategy::CtoThenAeo, "cto_aeo"},
                        {TangentStrategy::Cto, "cto"}, {TangentStrategy::Aeo, "aeo"},
                        {TangentStrategy::Elastic, "elastic"},
                        {TangentStrategy::Analytic, "analytic"})

const char* operator_name(Operator op);  // "cto", "aeo", "elastic", "analytic"

// The scene keys macro.tangent.*, one table (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// (operator_ is the key "operator", the strategy above). Why some rows are as
// they are:
//   aeo_on_cto_failure: near the peak a VE's perturbation tangent can lose
//     all meaning (a point at the onset of softening, a bond about to
//     break): the paper's switch at the first drop of q comes one step too
//     late for it.
//   elastic_on_aeo_failure: for a DEM VE the elastic operator is its
//     contact-stiffness operator, stiffer than any tangent of the VE, where
//     the AEO, averaged over many soft CTOs near the peak, can be too soft
//     and overshoot; a refresh_on_stall CTO still comes where that stalls.
//   reuse_base: the base then lacks the further relaxation each perturbed
//     call gets, which the CTO reads as stiffness; docs/performance.md
//     measures what that costs and saves.
#define FEMXDEM_TANGENT_SETTINGS(X)                                                                          \
  X(TangentStrategy, operator_, TangentStrategy::CtoThenAeo, 0, 0, false, "",                                \
    "cto_aeo is the paper's: perturbation CTO while hardening, the per-point average of the "                \
    "hardening CTOs (AEO) frozen from the first drop of q on; elastic = the material's "                     \
    "elastic operator (for a VE: the contact-stiffness operator (1/A)Σ(kn·n⊗n + kt·t⊗t)·ℓ⊗ℓ, " \
    "as YADE's FEMxDEM)")                                                                                    \
  X(double, epsilon, 1e-6, 0, 0.01, true, "", "ε of the perturbation (eq. 3)")                               \
  X(double, peak_drop, 0, 0, 0.999, false, "",                                                               \
    "`cto_aeo`: the peak (where the AEO freezes) is the first converged step whose q/σ3 is "                \
    "below the largest value so far by more than this fraction of it; 0 = any drop below the "               \
    "previous step. A dip smaller than it does not freeze the AEO, a slow decline adds up. 0 "               \
    "everywhere in `assets/`; 0.01 converges a calibrated run that 0 stops "                                 \
    "([solver.md](solver.md#the-aeo-frozen-at-a-dip))")                                                      \
  X(FreezeRule, freeze, FreezeRule::FirstDrop, 0, 0, false, "",                                              \
    "`cto_aeo`: when the AEO freezes. `first_drop` (the paper's switch read as the first "                   \
    "drop, `peak_drop`; the teaching and standard presets'); `confirmed` (the paper preset's and "           \
    "cgm1-3's): only once q/σ3 has stayed below its running maximum by "                                    \
    "more than `confirm_drop` of it for `confirm_steps` steps in a row (the CTO serves until "               \
    "then; the AEO is the mean of the CTOs up to the maximum's step), and a frozen operator "                \
    "whose q/σ3 climbs above the level it froze at by more than `confirm_drop` is unfrozen and "            \
    "that sub-step solved again on the CTO before it is committed (`unfrozen` in the Newton "                \
    "log; frozen anew at the confirmed new peak); `aeo_frozen` in macro.csv "                                \
    "records it ([solver.md](solver.md#the-frozen-operator-at-the-true-peak))")                              \
  X(double, confirm_drop, 0.01, 0, 0.5, false, "",                                                           \
    "`freeze: \"confirmed\"`: the relative drop below the running maximum of q/σ3 that "                    \
    "counts, and the relative rise above the frozen level that unfreezes")                                   \
  X(int, confirm_steps, 2, 1, 1000, false, "",                                                               \
    "`freeze: \"confirmed\"`: how many committed steps in a row below the maximum confirm "                  \
    "the peak")                                                                                              \
  X(bool, aeo_on_cto_failure, true, 0, 0, false, "",                                                         \
    "cto_aeo: an attempt that does not converge with the CTO freezes the AEO at once (mean "                 \
    "of the CTOs of the converged hardening sub-steps so far) and is retried at the same "                   \
    "size with it; near the peak a VE's perturbation tangent can be meaningless before q has "               \
    "dropped. Only converged sub-steps' CTOs enter the AEO")                                                 \
  X(bool, elastic_on_aeo_failure, true, 0, 0, false, "",                                                     \
    "cto_aeo, the AEO frozen: a sub-step that does not converge with the AEO even at the "                   \
    "smallest cut (where the run would stop) is tried once more, same size, with the "                       \
    "material's elastic operator (a DEM VE's contact-stiffness operator, stiffer than any of "               \
    "its tangents), which then serves the rest of that load step; the Newton log names the "                 \
    "attempt `to_elastic`. Runs that converge without it are unchanged. Where the AEO froze "                \
    "at a dip before the true peak, it is too soft for the re-hardening VEs and diverges at "                \
    "every cut "                                                                                             \
    "([solver.md](solver.md#the-aeo-frozen-at-a-dip-the-elastic-operator-as-the-last-resort))")              \
  X(bool, reuse_base, false, 0, 0, false, "",                                                                \
    "with `material.trial_start: \"last_iterate\"`: the CTO at an evaluated iterate takes "                  \
    "the iterate's own stress as its unperturbed base instead of running the iterate again "                 \
    "with a zero correction (4 VE calls per point per CTO, not 5; the refreshed CTO of "                     \
    "`refresh_on_stall` keeps its base call). The base then lacks the further relaxation "                   \
    "each perturbed call gets, which the CTO reads as stiffness: measured in "                               \
    "[performance.md](performance.md#cheaper-tangents-the-cto-without-its-base-call); off in "               \
    "every shipped scene and preset")                                                                        \
  X(CtoUpdate, cto_update, CtoUpdate::EveryIteration, 0, 0, false, "",                                       \
    "how often a Newton attempt computes the perturbation CTO: `every_iteration` (eq. 3 at "                 \
    "every iterate); `per_attempt` (once per descent, at its first solve, then reused); "                    \
    "`broyden` (once, then each point's tangent updated at every later iterate by the good "                 \
    "Broyden rank-one update from its own change of ΔF and σ, skipped where |ΔF| < `epsilon`, at "        \
    "no VE cost). Only computed CTOs enter the AEO; an attempt that fails on a held or updated "             \
    "CTO is retried with `every_iteration` for the rest of the load step (`to_full_cto` in the "             \
    "Newton log) before any AEO freeze or cut; `refresh_on_stall` is unaffected. Measured in "               \
    "[performance.md](performance.md#cheaper-tangents-one-cto-per-attempt-or-a-broyden-update); "            \
    "`every_iteration` in every shipped scene and preset")

struct TangentSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_TANGENT_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
};

// The table's ranges (InputError naming the key macro.tangent.* and its range).
void validate(const TangentSettings& s);

// Whether q (q/σ3 of the step just converged) marks the peak after the
// values of the steps before it: below their largest by more than
// peak_drop of it. Before the first drop q has only risen, so with
// peak_drop = 0 this is any drop below the previous step; with peak_drop > 0
// a dip smaller than it does not count, and a slow decline adds up.
bool below_peak(std::span<const double> q_before, double q, double peak_drop);

// The good Broyden update of one point's tangent: C += (Δσ − C·ΔF)ΔFᵀ/|ΔF|²
// with ΔF = dF_new − dF_old, Δσ = σ_new − σ_old (both in pair_index order), so
// that C·ΔF = Δσ afterwards and C is unchanged on directions normal to ΔF.
// No change when |ΔF| < min_step (a point the iterate barely moved: a DEM
// VE's stress carries a relaxation noise that does not shrink with ΔF, and
// Δσ/|ΔF| would blow it up; the CTO's own ε is the resolution), nor when
// the update would leave C non-finite.
void broyden_update(Tangent4& C, const Mat2& dF_old, const Mat2& sigma_old, const Mat2& dF_new,
                    const Mat2& sigma_new, double min_step);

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
// froze at (see FreezeRule; reached only where the step could not be redone,
// unfreeze_on_climb).
void end_step_confirmed(const TangentSettings& s, TangentState& t, double q, bool converged);

// FreezeRule::Confirmed, before a sub-step solved on the frozen operator is
// committed with q/σ3 = q: if q climbs above the level the AEO froze at by
// more than confirm_drop of it, that level was no peak. Unfreezes (the CTO
// serves again; the CTOs of the dip count as hardening) and returns true: the
// caller solves the sub-step again on the CTO instead of committing it, so no
// committed step climbs on an operator frozen below its peak.
bool unfreeze_on_climb(const TangentSettings& s, TangentState& t, double q);

// aeo_on_cto_failure: freezes the AEO now if the strategy is cto_aeo, it is
// not frozen yet and there are hardening CTOs to average. Returns whether it
// froze (the caller then retries the attempt).
bool freeze_aeo_after_cto_failure(const TangentSettings& s, TangentState& t);

}  // namespace femxdem::fem
