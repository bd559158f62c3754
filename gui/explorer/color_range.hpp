#pragma once
// The macro view's colour-bar controls: lock the range (keep min/max over
// steps), type a min and max, and a log scale where min > 0. The state is
// applied to the frame's MacroField, so the renderer (GUI, browser) draws it
// as headless frames do with --field-range / --field-log.
#include <array>

#include "event_log.hpp"
#include "femxdem/frame/macro.hpp"

namespace femxdem::explorer {

class ColorRangeControls {
 public:
  // Widgets for the field `field` (a new field unlocks: other units). `shown`
  // is the colour bar last drawn (its range is what "lock" keeps). Logs
  // "colour range lock at X Y", "colour range log at X Y" (checkbox
  // centres) and "colour range lock L min A max B log G" on every change.
  void draw(int field, const frame::ColorBar& shown, EventLog& log);
  // Sets the range and scale of `f` from the controls.
  void apply(frame::MacroField& f) const;
  // Changes whenever apply() would give another result (frame cache key).
  int generation() const { return generation_; }

 private:
  int field_ = -1, generation_ = 0;
  bool lock_ = false, log_ = false;
  double lo_ = 0, hi_ = 1;
  std::array<int, 2> lock_at_{-1, -1}, log_at_{-1, -1};
};

}  // namespace femxdem::explorer
