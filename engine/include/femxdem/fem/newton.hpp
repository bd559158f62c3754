#pragma once
// Newton–Raphson for one load step of the updated-Lagrangian problem, from
// the committed state, without committing anything (the caller commits).
//
// Iteration k = 1 linearises at the committed state (Δu = 0, σ = σ_n) and
// applies the prescribed increment on the fixed DOFs through the tangent
// (K_ff δu_f = −R_f − K_fd δu_d), so the material is first evaluated at a
// kinematically smooth predictor rather than with the whole increment in the
// boundary elements (with NewtonSettings::predictor previous_step, the first
// iterate is instead the last step's increment, no operator needed). Later
// iterations correct the free DOFs only. Every residual evaluation goes
// through Material::advance; begin_attempt() opens each attempt (a material
// whose trials continue then starts from its committed state again).
//
// Convergence (paper §2.1), after each correction:
//   FNORM = ‖R‖ on free DOFs (out-of-balance), RNORM = ‖R‖ on fixed DOFs
//   (reactions; if it is 0, ‖f_ext‖ is used), UNORM = ‖δu‖ (this
//   iteration's correction), DNORM = ‖Δu‖ (since the start of the step);
//   converged when FNORM/RNORM ≤ tol_force and UNORM/DNORM ≤ tol_disp
//   (or, with disp_test estimated_error, the distance to the solution that
//   the corrections' contraction predicts ≤ tol_disp·DNORM).
// So a linear problem takes 2 iterations: the second confirms UNORM ≈ 0.
//
// Linear solver: SparseLU (COLAMD ordering). The perturbation CTO and the
// follower-pressure stiffness make the tangent non-symmetric, so a Cholesky
// (LDLᵀ) factorisation would solve the wrong system; LU is exact for all
// operators and deterministic.
//
// The attempt is newton::Attempt (engine/src/fem/newton_attempt.hpp), with
// its predictor, linear solve, stall refresh, take-back and tests in the
// newton_*.hpp files beside it (docs/architecture.md, "The Newton step").
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "femxdem/fem/problem.hpp"
#include "femxdem/fem/second_gradient.hpp"
#include "femxdem/fem/tangent.hpp"
#include "femxdem/settings_table.hpp"

