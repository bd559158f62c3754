// Rank 0's side of the distribution (ranks.hpp): a VeDistribution
// (coupling/ve_distribution.hpp) whose remote points are the workers', cyclic
// at first, then by cost (ranks.hpp: Balance). Rank 0 sends every rank its
// command at once and computes its own share of a batch between start() and
// finish(); the answers are read as they arrive, each into the slots of its
// requests, so nothing the solver sees depends on which rank answered first.
// A worker keeps its points' committed VEs: a commit brings back only their
// VeSummary and paths, a VE itself only when rank 0 reads it (fetch) or
// moves it to another rank (rebalance, through rank 0).
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../ranks.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/coupling/ve_distribution.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/run/macro_run.hpp"
#include "partition.hpp"
#include "wire.hpp"

namespace femxdem::cli {
namespace {

using Clock = std::chrono::steady_clock;
using mpi::Command;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class MpiDistribution final : public VeDistribution, public Distribution {
 public:
  MpiDistribution(MacroRun& run, int ranks, Balance balance)
      : dem_(*run.dem_material()),
        ranks_(ranks),
        points_(run.dem_view()->point_count()),
        owners_(std::min(ranks, points_)),
        balance_(balance),
        rotate_(test_rotate()),
        fail_point_(test_fail_point()),
        owner_(static_cast<std::size_t>(points_)),
        iterate_ops_(static_cast<std::size_t>(ranks)),
        busy_(static_cast<std::size_t>(ranks), 0.0),
        step_busy_(static_cast<std::size_t>(ranks), 0.0),
        batch_busy_(static_cast<std::size_t>(ranks), 0.0) {
    for (int p = 0; p < points_; ++p)
      owner_[static_cast<std::size_t>(p)] = mpi::cyclic_owner(p, ranks_);
    const LoadedScene& loaded = run.loaded();
    to_workers([&](int r) {
      CheckpointWriter w = header(Command::Open, r);
      w.str(loaded.json.dump());
      w.str(loaded.name);
      w.str(loaded.where);
      w.str(loaded.folder);
      w.u32(static_cast<std::uint32_t>(omp_get_max_threads()));
      dem::save_ve_state(w, run.dem_view()->prepared());  // each worker opens the run with it
      return w.bytes();
    });
    const mpi::Traffic before = mpi::traffic();
    dem_.set_distribution(this);  // pushes every worker's committed VEs
    push_bytes_ = mpi::traffic().bytes - before.bytes;
  }

  ~MpiDistribution() override {
    // The material goes on alone: it takes back the VEs the workers hold.
    try {
      dem_.set_distribution(nullptr);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "femxdem: warning: the workers' VEs did not come back: %s\n", e.what());
    }
    to_workers([&](int r) { return header(Command::Close, r).bytes(); });
    write_times();
  }

  bool local(int point) const override { return owner_[static_cast<std::size_t>(point)] == 0; }

  void start(std::span<const fem::TrialRequest> requests, bool advance) override {
    send_batch(requests, advance ? mpi::BatchMode::Advance : mpi::BatchMode::Trial);
  }

  void start_from_committed(std::span<const fem::TrialRequest> requests) override {
    send_batch(requests, mpi::BatchMode::FromCommitted);
  }

  void send_batch(std::span<const fem::TrialRequest> requests, mpi::BatchMode mode) {
    const mpi::Traffic before = mpi::traffic();
    const auto t0 = Clock::now();
    slots_.assign(static_cast<std::size_t>(owners_), {});
    points_of_.assign(requests.size(), 0);
    for (std::size_t i = 0; i < requests.size(); ++i) {
      points_of_[i] = requests[i].point;
      slots_[static_cast<std::size_t>(owner_[static_cast<std::size_t>(requests[i].point)])]
          .push_back(i);
    }
    for (int r = 1; r < owners_; ++r) {
      const auto& mine = slots_[static_cast<std::size_t>(r)];
      if (mine.empty()) continue;
      CheckpointWriter w = header(Command::Batch, r);
      w.u8(static_cast<std::uint8_t>(mode));
      w.u64(mine.size());
      for (const std::size_t i : mine) {
        w.i32(requests[i].point);
        w.matrix(requests[i].dF);
      }
      pending_.send(r, mpi::kCommandTag, w.bytes());
    }
    ++batches_;
    batch_bytes_ += mpi::traffic().bytes - before.bytes;
    batch_messages_ += mpi::traffic().messages - before.messages;
    local_start_ = Clock::now();
    send_s_ += std::chrono::duration<double>(local_start_ - t0).count();
  }

