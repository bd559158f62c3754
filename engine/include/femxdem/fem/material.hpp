#pragma once
// The material-point interface: what the macro solver asks of whatever
// computes the stress at a Gauss point (a DEM Volume Element, or a closed-form
// law for tests). It is shaped for an expensive, stateful point:
//
//  * The material owns the committed state of every Gauss point. The solver
//    never copies or restores it; it only asks for *trials* and *commits*.
//  * trial() evaluates stresses for a whole batch of (point, ΔF) requests from
//    the committed states, without changing them. The same point may appear
//    several times in a batch (the 4 perturbations of the CTO), and the same
//    request may be sent again in a later iteration: every request starts from
//    the committed state (or, for a material whose trials continue, from the
//    attempt's last iterate: advance() below), so re-running gives the same
//    answer.
//  * commit() is called once per converged macro step, with the ΔF of every
//    point. The call just before it is always an advance() (by default a
//    trial() batch with exactly one request per point, in point order) with
//    bitwise the same ΔF (the last residual evaluation), so an
//    implementation may keep the end
//    states of such a batch and swap them in instead of recomputing.
//
// Kinematics: ΔF = ∂Δu/∂x_n, the gradient of the displacement since the last
// committed configuration x_n with respect to x_n, so F_step = I + ΔF and a
// DEM cell is deformed as h ← (I + ΔF)·h_committed (docs/model.md §2). Stress is
// Cauchy, tension positive, on the current configuration, in-plane 2×2.
//
// Threads and determinism: the solver sends all requests of an evaluation in
// one call so an implementation can run them with OpenMP (static schedule),
// each request writing only its own output slot. Results must be
// bit-identical for any thread count and any order of requests.
//
// Errors: an inadmissible ΔF (e.g. det(I + ΔF) ≤ 0) may throw
// SimulationError; the solver then counts the Newton attempt as failed and
// cuts the load step. Anything else must be reported, never absorbed.
#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "femxdem/linalg.hpp"

namespace femxdem {
class CheckpointWriter;
class CheckpointReader;
namespace dem {
class VeSource;  // the only DEM name the FEM knows: an interface, never included here
}
}  // namespace femxdem

namespace femxdem::fem {

// A fourth-order 2D tensor as a 4×4 matrix: T(2i + j, 2k + l) = T_ijkl with
// 0-based i, j, k, l; rows/columns 0, 1, 2, 3 are the paper's 11, 12, 21, 22.
// For material tangents T_ijkl = ∂σ_ij/∂ΔF_kl (eq. 1: C = ∂σ/∂F).
using Tangent4 = Eigen::Matrix4d;
constexpr int pair_index(int i, int j) {
  return 2 * i + j;
}

// What the solver tells a material about each Gauss point, once.
struct PointInfo {
  int element = 0;         // 0-based element index (files use element + 1)
  int gp = 0;              // local Gauss point 0 … 3 (q8.hpp order)
  Vec2 x0 = Vec2::Zero();  // initial position [m]
  bool weak = false;       // inside the imperfection element: the material applies
                           // its own, documented weakening (e.g. E·weak_factor)
};

struct TrialRequest {
  int point = 0;           // global Gauss-point index p = 4·element + gp
  Mat2 dF = Mat2::Zero();  // ΔF = ∂Δu/∂x_n (dimensionless)
};

// One request per point, in point order: {p, dF[p]}.
std::vector<TrialRequest> point_requests(std::span<const Mat2> dF);

class Material {
 public:
  virtual ~Material() = default;

  // Short name for logs and files, e.g. "linear_elastic".
  virtual std::string name() const = 0;

  // Called once before anything else, one entry per Gauss point in point
  // order. Creates every committed state (for a DEM VE: a copy of the
  // prepared VE, weakened if info.weak).
  virtual void allocate(const std::vector<PointInfo>& points) = 0;

  // sigma[r] = Cauchy stress after applying requests[r].dF to the committed
  // state of point requests[r].point. sigma.size() == requests.size().
  virtual void trial(std::span<const TrialRequest> requests, std::span<Mat2> sigma) = 0;

  // Trials that leave no trace, between steps (after a commit, before the
  // next attempt): sigma[r] as trial() gives it from the committed states,
  // but the calls are not counted in work_counters() (macro.csv's work
  // columns stay those of the solver) and their end states are not kept for
  // a commit. For probing the committed state (fem/bifurcation.hpp). The
  // default is trial(), for materials that keep and count nothing.
  virtual void probe(std::span<const TrialRequest> requests, std::span<Mat2> sigma) {
    trial(requests, sigma);
  }

  // Makes the state after dF[p] the committed state of every point p
  // (dF.size() == number of points).
  virtual void commit(std::span<const Mat2> dF) = 0;

