#pragma once
// Where a DemMaterial's VE calls run when not all of them run in this
// process: an interface, so the engine holds no MPI (the MPI implementation
// is headless/mpi/, docs/performance.md "Over MPI ranks").
//
// The material keeps, as in a serial run, a copy of every point's committed
// VE (outputs, checkpoints, views and recorders read it unchanged). A point
// that is not local has its trials and iterates computed and kept where it
// lives: only its requests (point, ΔF) go out, and its stresses come back;
// at each commit its new committed VE and the path that made it come back,
// bit-exact, so the copy here is the one a serial run would hold.
#include <cstdint>
#include <exception>
#include <span>

#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/dem/state.hpp"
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

class VeDistribution {
 public:
  virtual ~VeDistribution() = default;
  // Whether point p's VE is computed in this process.
  virtual bool local(int point) const = 0;
  // Sends `requests` (of points not local) to where they are computed, as
  // trial() (advance = false) or advance() of the material would run them,
  // and returns at once: the local requests are computed meanwhile.
  virtual void start(std::span<const fem::TrialRequest> requests, bool advance) = 0;
  // Waits for the answers of the last start(), answers[i] for its requests[i].
  virtual void finish(std::span<RemoteAnswer> answers) = 0;
  // A new Newton attempt: the remote iterates are forgotten.
  virtual void begin_attempt() = 0;
  // Commits every point not local with dF[p] where it lives; fills its
  // committed[p] and paths[p] with the new committed VE and its path.
  virtual void commit(std::span<const Mat2> dF, std::span<dem::VeState> committed,
                      std::span<VePath> paths) = 0;
  // Makes committed[p] the committed VE of every point not local where it
  // lives (after allocate() or a checkpoint's load()); trials are forgotten.
  virtual void push(std::span<const dem::VeState> committed) = 0;
  // DemMaterial::set_continue_trials, where the remote points live.
  virtual void set_continue_trials(bool on) = 0;
  // Between steps, right after commit(): may move points between processes
  // (local() changes), given what each point cost in the step just
  // committed (`dem_steps`: DEM steps over all its VE calls, the same in
  // every run, so the partition is too) and every committed VE to send
  // along. True if local() changed.
  virtual bool rebalance(std::span<const std::int64_t> dem_steps,
                         std::span<const dem::VeState> committed) = 0;
  // A local VE call's failure as the run reports it (the MPI ranks name the
  // rank and the Gauss point); by default unchanged.
  virtual std::exception_ptr local_failure(int /*point*/, std::exception_ptr e) const { return e; }
  // Called before each local VE call, from any of the material's threads;
  // may throw to fail that call (the MPI test hook FEMXDEM_TEST_FAIL_POINT).
  virtual void before_local_call(int /*point*/) const {}
};

}  // namespace femxdem