  void finish(std::span<RemoteAnswer> answers) override {
    std::fill(batch_busy_.begin(), batch_busy_.end(), 0.0);
    add_busy(0, seconds_since(local_start_));  // rank 0 computed its own share meanwhile
    const mpi::Traffic before = mpi::traffic();
    const auto t0 = Clock::now();
    std::vector<int> asked;
    for (int r = 1; r < owners_; ++r)
      if (!slots_[static_cast<std::size_t>(r)].empty()) asked.push_back(r);
    answers_from(asked, "MPI answer", [&](int r, CheckpointReader& in) {
      const auto& mine = slots_[static_cast<std::size_t>(r)];
      add_busy(r, in.f64());
      if (in.u64() != mine.size())
        throw std::runtime_error("rank " + std::to_string(r) + " answered another batch");
      for (const std::size_t i : mine) {
        RemoteAnswer& a = answers[i];
        in.matrix(a.sigma);
        a.dem_steps = in.i64();
        a.capped = in.boolean();
        const auto kind = static_cast<mpi::Failure>(in.u8());
        if (kind == mpi::Failure::Simulation) ++simulation_errors_;
        if (kind != mpi::Failure::None)
          a.error = mpi::rethrowable(kind, in.str(), r, points_of_[i]);
      }
    });
    pending_.wait();  // every request was received: its worker answered
    wait_s_ += seconds_since(t0);
    // Every batch ends when its slowest rank does: what the others wait.
    double max_s = 0, sum_s = 0;
    for (int r = 0; r < owners_; ++r) {
      max_s = std::max(max_s, batch_busy_[static_cast<std::size_t>(r)]);
      sum_s += batch_busy_[static_cast<std::size_t>(r)];
    }
    batch_max_s_ += max_s;
    batch_mean_s_ += sum_s / owners_;
    batch_bytes_ += mpi::traffic().bytes - before.bytes;
    batch_messages_ += mpi::traffic().messages - before.messages;
  }

  // Told with the next message each worker gets: no message of their own.
  void begin_attempt() override {
    for (auto& ops : iterate_ops_) ops.assign(1, mpi::IterateOp::BeginAttempt);  // forgets the rest
  }
  void mark_iterate() override {
    for (auto& ops : iterate_ops_) ops.push_back(mpi::IterateOp::Mark);
  }
  void return_to_mark() override {
    for (auto& ops : iterate_ops_) ops.push_back(mpi::IterateOp::ReturnToMark);
  }

  void commit(std::span<const Mat2> dF, std::span<VeSummary> summaries,
              std::span<VePath> paths) override {
    const mpi::Traffic before = mpi::traffic();
    const auto t0 = Clock::now();
    const bool want_paths = !paths.empty();
    const std::vector<int> workers = to_workers([&](int r) {
      const std::vector<int> mine = points_of(r);
      CheckpointWriter w = header(Command::Commit, r);
      w.boolean(want_paths);
      w.u64(mine.size());
      for (const int p : mine) {
        w.i32(p);
        w.matrix(dF[static_cast<std::size_t>(p)]);
      }
      return w.bytes();
    });
    answers_from(workers, "MPI commit", [&](int r, CheckpointReader& in) {
      add_busy(r, in.f64());
      const std::uint64_t n = in.u64();
      for (std::uint64_t i = 0; i < n; ++i) {
        const auto p = static_cast<std::size_t>(in.i32());
        if (p >= owner_.size() || owner_[p] != r)
          throw std::runtime_error("rank " + std::to_string(r) + " committed another's point");
        if (want_paths) in.matrices(paths[p]);
        mpi::read_summary(in, summaries[p]);
      }
    });
    commit_s_ += seconds_since(t0);
    commit_bytes_ += mpi::traffic().bytes - before.bytes;
    commit_messages_ += mpi::traffic().messages - before.messages;
    ++commits_;
    step_rows_.push_back(step_busy_);
    std::fill(step_busy_.begin(), step_busy_.end(), 0.0);
  }