  // Newton attempts (newton.hpp). begin_attempt() opens one; advance()
  // evaluates its next iterate, one ΔF per point in point order, and is
  // how the solver asks for every residual evaluation (trial() is left to
  // the perturbations of the CTO). The default advance() is a trial().
  //
  // A material whose trials *continue* (continues_trials() true) keeps the
  // state each point reached at the attempt's last iterate: later advance()
  // and trial() calls of the same attempt start from that state and apply
  // only the correction (I + ΔF)(I + ΔF_last)⁻¹, not the whole increment
  // from the committed state; begin_attempt() forgets the iterates. A DEM
  // VE after its peak answers a re-run of the whole increment with a
  // slightly different ΔF chaotically (docs/solver.md): continuing makes
  // the answer to a small correction small. The committed state then
  // depends on the path of the iterates (all within one load step), and an
  // earlier iterate cannot be recomputed: the solver commits the last one.
  virtual bool continues_trials() const { return false; }
  virtual void begin_attempt() {}
  virtual void advance(std::span<const Mat2> dF, std::span<Mat2> sigma);
  // Taking iterates back, within one attempt. mark_iterate() remembers the
  // state every point has at the attempt's current iterate (the committed
  // state before its first advance()); return_to_mark() makes that the
  // current iterate again, as if the advance() calls since had never run.
  // The solver uses them where corrections diverged (a refreshed CTO on a
  // softening band, newton.hpp refresh_on_stall): a continued VE remembers
  // the bonds an overshooting iterate broke, and going back only in the
  // displacements would keep them broken. begin_attempt() forgets the mark.
  // A material whose trials do not continue has nothing to remember (every
  // evaluation starts from the committed state): the defaults do nothing
  // for it, and refuse (SimulationError) for one that continues without
  // implementing them.
  virtual void mark_iterate();
  virtual void return_to_mark();

  // Cauchy stress of the committed states, one per point. Before the first
  // commit this is the initial stress (for a prepared VE: isotropic −σ3·I).
  virtual void committed_stress(std::span<Mat2> sigma) const = 0;

  // Optional: exact ∂σ/∂ΔF at each request (the "analytic" operator).
  virtual bool has_analytic_tangent() const { return false; }
  virtual void analytic_tangent(std::span<const TrialRequest> requests, std::span<Tangent4> C);

  // Optional: an elastic operator from the committed state, one per point
  // (the "elastic" operator; for a DEM VE a contact-stiffness operator).
  // Work done since the run began, for materials that count it (the DEM
  // coupling); macro.csv reports it per step. Zero for closed-form laws.
  struct WorkCounters {
    std::int64_t ve_calls = 0;      // VE increments computed
    std::int64_t dem_steps = 0;     // DEM steps in those increments
    std::int64_t relax_capped = 0;  // increments whose VE was not at rest when relaxation ended
    std::int64_t ve_skipped = 0;    // point evaluations answered without a DEM run
  };
  virtual WorkCounters work_counters() const { return {}; }

  // The stress every point reaches when dF[p] is applied in one ramp from
  // its committed state (the paper's incremental problem), leaving the
  // attempt exactly as it was: its iterate, its mark and the trials a
  // commit looks in. For a material whose trials continue this is not the
  // stress of the attempt's iterate at the same ΔF (that one remembers the
  // path of the iterates): newton.restart_check measures the difference.
  // Returns what the evaluation cost; an implementation does not count it in
  // work_counters() (a diagnostic must not change what a step reports). The
  // default runs trial() for a material whose trials do not continue (every
  // trial starts from the committed state; its cost is then counted in both,
  // and the solver never asks: such a material's re-run is its converged
  // evaluation) and refuses (SimulationError) for one that continues without
  // implementing this.
  virtual WorkCounters evaluate_from_committed(std::span<const Mat2> dF, std::span<Mat2> sigma);

  virtual bool has_elastic_operator() const { return false; }
  virtual void elastic_operator(std::span<Tangent4> C) const;

  // Optional per-point scalars of the committed state for output: column
  // names, and the values of one point (out.size() == scalar_names().size()).
  virtual std::vector<std::string> scalar_names() const { return {}; }
  virtual void committed_scalars(int point, std::span<double> out) const;

  // Checkpoint and restart (run/checkpoint.hpp, docs/checkpoint.md): save()
  // writes the committed state of every point (and any counters that reach
  // the output), bit-exact; load() reads it back into a material built from
  // the same scene and allocate()d for the same points, after which trials
  // and commits give bit-identical results to the material that was saved.
  // Only called between steps (after a commit, never between trial and
  // commit). The default throws InputError("material X cannot be
  // checkpointed").
  virtual void save(CheckpointWriter& w) const;
  virtual void load(CheckpointReader& r);

  // The material's Volume Elements, one per point, if it has any (the DEM
  // coupling); null for the closed-form laws. Views and recorders read VEs
  // through this instead of casting to the concrete material.
  virtual const dem::VeSource* ve_source() const { return nullptr; }

  // A flag another thread may raise to abandon the step in progress
  // (run/macro_run.hpp: MacroRun::request_stop, e.g. the explorer's window
  // closing during a long step). A material whose calls are long checks it
  // between its units of work (DemMaterial: before each VE call) and throws
  // RunStopped; the committed state is left as it was. Null = never stops.
  void set_stop_flag(const std::atomic<bool>* flag) { stop_flag_ = flag; }

 protected:
  bool stop_requested() const {
    return stop_flag_ != nullptr && stop_flag_->load(std::memory_order_relaxed);
  }

 private:
  const std::atomic<bool>* stop_flag_ = nullptr;
};

}  // namespace femxdem::fem
