#include "fem/newton_refresh.hpp"

namespace femxdem::fem {

bool stalled_window(std::span<const double> force_ratios, StallTest test) {
  if (force_ratios.empty()) return false;
  const double bar = 0.9 * force_ratios.front();
  if (test == StallTest::Last) return force_ratios.back() > bar;
  for (std::size_t i = 1; i < force_ratios.size(); ++i)
    if (force_ratios[i] <= bar) return false;
  return true;
}

namespace newton {

bool StallRefresh::due(const NewtonSettings& ns, Operator op,
                       const std::vector<IterationNorms>& history) const {
  const std::size_t window = static_cast<std::size_t>(ns.refresh_on_stall);
  const std::size_t done = history.size();
  if (window == 0 || off_ || !frozen_operator(op) || done - window_start_ < window) return false;
  std::vector<double> ratios;
  for (std::size_t i = done - window; i < done; ++i) ratios.push_back(history[i].force_ratio);
  return stalled_window(ratios, ns.stall_test);
}

void StallRefresh::refresh(Material& material, double epsilon, const StepSolution& sol,
                           const IterationNorms& norms, std::size_t corrections,
                           const BestIterate& best, std::size_t done) {
  material.mark_iterate();
  mark_.iterate = sol;
  mark_.norms = norms;
  mark_.corrections = corrections;
  mark_.best = best;
  perturbation_cto(material, sol.dF, std::span<const Mat2>(), epsilon, cto_);
  window_start_ = done;
}

const RefreshMark& StallRefresh::take_back(Material& material) {
  cto_.clear();
  off_ = true;
  material.return_to_mark();
  return mark_;
}

void StallRefresh::restart(std::size_t done) {
  cto_.clear();
  off_ = false;
  window_start_ = done;
}

}  // namespace newton
}  // namespace femxdem::fem