namespace femxdem::fem {

// The first iterate of a step (scene key newton.predictor).
//   tangent        the prescribed increment through the operator (above);
//   previous_step  the last committed step's displacement increment, scaled
//                  so that its fixed DOFs move by this step's prescribed
//                  increment (the tangent predictor for the first step).
// After the peak the deformation pattern of one step is that of the next
// (the band goes on sliding): the previous step's increment is the better
// guess, where the tangent one spreads the increment as the hardening
// operator would. Its first residual then starts smaller, and with trials
// that continue (Material::continues_trials) the VEs in the band are loaded
// from the start in the direction they will end up in.
enum class Predictor { Tangent, PreviousStep };
FEMXDEM_SETTING_CHOICES(Predictor, {Predictor::Tangent, "tangent"},
                        {Predictor::PreviousStep, "previous_step"})

// What the displacement test (newton.disp_test) compares with tol_disp.
//   correction       UNORM/DNORM, the last correction's size (the paper's);
//   estimated_error  the distance to the solution that the corrections'
//                    contraction predicts, ρ/(1 − ρ)·UNORM/DNORM, with ρ the
//                    geometric mean of the last two ratios of successive
//                    corrections after the first iterate (∞ if ρ ≥ 1;
//                    before the third iteration only a correction under
//                    1 % of tol_disp passes).
// A frozen operator stiffer than the softening band (the AEO after the peak)
// converges linearly with ρ ≈ 0.9: its corrections are then a tenth of the
// distance still to go, and UNORM/DNORM ≤ tol_disp stops the step with the
// band under-deformed by up to 10 × tol_disp. For a Newton iteration (ρ
// small) both tests agree.
enum class DispTest { Correction, EstimatedError };
FEMXDEM_SETTING_CHOICES(DispTest, {DispTest::Correction, "correction"},
                        {DispTest::EstimatedError, "estimated_error"})

// When a frozen operator counts as stalled (newton.refresh_on_stall, a
// window of W iterations whose first FNORM/RNORM is r0):
//   last  the last FNORM/RNORM of the window is above 0.9·r0;
//   best  every FNORM/RNORM of the window is above 0.9·r0 (no iterate made
//         10 % of progress).
// After a DEM peak the residual often falls steadily, then a bond breaking
// in a band VE lifts one iterate back to where the window began (a burst);
// "last" reads that as a stall and computes a CTO the frozen operator did
// not need, "best" waits until the window no longer holds the progress
// (docs/solver.md "Stalls or bursts").
enum class StallTest { Last, Best };
FEMXDEM_SETTING_CHOICES(StallTest, {StallTest::Last, "last"}, {StallTest::Best, "best"})

// Whether the FNORM/RNORM values of a window (oldest first; a window of one
// always stalls, as refresh_on_stall = 1 asks) show a stall under the test.
bool stalled_window(std::span<const double> force_ratios, StallTest test);

// The scene keys macro.newton.*, one table (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// Defaults are our choice (the paper gives no values). Why some rows are as
// they are:
//   accept_within: cutting does not lower a noise floor (VE responses that
//     jump when contacts slide or break): FNORM is measured against the total
//     reaction, which a smaller step hardly changes.
//   accept_limit: a CTO gone wrong near the peak once had a sub-step at
//     FNORM/RNORM = 19 accepted.
//   max_correction_ratio: with a noisy operator (DEM perturbation tangents of
//     small VEs) one wild iterate would otherwise ask the VEs for a strain
//     they cannot take.
//   divergence_factor: an attempt growing past max(1, factor × its best
//     ratio) would spend its remaining iterations (each a full round of VE
//     calls) on a diverging iterate; the step cutter takes over instead.
//   final_restarts: with a material whose trials continue
//     (Material::continues_trials), a converged attempt re-runs its final
//     increment from the committed state (begin_attempt, then one evaluation
//     at the same ΔF) and iterates on from it if that is not converged. A
//     continued iterate's VE remembers the path of the iterates (a bond
//     broken by an overshooting iterate stays broken), so two operators that
//     reach the same ΔF commit different VEs; the re-run makes the committed
//     state a function of the committed ΔF and the short tail of corrections
//     after it.
//   restart_check: after an attempt converges (before the caller commits),
//     the converged ΔF of every point is evaluated once more in one ramp
//     from its committed state (Material::evaluate_from_committed) and
//     FNORM/RNORM of that residual is StepReport::restart_force_ratio; with
//     trials that do not continue that is the converged evaluation itself
//     (its ratio, no cost). Off: NaN.
//   refresh_on_stall: after a DEM peak the frozen AEO is far stiffer than a
//     band sliding at its residual strength, and its corrections contract
//     the residual by only 1–3 % per iteration (docs/solver.md). Not a cure
//     for a true softening slope: there a CTO diverges where the stiff
//     frozen operator still contracts, so a refreshed CTO whose corrections
//     raise FNORM/RNORM fifty-fold, trip the divergence test, invert an
//     element, give non-finite norms or make a VE call fail is dropped, the attempt goes back to
//     the iterate it was computed at, VEs included (Material::return_to_mark),
//     and goes on with the frozen operator alone (unit tests on the softening
//     toy).
#define FEMXDEM_NEWTON_SETTINGS(X)                                                               \
  X(double, tol_force, 1e-3, 0, 1, true, "", "FNORM/RNORM tolerance")                            \
  X(double, tol_disp, 1e-3, 0, 1, true, "", "UNORM/DNORM tolerance")                             \
  X(int, max_iterations, 20, 1, 1000, false, "", "per attempt")                                  \
  X(Predictor, predictor, Predictor::Tangent, 0, 0, false, "",                                   \
    "the first iterate of a step: the prescribed increment through the operator, or the last "   \
    "committed step's displacement increment scaled to this step's prescribed one (after the "   \
    "peak the band goes on sliding as it did; [solver.md](solver.md))")                          \
  X(int, max_cuts, 4, 0, 30, false, "", "load-step halvings before giving up")                   \
  X(bool, accept_unconverged, false, 0, 0, false, "",                                            \
    "for exploration only (off in every shipped scene and preset): after the last cut, "         \
    "accept the attempt's best iterate (smallest FNORM/RNORM; the last one with "                \
    "`trial_start` `last_iterate`) and flag the step (`converged = 0` in macro.csv, an "         \
    "orange marker on the explorer's response curve, counted in report.md) instead of "          \
    "stopping")                                                                                  \
  X(double, max_correction_ratio, 0, 0, 1e6, false, "",                                          \
    "if > 0, corrections after the first iteration are scaled down to at most this multiple "    \
    "of the first one (0 = pure Newton)")                                                        \
  X(double, accept_within, 0, 0, 1e6, false, "",                                                 \
    "with `accept_unconverged`: an attempt that used all its iterations without diverging "      \
    "and whose best norms are within this factor of the tolerances is accepted and flagged "     \
    "at once, not cut (cutting does not lower a VE noise floor; 0 = always cut first)")          \
  X(double, accept_limit, 10, 0, 1e6, false, "",                                                 \
    "`accept_unconverged` never commits an iterate whose FNORM/RNORM exceeds accept_limit × "   \
    "tol_force: the run stops with an error naming this key instead (0 = no limit)")             \
  X(double, divergence_factor, 10, 0, 1e12, false, "",                                           \
    "an attempt stops as soon as FNORM/RNORM exceeds max(1, factor × its best so far), and "    \
    "the cutter takes over (0 = never stop early)")                                              \
  X(DispTest, disp_test, DispTest::Correction, 0, 0, false, "",                                  \
    "what the displacement test compares with `tol_disp`: UNORM/DNORM (the paper's), or the "    \
    "distance to the solution that the corrections' contraction predicts, ρ/(1 − "            \
    "ρ)·UNORM/DNORM (ρ from the last two ratios of successive corrections; from the third "   \
    "iteration on). A frozen operator after the peak contracts at ρ ≈ 0.9, so its last "      \
    "correction is a tenth of the distance still to go "                                         \
    "([solver.md](solver.md#the-displacement-test))")                                            \
  X(int, final_restarts, 0, 0, 10, false, "",                                                    \
    "with `material.trial_start: \"last_iterate\"`: how many times a converged attempt "         \
    "re-runs its final ΔF from the committed VE (one evaluation, logged as `restart` in "       \
    "`--newton-log`) and, if that is not converged, iterates on from it; measures and "          \
    "removes the iterate path's memory ([solver.md](solver.md#path-memory))")                    \
  X(bool, restart_check, false, 0, 0, false, "",                                                 \
    "a diagnostic of the path error: after each step converges, the converged ΔF of every "     \
    "point is re-run in one ramp from its committed VE and FNORM/RNORM of that residual is "     \
    "written as `restart_force_ratio` in macro.csv (its cost in `restart_ve_calls`, "            \
    "`restart_dem_steps`, not in `ve_calls`, `dem_steps`); it changes nothing committed "        \
    "(every other column and gauss.csv stay byte-identical). With `trial_start: "                \
    "\"committed\"` the re-run is the converged evaluation (the same ratio, no cost). Over "     \
    "MPI ranks too. On in `cgm1`, `cgm2`, `cgm3`, `cgm2-fine` and the `paper` preset, off in "   \
    "`teaching` and `standard` ([solver.md](solver.md#the-path-error-measured))")                \
  X(int, refresh_on_stall, 0, 0, 100, false, "",                                                 \
    "if > 0: with a frozen operator (AEO, elastic), an attempt whose FNORM/RNORM has fallen "    \
    "by less than 10 % over this many iterations computes one perturbation CTO at its "          \
    "current iterate (logged as `cto_refresh` in `--newton-log`; the iterations after it, "      \
    "and macro.csv's `operator` of a sub-step that ends with it, read `cto`) and corrects "      \
    "with it from then on, refreshed at the next stall (modified Newton: 5 VE trials per "       \
    "point per stall). After a DEM peak the frozen AEO contracts by only 1–3 % per iteration " \
    "where the band slides at its residual strength "                                            \
    "([solver.md](solver.md#stalls-after-the-peak-a-cto-where-the-aeo-stalls)); on a true "      \
    "softening slope (negative tangent) a CTO diverges, which the stiff AEO does not: a "        \
    "refreshed CTO whose corrections raise FNORM/RNORM fifty-fold, trip the divergence test "    \
    "(`divergence_factor`), invert an element or ask a VE for a strain it cannot take (a "       \
    "runaway overlap: `material_error` on the `taken_back` row) is dropped and its iterates "    \
    "taken back, VEs included "                                                                  \
    "(`taken_back` in the log), and the attempt goes on from the iterate it was computed at "    \
    "with the frozen operator alone. Shipped: 5 in every preset and the paper-fidelity "         \
    "scenes (cgm1, cgm2, cgm3, cgm2-fine); `teaching` too, without which cgm2-teaching "         \
    "stopped on 5 of 45 packings "                                                               \
    "([solver.md](solver.md#the-teaching-preset-over-45-packings-refresh_on_stall-and-a-third-"  \
    "cut-as-in-standard-and-paper))")                                                            \
  X(StallTest, stall_test, StallTest::Last, 0, 0, false, "",                                     \
    "what `refresh_on_stall` counts as a stall over its window of W iterations whose first "     \
    "FNORM/RNORM is r0: `last`, the last value above 0.9·r0; `best`, every value above "        \
    "0.9·r0 (no iterate made 10 % of progress). After a DEM peak a bond breaking in a band "    \
    "VE often lifts one iterate back to r0 after steady progress (a burst): `last` refreshes "   \
    "there, `best` waits "                                                                       \
    "([solver.md](solver.md#stalls-or-bursts-which-iterates-the-refresh-fires-on)). Opt-in; "    \
    "the presets use `last`")

struct NewtonSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_NEWTON_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
};

