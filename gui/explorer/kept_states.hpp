#pragma once
// The states the explorer's "continue from this step" goes back to: the
// run's checkpoint payload (run/checkpoint.hpp: every committed VE, bit for
// bit) and the recorder as they were after a committed nominal step, kept in
// memory every `every()` steps within a byte budget. When a new state would
// pass the budget, every other kept state is dropped and the spacing
// doubles (step 0 always stays), so a run of any length keeps states spread
// over all of it. At the default 256 MiB, femxdem-tiny's (0.65 MB each)
// and cgm2-teaching's (3.6 MB) are kept at every step, a paper scene's
// (26 MB) every 16 of its 120 steps. A step between two kept states is
// reached by recomputing from the one before it (deterministic: the same
// state, tested). A state over the budget by itself is kept all the same.
#include <cstdint>
#include <string>
#include <vector>

#include "femxdem/frame/run_view.hpp"

namespace femxdem::explorer {

struct KeptState {
  int step = 0;         // committed nominal steps
  std::string payload;  // checkpoint_payload() of the run then
  frame::RunRecorder recorder;
};

class KeptStates {
 public:
  explicit KeptStates(std::uint64_t budget_bytes = 256ull << 20) : budget_(budget_bytes) {}
  // Steps whose state is kept: multiples of every().
  int every() const { return every_; }
  bool wants(int step) const { return step % every_ == 0; }
  // Keeps the state of `step` (later than every kept one; a step that
  // wants() says no to is not kept), thinning as the budget asks.
  void keep(int step, std::string payload, const frame::RunRecorder& recorder);
  // The last kept state at or before `step`; null if none (nothing kept yet).
  const KeptState* at_or_before(int step) const;
  // Forgets the states after `step` (the run went back to it).
  void drop_after(int step);
  void clear();
  std::uint64_t bytes() const { return bytes_; }
  std::size_t size() const { return kept_.size(); }
  void set_budget(std::uint64_t bytes) { budget_ = bytes; }

 private:
  void thin();                   // every_ doubles, the states no longer wanted go
  std::vector<KeptState> kept_;  // by step
  std::uint64_t budget_, bytes_ = 0;
  int every_ = 1;
};

}  // namespace femxdem::explorer
