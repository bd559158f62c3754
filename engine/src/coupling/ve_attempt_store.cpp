#include "femxdem/coupling/ve_attempt_store.hpp"

#include <cstring>
#include <stdexcept>

namespace femxdem {
namespace {

bool same_bits(const Mat2& a, const Mat2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

}  // namespace

void VeAttemptStore::reset(std::size_t points) {
  trials_.assign(points, {});
  iterate_.clear();
  marked_.clear();
  has_mark_ = false;
}

void VeAttemptStore::drop_trials() {
  for (auto& v : trials_) v.clear();
}

void VeAttemptStore::forget() {
  drop_trials();
  begin_attempt();
}

void VeAttemptStore::begin_attempt() {
  iterate_.clear();
  marked_.clear();  // a copy of every VE: not kept past the attempt
  has_mark_ = false;
}

void VeAttemptStore::keep(std::span<const fem::TrialRequest> requests,
                          std::vector<VeTrial>& results, bool as_iterate) {
  drop_trials();
  if (as_iterate) {
    iterate_.assign(trials_.size(), VeTrial{});
    for (std::size_t k = 0; k < requests.size(); ++k)
      iterate_[static_cast<std::size_t>(requests[k].point)] = std::move(results[k]);
    return;
  }
  for (std::size_t k = 0; k < requests.size(); ++k)
    trials_[static_cast<std::size_t>(requests[k].point)].push_back(std::move(results[k]));
}

void VeAttemptStore::mark() {
  marked_ = iterate_;  // empty before the attempt's first advance: the committed VEs
  has_mark_ = true;
}

void VeAttemptStore::return_to_mark() {
  // A mark belongs to one attempt: without one, the "mark" would silently be
  // the committed VEs.
  if (!has_mark_)
    throw std::logic_error("DemMaterial::return_to_mark without a mark in this attempt");
  iterate_ = marked_;
  drop_trials();
}

VeTrial* VeAttemptStore::match(std::size_t p, const Mat2& dF) {
  if (!iterate_.empty() && same_bits(iterate_[p].dF, dF)) return &iterate_[p];
  for (VeTrial& t : trials_[p])
    if (same_bits(t.dF, dF)) return &t;
  return nullptr;
}

}  // namespace femxdem