// The table's ranges (InputError naming the key macro.newton.* and its
// range): for settings made in code; the scene reader checks them itself.
void validate(const NewtonSettings& s);

struct IterationNorms {
  Operator op = Operator::Cto;  // operator used for this iteration's correction
  double fnorm = 0, rnorm = 0, unorm = 0, dnorm = 0;
  double force_ratio = 0, disp_ratio = 0;  // FNORM/RNORM, UNORM/DNORM
  double disp_error = 0;   // what the displacement test compared (NewtonSettings::disp_test)
  bool restart = false;    // a re-run of the increment from the committed state (final_restarts)
  bool refreshed = false;  // a CTO was computed for this correction (refresh_on_stall)
  // This iterate diverged under a refreshed CTO and was taken back: the next
  // correction starts from the iterate the CTO was computed at (refresh_on_stall).
  bool returned = false;
  // This iterate's VE call failed (SimulationError) under a refreshed CTO:
  // it was taken back instead of ending the attempt (refresh_on_stall).
  bool material_failed = false;
  // What the iteration cost: its material calls (a refreshed CTO's included)
  // and its wall time, measured (so the one field that differs between runs).
  std::int64_t ve_calls = 0, dem_steps = 0;
  double wall_s = 0;
};

// Why an attempt did not converge; StepReport::failure says it in words. The
// Newton log's `reason` column (failure_kind_name) tells a cut by divergence
// from one whose iterations ran out, or one a VE or the mesh ended.
enum class FailureKind {
  None,             // converged
  SingularTangent,  // the linear solve failed
  InvertedElement,  // a correction made det F <= 0 at a Gauss point
  NonFiniteNorms,
  MaterialError,  // the material threw (a VE that cannot be evaluated)
  Diverging,      // NewtonSettings::divergence_factor
  MaxIterations,  // used all max_iterations
};
const char* failure_kind_name(FailureKind k);