  bool rebalance(std::span<const std::int64_t> dem_steps, std::span<dem::VeState> committed,
                 std::span<std::uint8_t> away) override {
    cost_rows_.emplace_back(dem_steps.begin(), dem_steps.end());
    cost_owners_.push_back(owner_);
    if (balance_ != Balance::Cost || owners_ < 2) return false;
    std::vector<int> next = mpi::cost_partition(dem_steps, owners_);
    // Moving VEs costs their bytes: only for a gain of more than a tenth.
    bool worth = 10 * mpi::slowest_share(dem_steps, next, owners_) <
                 9 * mpi::slowest_share(dem_steps, owner_, owners_);
    if (rotate_) {  // the test hook: every point to the next rank, every step
      for (std::size_t p = 0; p < next.size(); ++p) next[p] = (owner_[p] + 1) % owners_;
      worth = true;
    }
    if (!worth || next == owner_) return false;
    const mpi::Traffic before = mpi::traffic();
    // The VEs that change rank come to rank 0 from their old one first (the
    // workers only talk to rank 0), then go on to their new one.
    std::vector<int> leaving;
    for (int p = 0; p < points_; ++p)
      if (next[static_cast<std::size_t>(p)] != owner_[static_cast<std::size_t>(p)] &&
          away[static_cast<std::size_t>(p)])
        leaving.push_back(p);
    fetch(leaving, committed);
    for (const int p : leaving) away[static_cast<std::size_t>(p)] = 0;
    to_workers([&](int r) {
      CheckpointWriter w = header(Command::Own, r);
      std::vector<int> mine, gained;
      for (int p = 0; p < points_; ++p) {
        if (next[static_cast<std::size_t>(p)] != r) continue;
        mine.push_back(p);
        if (owner_[static_cast<std::size_t>(p)] != r) gained.push_back(p);
      }
      w.u64(mine.size());
      for (const int p : mine) w.i32(p);
      w.u64(gained.size());
      for (const int p : gained) {
        w.i32(p);
        dem::save_ve_state(w, committed[static_cast<std::size_t>(p)]);
      }
      moved_ves_ += static_cast<std::int64_t>(gained.size());
      return w.bytes();
    });
    owner_ = std::move(next);
    ++rebalances_;
    rebalance_bytes_ += mpi::traffic().bytes - before.bytes;
    return true;
  }

  void fetch(std::span<const int> points, std::span<dem::VeState> committed) override {
    if (points.empty()) return;
    const mpi::Traffic before = mpi::traffic();
    const auto t0 = Clock::now();
    std::vector<std::vector<int>> wanted(static_cast<std::size_t>(owners_));
    for (const int p : points) {
      const int r = owner_[static_cast<std::size_t>(p)];
      if (r == 0) throw std::logic_error("MPI fetch of rank 0's own point " + std::to_string(p));
      wanted[static_cast<std::size_t>(r)].push_back(p);
    }
    const std::vector<int> asked = to_workers([&](int r) {
      const auto& mine = wanted[static_cast<std::size_t>(r)];
      if (mine.empty()) return std::string();
      CheckpointWriter w = header(Command::Fetch, r);
      w.u64(mine.size());
      for (const int p : mine) w.i32(p);
      return w.bytes();
    });
    answers_from(asked, "MPI fetch", [&](int r, CheckpointReader& in) {
      const auto& mine = wanted[static_cast<std::size_t>(r)];
      if (in.u64() != mine.size())
        throw std::runtime_error("rank " + std::to_string(r) + " sent other VEs");
      for (const int p : mine) {
        if (in.i32() != p)
          throw std::runtime_error("rank " + std::to_string(r) + " sent other VEs");
        dem::load_ve_state(in, committed[static_cast<std::size_t>(p)]);
      }
    });
    ++fetches_;
    fetched_ves_ += static_cast<std::int64_t>(points.size());
    fetch_s_ += seconds_since(t0);
    fetch_bytes_ += mpi::traffic().bytes - before.bytes;
    fetch_messages_ += mpi::traffic().messages - before.messages;
  }

  void push(std::span<const dem::VeState> committed) override {
    to_workers([&](int r) {
      const std::vector<int> mine = points_of(r);
      CheckpointWriter w = header(Command::Push, r);
      w.u64(mine.size());
      for (const int p : mine) {
        w.i32(p);
        dem::save_ve_state(w, committed[static_cast<std::size_t>(p)]);
      }
      return w.bytes();
    });
  }

  std::exception_ptr local_failure(int point, std::exception_ptr e) const override {
    try {
      std::rethrow_exception(e);
    } catch (const RunStopped&) {
      return e;  // not a failure
    } catch (...) {
    }
    std::string what;
    const mpi::Failure kind = mpi::failure_of(e, what);
    // A SimulationError stays word for word (a Newton cut, as on one process).
    return kind == mpi::Failure::Simulation ? e : mpi::rethrowable(kind, what, 0, point);
  }

  void before_local_call(int point) const override {
    if (point == fail_point_)
      throw std::runtime_error("injected failure (FEMXDEM_TEST_FAIL_POINT)");
  }

