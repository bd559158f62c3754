#pragma once
// The queue of committed VE paths (coupling/ve_path.hpp) a material fills
// at every commit while recording is on, and a recorder drains after each
// step: the replay files (run/ve_paths_output.hpp) and the explorer's
// in-memory log. Off by default: a run that records nothing keeps nothing.
#include <utility>
#include <vector>

#include "femxdem/coupling/ve_path.hpp"

namespace femxdem {

class CommittedPaths {
 public:
  // Turning recording on or off forgets what was queued.
  void record(bool on) {
    on_ = on;
    queue_.clear();
  }
  bool recording() const { return on_; }
  // One commit: [point] the increments that produced its new committed VE.
  void push(std::vector<VePath> commit) {
    if (on_) queue_.push_back(std::move(commit));
  }
  // Drops what is queued, recording stays as it is (a material reallocated
  // or loaded from a checkpoint: those VEs' paths belong to another run).
  void forget() { queue_.clear(); }
  // Every commit since the last take(), in order, [commit][point]; the
  // queue is left empty.
  std::vector<std::vector<VePath>> take() { return std::exchange(queue_, {}); }

 private:
  bool on_ = false;
  std::vector<std::vector<VePath>> queue_;
};

}  // namespace femxdem