struct StepReport {
  bool converged = false;
  int iterations = 0;                                             // linear solves
  Operator op = Operator::Cto;                                    // operator of the last iteration
  double force_ratio = std::numeric_limits<double>::quiet_NaN();  // final
  double disp_ratio = std::numeric_limits<double>::quiet_NaN();
  double disp_error = std::numeric_limits<double>::quiet_NaN();  // IterationNorms::disp_error
  std::vector<IterationNorms> history;
  std::string failure;  // why it did not converge (empty if it did)
  FailureKind failure_kind = FailureKind::None;
  bool usable = false;  // the last iterate is finite and evaluated
  // NewtonSettings::restart_check: FNORM/RNORM of the converged ΔF re-run in
  // one ramp from the committed state (NaN when off or not converged), and
  // what that evaluation cost (not in the history's costs nor the
  // material's work_counters()).
  double restart_force_ratio = std::numeric_limits<double>::quiet_NaN();
  Material::WorkCounters restart_cost;
};

// The last iterate of a converged attempt; of an unconverged one, the iterate
// with the smallest FNORM/RNORM (the one accept_unconverged commits).
struct StepSolution {
  Eigen::VectorXd du;        // [dofs] Δu since x_n [m]
  std::vector<Mat2> dF;      // [points] ΔF = ∂Δu/∂x_n
  std::vector<Mat2> sigma;   // [points] trial Cauchy stress at dF [Pa]
  Eigen::VectorXd residual;  // [dofs] f_int − f_ext (+ the second gradient's u rows, if any)
  // With a second-gradient part (SgCoupling): [Δv | Δλ] since x_n, in the
  // order of SgLayout without its u block; empty otherwise.
  Eigen::VectorXd dsg;
};

