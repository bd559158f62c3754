#pragma once
// Where a DemMaterial's VE calls run when not all of them run in this
// process: an interface, so the engine holds no MPI (the MPI implementation
// is headless/parallel/mpi/, docs/performance.md "Over MPI ranks").
//
// A point that is not local has its trials, iterates and committed VE
// computed and kept where it lives: only its requests (point, ΔF) go out,
// and its stresses come back. At a commit only its VeSummary (what the
// material reads of a committed VE at every step) and the path that made it
// come back; the committed VE itself comes back, bit-exact, only when this
// process reads it (fetch: an output that draws or writes VEs, a checkpoint,
// the distribution's end) or when it moves to another process (rebalance).
// So whatever reads the material here reads what a serial run would.
#include <array>
#include <cstdint>
#include <exception>
#include <span>

#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem {

// The answer to one request computed elsewhere.
struct RemoteAnswer {
  Mat2 sigma = Mat2::Zero();
  std::int64_t dem_steps = 0;
  bool capped = false;
  std::exception_ptr error;  // the request's failure; the material rethrows in request order
};

// What the material reads of a point's committed VE between commits, computed
// where the VE lives by the same code as here (summary_of,
// coupling/committed_ve_store.hpp), so the bits are the same: its stress
// (committed_stress), its output scalars (committed_scalars), its
// contact-stiffness operator (elastic_operator) and its contact normals
// (committed_normals, fabric.csv).
struct VeSummary {
  Mat2 stress = Mat2::Zero();
  std::array<double, 9> scalars{};  // in DemMaterial::scalar_names() order
  fem::Tangent4 elastic = fem::Tangent4::Zero();
  std::array<int, 36> normals{};
};

class VeDistribution {
 public:
  virtual ~VeDistribution() = default;
  // Whether point p's VE is computed in this process.
  virtual bool local(int point) const = 0;
  // Sends `requests` (of points not local) to where they are computed, as
  // trial() (advance = false) or advance() of the material would run them,
  // and returns at once: the local requests are computed meanwhile.
  virtual void start(std::span<const fem::TrialRequest> requests, bool advance) = 0;
  // As start(), but every request runs from its point's committed VE and
  // nothing of it is kept where it ran (fem::Material::evaluate_from_committed,
  // newton.restart_check); finish() collects it the same way. By default
  // refused (InputError naming the key).
  virtual void start_from_committed(std::span<const fem::TrialRequest> /*requests*/) {
    throw InputError(
        "macro.newton.restart_check: this distribution of the VEs cannot re-run them from their "
        "committed states (set it false or run on one rank)");
  }
  // Waits for the answers of the last start(), answers[i] for its requests[i].
  virtual void finish(std::span<RemoteAnswer> answers) = 0;
  // A new Newton attempt: the remote iterates are forgotten.
  virtual void begin_attempt() = 0;
  // fem::Material::mark_iterate and return_to_mark, where the remote points'
  // iterates live; in the order they are called, before the next batch.
  virtual void mark_iterate() = 0;
  virtual void return_to_mark() = 0;
  // Commits every point not local with dF[p] where it lives, which keeps its
  // new committed VE; fills summaries[p] and, unless `paths` is empty,
  // paths[p] with the increments that made it.
  virtual void commit(std::span<const Mat2> dF, std::span<VeSummary> summaries,
                      std::span<VePath> paths) = 0;
  // Copies the committed VE of each of `points` (none local) from where it
  // lives into committed[p], bit-exact; in one exchange for all of them.
  virtual void fetch(std::span<const int> points, std::span<dem::VeState> committed) = 0;
  // Makes committed[p] the committed VE of every point not local where it
  // lives (after allocate() or a checkpoint's load()); trials are forgotten.
  virtual void push(std::span<const dem::VeState> committed) = 0;
  // DemMaterial::set_continue_trials, where the remote points live.
  virtual void set_continue_trials(bool on) = 0;
  // Between steps, right after commit(): may move points between processes
  // (local() changes), given what each point cost in the step just
  // committed (`dem_steps`: DEM steps over all its VE calls, the same in
  // every run, so the partition is too). committed[p] is the material's copy,
  // current unless away[p]; a point it moves that is away is fetched first
  // (committed[p] filled, away[p] cleared) and sent on from there. True if
  // local() changed.
  virtual bool rebalance(std::span<const std::int64_t> dem_steps, std::span<dem::VeState> committed,
                         std::span<std::uint8_t> away) = 0;
  // A local VE call's failure as the run reports it (the MPI ranks name the
  // rank and the Gauss point); by default unchanged.
  virtual std::exception_ptr local_failure(int /*point*/, std::exception_ptr e) const { return e; }
  // Called before each local VE call, from any of the material's threads;
  // may throw to fail that call (the MPI test hook FEMXDEM_TEST_FAIL_POINT).
  virtual void before_local_call(int /*point*/) const {}
};

}  // namespace femxdem
