#include "femxdem/coupling/ve_work_ledger.hpp"

#include <algorithm>

namespace femxdem {

void VeWorkLedger::reset(std::size_t points) {
  step_cost_.assign(points, 0);
  last_step_cost_.assign(points, 0);
}

void VeWorkLedger::count(std::span<const fem::TrialRequest> requests,
                         std::span<const DemMaterialStats> stats) {
  for (std::size_t k = 0; k < stats.size(); ++k) {
    const DemMaterialStats& st = stats[k];
    total_.ve_calls += st.ve_calls;
    total_.dem_steps += st.dem_steps;
    total_.capped_calls += st.capped_calls;
    total_.skipped += st.skipped;
    step_cost_[static_cast<std::size_t>(requests[k].point)] += st.dem_steps;
  }
}

void VeWorkLedger::close_step() {
  last_step_cost_.swap(step_cost_);
  std::fill(step_cost_.begin(), step_cost_.end(), 0);
}

}  // namespace femxdem
