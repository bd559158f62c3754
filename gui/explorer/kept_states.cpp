#include "kept_states.hpp"

#include <algorithm>

namespace femxdem::explorer {

void KeptStates::keep(int step, std::string payload, const frame::RunRecorder& recorder) {
  if (!wants(step) || (!kept_.empty() && step <= kept_.back().step)) return;
  const std::uint64_t size = payload.size();
  // Thin until the new state fits; a single state over the budget is kept
  // anyway (with step 0 it is all there is to go back to).
  while (!kept_.empty() && bytes_ + size > budget_ && kept_.size() > 1) {
    thin();
    if (!wants(step)) return;
  }
  bytes_ += size;
  kept_.push_back({step, std::move(payload), recorder});
}

void KeptStates::thin() {
  every_ *= 2;
  std::erase_if(kept_, [&](const KeptState& k) {
    if (wants(k.step)) return false;
    bytes_ -= k.payload.size();
    return true;
  });
}

const KeptState* KeptStates::at_or_before(int step) const {
  const KeptState* best = nullptr;
  for (const KeptState& k : kept_)
    if (k.step <= step) best = &k;
  return best;
}

void KeptStates::drop_after(int step) {
  std::erase_if(kept_, [&](const KeptState& k) {
    if (k.step <= step) return false;
    bytes_ -= k.payload.size();
    return true;
  });
}

void KeptStates::clear() {
  kept_.clear();
  bytes_ = 0;
  every_ = 1;
}

}  // namespace femxdem::explorer
