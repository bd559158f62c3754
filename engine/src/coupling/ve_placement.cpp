#include "femxdem/coupling/ve_placement.hpp"

#include <stdexcept>
#include <utility>

namespace femxdem {

void VePlacement::reset(std::size_t points) {
  local_.assign(points, 1);
}

void VePlacement::set_distribution(VeDistribution* dist) {
  dist_ = dist;
  refresh();
}

void VePlacement::refresh() {
  for (std::size_t p = 0; p < local_.size(); ++p)
    local_[p] = !dist_ || dist_->local(static_cast<int>(p)) ? 1 : 0;
}

void VePlacement::set_worker_points(std::vector<std::uint8_t> local) {
  if (local.size() != local_.size())
    throw std::invalid_argument("DemMaterial::set_local_points: one flag per point");
  local_ = std::move(local);
}

VePlacement::RemoteShare VePlacement::start(std::span<const fem::TrialRequest> requests,
                                            bool advance, bool from_committed) {
  RemoteShare share;
  if (!dist_) return share;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    if (here(static_cast<std::size_t>(requests[k].point))) continue;
    share.requests.push_back(requests[k]);
    share.slots.push_back(k);
  }
  if (share.requests.empty()) return share;
  if (from_committed)
    dist_->start_from_committed(share.requests);
  else
    dist_->start(share.requests, advance);
  return share;
}

void VePlacement::finish(const RemoteShare& share, std::span<const fem::TrialRequest> requests,
                         std::span<Mat2> sigma, std::span<DemMaterialStats> stats,
                         std::span<std::exception_ptr> errors) {
  if (!dist_) return;
  for (std::size_t k = 0; k < requests.size(); ++k)
    if (errors[k]) errors[k] = dist_->local_failure(requests[k].point, errors[k]);
  if (share.requests.empty()) return;
  std::vector<RemoteAnswer> answers(share.requests.size());
  dist_->finish(answers);
  for (std::size_t i = 0; i < share.slots.size(); ++i) {
    const std::size_t k = share.slots[i];
    sigma[k] = answers[i].sigma;
    stats[k] = DemMaterialStats{1, answers[i].dem_steps, answers[i].capped ? 1 : 0};
    errors[k] = answers[i].error;
  }
}

void VePlacement::begin_attempt() {
  if (dist_) dist_->begin_attempt();
}

void VePlacement::mark_iterate() {
  if (dist_) dist_->mark_iterate();
}

void VePlacement::return_to_mark() {
  if (dist_) dist_->return_to_mark();
}

void VePlacement::set_continue_trials(bool on) {
  if (dist_) dist_->set_continue_trials(on);
}

void VePlacement::push(std::span<const dem::VeState> committed) {
  if (dist_) dist_->push(committed);
}

void VePlacement::commit(std::span<const Mat2> dF, CommittedVeStore& store,
                         std::span<VePath> paths) {
  if (!dist_) return;
  dist_->commit(dF, store.summaries(), paths);
  store.move_away(local_);
}

void VePlacement::rebalance(CommittedVeStore& store, std::span<const std::int64_t> dem_steps) {
  if (dist_ && store.rebalance(*dist_, dem_steps)) refresh();
}

}  // namespace femxdem