  void set_continue_trials(bool on) override {
    to_workers([&](int r) {
      CheckpointWriter w = header(Command::Continue, r);
      w.boolean(on);
      return w.bytes();
    });
  }

  std::string summary() const override {
    double max_busy = 0, sum_busy = 0;
    for (int r = 0; r < owners_; ++r) {
      max_busy = std::max(max_busy, busy_[static_cast<std::size_t>(r)]);
      sum_busy += busy_[static_cast<std::size_t>(r)];
    }
    const double mean_busy = owners_ > 0 ? sum_busy / owners_ : 0;
    std::ostringstream s;
    s.precision(3);
    s << "mpi: " << ranks_ << " ranks (" << owners_ << " with Gauss points, "
      << (balance_ == Balance::Cost ? "cyclic, then by cost" : "cyclic") << "), " << batches_
      << " VE batches, " << commits_ << " commits, " << rebalances_ << " re-partitions ("
      << moved_ves_ << " VEs moved, " << rebalance_bytes_ << " bytes)\n";
    s << "mpi: VE batches: " << batch_messages_ << " messages, " << batch_bytes_ << " bytes ("
      << (batches_ ? double(batch_bytes_) / batches_ : 0) << " bytes/batch); " << simulation_errors_
      << " VE calls on workers ended in a SimulationError (a Newton cut, as on one process)\n";
    s << "mpi: commits: " << commit_messages_ << " messages, " << commit_bytes_ << " bytes ("
      << (commits_ ? double(commit_bytes_) / commits_ : 0)
      << " bytes/commit: ΔF out, VE summaries and paths back), " << commit_s_ << " s\n";
    s << "mpi: VEs to rank 0: " << fetched_ves_ << " in " << fetches_
      << " fetches (outputs of VEs, checkpoints, moves, the end), " << fetch_messages_
      << " messages, " << fetch_bytes_ << " bytes, " << fetch_s_
      << " s; start push: " << push_bytes_ << " bytes\n";
    s << "mpi: VE time per rank: max " << max_busy << " s, mean " << mean_busy << " s (max/mean "
      << (mean_busy > 0 ? max_busy / mean_busy : 1)
      << "); batch by batch, the slowest rank's VE time " << batch_max_s_ << " s against the mean "
      << batch_mean_s_ << " s (" << (batch_mean_s_ > 0 ? batch_max_s_ / batch_mean_s_ : 1)
      << "); rank 0 waited " << wait_s_ << " s for answers, sent batches in " << send_s_
      << " s, and spent "
      << seconds_since(opened_) - busy_[0] - wait_s_ - send_s_ - commit_s_ - fetch_s_
      << " s outside VE calls and messages (FEM, outputs)";
    return s.str();
  }

 private:
  CheckpointWriter header(Command c, int rank) {
    CheckpointWriter w;
    w.u8(static_cast<std::uint8_t>(c));
    auto& ops = iterate_ops_[static_cast<std::size_t>(rank)];
    w.u64(ops.size());
    for (const mpi::IterateOp op : ops) w.u8(static_cast<std::uint8_t>(op));
    ops.clear();
    return w;
  }

  void add_busy(int rank, double s) {
    busy_[static_cast<std::size_t>(rank)] += s;
    step_busy_[static_cast<std::size_t>(rank)] += s;
    batch_busy_[static_cast<std::size_t>(rank)] += s;
  }

  // Sends each worker with points the command command(r) returns (none if
  // empty), all at once (MPI_Isend), and waits until they are sent; returns
  // the ranks sent to, in rank order.
  template <class Make>
  std::vector<int> to_workers(Make command) {
    mpi::PendingSends sends;
    std::vector<int> sent;
    for (int r = 1; r < owners_; ++r) {
      std::string bytes = command(r);
      if (bytes.empty()) continue;
      sends.send(r, mpi::kCommandTag, std::move(bytes));
      sent.push_back(r);
    }
    sends.wait();
    return sent;
  }

  // One answer from each of `ranks`, read by read(rank, reader) in the order
  // they arrive: each answer fills the slots of its own requests, so the
  // order changes no result, and rank 0 decodes one while the others come.
  template <class Read>
  void answers_from(const std::vector<int>& ranks, const char* what, Read read) {
    std::vector<std::uint8_t> waiting(static_cast<std::size_t>(ranks_), 0);
    for (const int r : ranks) waiting[static_cast<std::size_t>(r)] = 1;
    for (std::size_t k = 0; k < ranks.size(); ++k) {
      int r = -1;
      const std::string msg = mpi::receive_any(mpi::kAnswerTag, r);
      if (r < 1 || r >= ranks_ || !waiting[static_cast<std::size_t>(r)])
        throw std::runtime_error("rank " + std::to_string(r) + " answered out of turn");
      waiting[static_cast<std::size_t>(r)] = 0;
      CheckpointReader in(msg.data(), msg.size(),
                          std::string(what) + " of rank " + std::to_string(r));
      read(r, in);
    }
  }

