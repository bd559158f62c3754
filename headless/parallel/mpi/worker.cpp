// A worker rank (ranks.hpp): computes the VEs of the Gauss points it owns
// for rank 0, which sends it commands (wire.hpp). It holds a MacroRun of the
// same scene only for its material: the same VE model, driver and points as
// rank 0's, the committed VEs of its own points pushed from rank 0 and then
// kept here, trial after trial, commit after commit; rank 0 gets their
// summaries at each commit and a VE itself only when it asks (Fetch).
#include <mpi.h>
#include <omp.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "../ranks.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/run/macro_run.hpp"
#include "wire.hpp"

namespace femxdem::cli {
namespace {

using mpi::Command;

// Test hooks (tests/cli/mpi.sh), read once: a VE call of this Gauss point
// fails as a bug would (FEMXDEM_TEST_FAIL_POINT=p), or this rank is killed
// by SIGKILL at its first batch (FEMXDEM_TEST_KILL_RANK=r).
int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : -1;
}

class Worker {
 public:
  Worker(int rank, int ranks)
      : rank_(rank),
        ranks_(ranks),
        fail_point_(env_int("FEMXDEM_TEST_FAIL_POINT")),
        kill_rank_(env_int("FEMXDEM_TEST_KILL_RANK")) {}

  // Until Quit.
  void serve() {
    for (;;) {
      const std::string msg = mpi::receive_bytes(0, mpi::kCommandTag);
      CheckpointReader r(msg.data(), msg.size(), "MPI message");
      const auto cmd = static_cast<Command>(r.u8());
      apply_iterate_ops(r);
      switch (cmd) {
        case Command::Open:
          open(r);
          break;
        case Command::Push:
          push(r);
          break;
        case Command::Own:
          own(r);
          break;
        case Command::Batch:
          batch(r);
          break;
        case Command::Commit:
          commit(r);
          break;
        case Command::Fetch:
          fetch(r);
          break;
        case Command::Continue:
          if (dem_) dem_->set_continue_trials(r.boolean());
          break;
        case Command::Close:
          dem_ = nullptr;
          run_.reset();
          break;
        case Command::Quit:
          return;
        default:
          throw std::runtime_error("unknown MPI command " + std::to_string(int(cmd)));
      }
    }
  }

 private:
  // The iterate changes rank 0 made since its last command (wire.hpp).
  void apply_iterate_ops(CheckpointReader& r) {
    const std::uint64_t n = r.u64();
    for (std::uint64_t i = 0; i < n; ++i) {
      const auto op = static_cast<mpi::IterateOp>(r.u8());
      if (!dem_) continue;
      switch (op) {
        case mpi::IterateOp::BeginAttempt:
          dem_->begin_attempt();
          break;
        case mpi::IterateOp::Mark:
          dem_->mark_iterate();
          break;
        case mpi::IterateOp::ReturnToMark:
          dem_->return_to_mark();
          break;
        default:
          throw std::runtime_error("MPI message: unknown iterate change " +
                                   std::to_string(static_cast<int>(op)));
      }
    }
  }

  void open(CheckpointReader& r) {
    LoadedScene loaded;
    loaded.json = nlohmann::json::parse(r.str());
    loaded.name = r.str();
    loaded.where = r.str();
    loaded.folder = r.str();
    omp_set_num_threads(static_cast<int>(r.u32()));
    dem::VeState prepared;
    dem::load_ve_state(r, prepared);
    MacroRunStart start;
    start.prepared = &prepared;
    run_ = std::make_unique<MacroRun>(loaded, start);
    dem_ = run_->dem_material();
    if (!dem_) throw std::runtime_error("MPI Open of a scene without VEs");
    const auto n = static_cast<std::size_t>(run_->dem_view()->point_count());
    std::vector<std::uint8_t> local(n, 0);
    for (std::size_t p = 0; p < n; ++p)
      local[p] = mpi::cyclic_owner(static_cast<int>(p), ranks_) == rank_ ? 1 : 0;
    mine_ = local;
    dem_->set_local_points(std::move(local));
  }

  void push(CheckpointReader& r) {
    const std::uint64_t n = r.u64();
    for (std::uint64_t i = 0; i < n; ++i) {
      const int p = r.i32();
      dem::VeState st;
      dem::load_ve_state(r, st);
      dem_->set_committed(p, std::move(st));
    }
  }