// The local second-gradient part of a problem (second_gradient.hpp,
// docs/second-gradient.md) as the Newton sees it: K_sg over the [u | v | λ]
// numbering of layout, and the committed [u | v | λ]. v and λ are all
// free. Its residual K_sg·(q_n + Δq) adds to the u rows of the
// first-gradient residual and makes the v and λ rows, which are linear:
// every correction solves them to round-off, so FNORM/RNORM and the
// displacement test stay on the u rows.
struct SgCoupling {
  const SgLayout* layout = nullptr;
  const Eigen::SparseMatrix<double>* K = nullptr;
  Eigen::VectorXd committed;  // [layout.dof_count()] q_n
  // The full second-gradient residual K_sg·(q_n + [Δu | dsg]).
  Eigen::VectorXd residual(const Eigen::VectorXd& du, const Eigen::VectorXd& dsg) const;
};

// The coupling of a problem with a second-gradient part at its committed
// state (q_n = [state.u | state.sg]); the problem must have that part.
SgCoupling sg_coupling(const Problem& pb, const FemState& state);

// du_fixed: the prescribed increment of each fixed DOF, in the order of
// problem.fixed_dofs. Numerical trouble (material SimulationError, inverted
// Gauss point, singular tangent, non-finite norms) ends the attempt with
// converged = false and the reason in failure.
StepReport newton_solve_step(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                             const TangentSettings& ts, TangentState& tangent, Material& material,
                             const FemState& state, const Eigen::VectorXd& du_fixed,
                             StepSolution& sol);

// The same with a second-gradient part (sg not null): sol.dsg carries the
// increments of v and λ. With Problem::second_gradient set, sg must be
// sg_coupling(pb, state) (state.residual then holds the second gradient's u
// rows already, and commit_step adds sol.dsg to state.sg); without it the
// caller keeps v and λ and commits them itself (the verification tests).
StepReport newton_solve_step(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                             const TangentSettings& ts, TangentState& tangent, Material& material,
                             const FemState& state, const Eigen::VectorXd& du_fixed,
                             StepSolution& sol, const SgCoupling* sg);

// Accepts a solved step: x_{n+1} = x_n + Δu, u += Δu, material commit,
// committed stresses and residual/reactions refreshed, step counter + 1.
// With Problem::second_gradient: also [v | λ] += sol.dsg, and the residual
// includes the second gradient's u rows at the new committed state (so the
// reactions, and macro.csv's axial force, are the whole model's).
void commit_step(const Problem& pb, Material& material, FemState& state, const StepSolution& sol);

}  // namespace femxdem::fem
