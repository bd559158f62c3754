#pragma once
// The explorer's timeline: which committed step the views show. By default
// the live one, following the run; a slider (and ←/→, Home/End) goes back to
// any step recorded so far while the engine keeps computing ahead, and End
// (or dragging to the last step) follows the run again. The step shown is
// frame::snapshot_at_step of the latest snapshot, rebuilt only when either
// changes.
#include <array>
#include <cstdint>

#include "event_log.hpp"
#include "femxdem/frame/run_view.hpp"

namespace femxdem::explorer {

class Timeline {
 public:
  // The widgets (inside a window) and the keys (when no text field has the
  // keyboard); logs "timeline step K eps11 E" whenever the step shown changes.
  void controls(const frame::RunSnapshot& live, EventLog& log);
  // The snapshot the views draw: `live` itself while following, else the
  // step chosen (a reference valid until the next call).
  const frame::RunSnapshot& shown(const frame::RunSnapshot& live);
  // History index shown, −1 while following the run.
  int index() const { return follow_ ? -1 : index_; }
  // Shows history entry k (k beyond the last: follow the run).
  void go_to(int k, int last);

 private:
  bool follow_ = true;
  int index_ = 0;
  std::uint64_t cached_version_ = 0;
  int cached_index_ = -1;
  frame::RunSnapshot cached_;
  int logged_ = -2;
  std::array<int, 3> slider_logged_{};  // x0, x1, y last logged
  int onset_logged_ = -1;               // band onset index last logged
  std::array<int, 2> onset_button_logged_{-1, -1};  // its button's centre last logged
};

}  // namespace femxdem::explorer