  // A new partition: the points this rank owns from now on, then (as Push)
  // the committed VEs of those it did not own before.
  void own(CheckpointReader& r) {
    std::vector<std::uint8_t> local(static_cast<std::size_t>(run_->dem_view()->point_count()), 0);
    const std::uint64_t n = r.u64();
    for (std::uint64_t i = 0; i < n; ++i) local[static_cast<std::size_t>(r.i32())] = 1;
    mine_ = local;
    dem_->set_local_points(std::move(local));
    push(r);
  }

  void batch(CheckpointReader& r) {
    if (kill_rank_ == rank_) std::raise(SIGKILL);
    const auto mode = static_cast<mpi::BatchMode>(r.u8());
    if (mode != mpi::BatchMode::Trial && mode != mpi::BatchMode::Advance &&
        mode != mpi::BatchMode::FromCommitted)
      throw std::runtime_error("MPI batch of an unknown mode");
    const std::uint64_t n = r.u64();
    std::vector<fem::TrialRequest> requests(n);
    for (auto& q : requests) {
      q.point = r.i32();
      r.matrix(q.dF);
    }
    std::vector<Mat2> sigma(n, Mat2::Zero());
    std::vector<DemMaterialStats> stats(n);
    std::vector<std::exception_ptr> errors(n);
    const auto t0 = std::chrono::steady_clock::now();
    if (mode == mpi::BatchMode::FromCommitted)
      dem_->run_local_from_committed(requests, sigma, stats, errors);
    else
      dem_->run_local(requests, mode == mpi::BatchMode::Advance, sigma, stats, errors);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CheckpointWriter w;
    w.f64(seconds);
    w.u64(n);
    for (std::size_t k = 0; k < n; ++k) {
      std::string what;
      mpi::Failure kind = mpi::failure_of(errors[k], what);
      if (requests[k].point == fail_point_) {
        kind = mpi::Failure::Other;
        what = "injected failure (FEMXDEM_TEST_FAIL_POINT)";
      }
      w.matrix(sigma[k]);
      w.i64(stats[k].dem_steps);
      w.boolean(stats[k].capped_calls != 0);
      w.u8(static_cast<std::uint8_t>(kind));
      if (kind != mpi::Failure::None) w.str(what);
    }
    mpi::send_bytes(0, mpi::kAnswerTag, w.bytes());
  }

  void commit(CheckpointReader& r) {
    const bool want_paths = r.boolean();
    const std::uint64_t n = r.u64();
    std::vector<Mat2> dF(static_cast<std::size_t>(run_->dem_view()->point_count()), Mat2::Zero());
    std::vector<int> points(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      points[i] = r.i32();
      r.matrix(dF[static_cast<std::size_t>(points[i])]);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<VePath> paths = dem_->commit_local(dF);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CheckpointWriter w;
    w.f64(seconds);
    w.u64(n);
    for (const int p : points) {
      w.i32(p);
      if (want_paths) w.matrices(paths[static_cast<std::size_t>(p)]);
      mpi::write_summary(w, dem_->summary(p));  // the VE itself stays here
    }
    mpi::send_bytes(0, mpi::kAnswerTag, w.bytes());
  }

  // Rank 0 reads these points' committed VEs (an output, a checkpoint, a
  // move to another rank): copies, the VEs stay here.
  void fetch(CheckpointReader& r) {
    const std::uint64_t n = r.u64();
    CheckpointWriter w;
    w.u64(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const int p = r.i32();
      if (p < 0 || p >= run_->dem_view()->point_count() || !mine_[static_cast<std::size_t>(p)])
        throw std::runtime_error("MPI Fetch of point " + std::to_string(p) + ", not this rank's");
      w.i32(p);
      dem::save_ve_state(w, dem_->committed(p));
    }
    mpi::send_bytes(0, mpi::kAnswerTag, w.bytes());
  }

  int rank_, ranks_;
  int fail_point_, kill_rank_;
  std::unique_ptr<MacroRun> run_;
  VeDistributionWorker* dem_ = nullptr;  // the material, as a worker computes its points
  std::vector<std::uint8_t> mine_;       // [point] this rank's
};

}  // namespace

int Ranks::serve() {
  // Nothing a worker meets may leave it waiting while rank 0 waits for it:
  // any failure outside a VE call (those go back to rank 0) ends the job.
  try {
    Worker(rank_, size_).serve();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem: rank %d: error: %s\n", rank_, e.what());
  } catch (...) {
    std::fprintf(stderr, "femxdem: rank %d: unknown error\n", rank_);
  }
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 3);
  return 3;
}

}  // namespace femxdem::cli
