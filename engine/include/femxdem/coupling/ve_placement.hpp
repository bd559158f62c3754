#pragma once
// Where each Gauss point's VE calls run: here, or in another process
// through a distribution (coupling/ve_distribution.hpp). It holds the
// distribution the Newton's process hands the remote points to (or, in a
// worker, the points that process computes), says which points are here,
// splits a batch into the share computed here and the share sent out, puts
// the remote answers back into their slots, and passes the attempt's
// commands and the commit on to where the remote points live. Its own class
// so that the material computes VEs without asking, at every step, whether
// and where a distribution is: without one, every point is here and every
// call on it does nothing.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <span>
#include <vector>

#include "femxdem/coupling/committed_ve_store.hpp"
#include "femxdem/coupling/dem_material_stats.hpp"
#include "femxdem/coupling/ve_distribution.hpp"
#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem {

class VePlacement {
 public:
  // For `points` points, every one here; a distribution set before stays
  // set (set_distribution asks it again which points are here).
  void reset(std::size_t points);
  // The Newton's process: the points dist->local() names are here, the
  // others run where it puts them. Null: every point here.
  void set_distribution(VeDistribution* dist);
  // A worker (no distribution): exactly the points with local[p] != 0 are
  // computed here. invalid_argument unless there is one flag per point.
  void set_worker_points(std::vector<std::uint8_t> local);

  VeDistribution* distribution() const { return dist_; }
  bool here(std::size_t point) const { return local_[point] != 0; }
  std::span<const std::uint8_t> local() const { return local_; }

  // The share of a batch computed elsewhere: its requests, in request
  // order, and the slot of each in the batch.
  struct RemoteShare {
    std::vector<fem::TrialRequest> requests;
    std::vector<std::size_t> slots;
  };
  // Sends the requests of points not here to where they run (from their
  // committed VE if `from_committed`, else as trial() or advance() would
  // run them) and returns at once, so that they are computed while the
  // local ones are. Without a distribution nothing goes out.
  RemoteShare start(std::span<const fem::TrialRequest> requests, bool advance, bool from_committed);
  // After the local share: each local failure as the run reports it
  // (VeDistribution::local_failure), then the remote answers into their
  // slots (sigma, stats, errors).
  void finish(const RemoteShare& share, std::span<const fem::TrialRequest> requests,
              std::span<Mat2> sigma, std::span<DemMaterialStats> stats,
              std::span<std::exception_ptr> errors);
  // Before each local VE call, from any thread (VeDistribution::before_local_call).
  void before_local_call(int point) const {
    if (dist_) dist_->before_local_call(point);
  }

  // The attempt's commands where the remote points live.
  void begin_attempt();
  void mark_iterate();
  void return_to_mark();
  void set_continue_trials(bool on);
  // Makes `committed` the committed VEs of the remote points where they live.
  void push(std::span<const dem::VeState> committed);
  // After the local points' commit: the remote points commit with dF where
  // they live and keep their new committed VEs there (away in `store`,
  // which gets their summaries); `paths`, unless empty, gets their paths.
  void commit(std::span<const Mat2> dF, CommittedVeStore& store, std::span<VePath> paths);
  // Between steps, after commit(): the distribution may move points, given
  // what each cost in the step just committed; which points are here then
  // follows it.
  void rebalance(CommittedVeStore& store, std::span<const std::int64_t> dem_steps);

 private:
  VeDistribution* dist_ = nullptr;   // not owned
  std::vector<std::uint8_t> local_;  // [points] computed in this process
  void refresh();
};

}  // namespace femxdem