  std::vector<int> points_of(int rank) const {
    std::vector<int> mine;
    for (int p = 0; p < points_; ++p)
      if (owner_[static_cast<std::size_t>(p)] == rank) mine.push_back(p);
    return mine;
  }

  // Test hook (tests/mpi): FEMXDEM_TEST_REBALANCE=rotate moves every point
  // to the next rank at every step, so that moving VEs is exercised on a
  // run too small and too even to need it.
  static int test_fail_point() {
    const char* v = std::getenv("FEMXDEM_TEST_FAIL_POINT");
    return v && *v ? std::atoi(v) : -1;
  }

  static bool test_rotate() {
    const char* v = std::getenv("FEMXDEM_TEST_REBALANCE");
    return v && std::string(v) == "rotate";
  }

  // FEMXDEM_MPI_TIMES=FILE: each commit's VE seconds per rank, and
  // FILE.points: each commit's DEM steps and rank per point, as CSV (the
  // load-balance measurements of docs/performance.md).
  void write_times() const {
    const char* path = std::getenv("FEMXDEM_MPI_TIMES");
    if (!path || !*path) return;
    std::ofstream out(path);
    out << "commit,rank,ve_s\n";
    for (std::size_t c = 0; c < step_rows_.size(); ++c)
      for (int r = 0; r < owners_; ++r)
        out << c + 1 << ',' << r << ',' << step_rows_[c][static_cast<std::size_t>(r)] << '\n';
    std::ofstream points(std::string(path) + ".points");
    points << "commit,point,rank,dem_steps\n";
    for (std::size_t c = 0; c < cost_rows_.size(); ++c)
      for (std::size_t p = 0; p < cost_rows_[c].size(); ++p)
        points << c + 1 << ',' << p << ',' << cost_owners_[c][p] << ',' << cost_rows_[c][p] << '\n';
  }

  VeDistributionClient& dem_;    // the material, as the Newton's process distributes it
  int ranks_, points_, owners_;  // owners_: ranks 0 … owners_ − 1 have points
  Balance balance_;
  bool rotate_;
  int fail_point_;             // the test hook FEMXDEM_TEST_FAIL_POINT, -1 = none
  std::vector<int> owner_;     // [point] its rank
  mpi::PendingSends pending_;  // the last start()'s requests
  std::vector<std::vector<mpi::IterateOp>> iterate_ops_;  // [rank] not yet told (header)
  std::vector<std::vector<std::size_t>> slots_;           // [rank] the last start()'s requests
  std::vector<int> points_of_;                            // [request] its point, for failures
  Clock::time_point local_start_;
  std::vector<double> busy_, step_busy_, batch_busy_;
  std::vector<std::vector<double>> step_rows_;
  std::vector<std::vector<std::int64_t>> cost_rows_;  // [commit][point] DEM steps
  std::vector<std::vector<int>> cost_owners_;         // [commit][point] its rank in that step
  std::int64_t rebalances_ = 0, moved_ves_ = 0, rebalance_bytes_ = 0;
  double batch_max_s_ = 0, batch_mean_s_ = 0, send_s_ = 0;
  Clock::time_point opened_ = Clock::now();
  std::int64_t batches_ = 0, commits_ = 0;
  std::int64_t batch_bytes_ = 0, batch_messages_ = 0, commit_bytes_ = 0, commit_messages_ = 0,
               push_bytes_ = 0;
  std::int64_t simulation_errors_ = 0;
  std::int64_t fetches_ = 0, fetched_ves_ = 0, fetch_bytes_ = 0, fetch_messages_ = 0;
  double wait_s_ = 0, commit_s_ = 0, fetch_s_ = 0;
};

}  // namespace

int rank_count() {
  int initialized = 0, ranks = 1;
  MPI_Initialized(&initialized);
  if (initialized) MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  return ranks;
}

std::unique_ptr<Distribution> distribute(MacroRun& run, Balance balance) {
  const int ranks = rank_count();
  if (ranks < 2 || !run.dem_material()) return nullptr;
  return std::make_unique<MpiDistribution>(run, ranks, balance);
}

}  // namespace femxdem::cli
