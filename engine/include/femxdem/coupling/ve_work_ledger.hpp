#pragma once
// What the DEM material's VE calls have cost: the run's totals (the counters
// stats() and work_counters() report and a checkpoint keeps) and each Gauss
// point's DEM steps in the step being solved and in the last committed one
// (what a distribution over processes balances on: the same in every run,
// so the partition is too). Its own class because the two must count the
// same calls: every batch that counts goes through count(), and nothing
// else adds to them.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "femxdem/coupling/dem_material_stats.hpp"
#include "femxdem/fem/material.hpp"

namespace femxdem {

class VeWorkLedger {
 public:
  // For `points` points, nothing spent in the step (the totals stay).
  void reset(std::size_t points);
  // A counted batch: stats[k] is what requests[k] cost.
  void count(std::span<const fem::TrialRequest> requests, std::span<const DemMaterialStats> stats);
  // A commit closes the step: its per-point costs become last_step().
  void close_step();
  std::span<const std::int64_t> last_step() const { return last_step_cost_; }

  const DemMaterialStats& total() const { return total_; }
  // A checkpoint's totals.
  void set_total(const DemMaterialStats& total) { total_ = total; }

 private:
  DemMaterialStats total_;
  std::vector<std::int64_t> step_cost_;       // [points] DEM steps since the last commit
  std::vector<std::int64_t> last_step_cost_;  // [points] of the step that commit closed
};

}  // namespace femxdem
