#pragma once
// "Export frames": load steps A..B of the run shown as numbered PNGs of the
// panel chosen in Export panel (panel_export.hpp), at its W × H. The
// timeline is moved to each step in turn; once the views have drawn it (a
// VE replayed first where the step kept none), the panel is drawn again
// off-screen and handed to the shell, which writes
// explorer-frames-PANEL-stepAAAAA-BBBBB/frame-00001.png, ... and, when
// ffmpeg is installed, frames.mp4. Progress and Cancel meanwhile. Here: the
// widgets and the state; panels.cpp drives it.
#include <string>

#include "event_log.hpp"

namespace femxdem::explorer {

class FrameRangeControls {
 public:
  // The widgets: "Frames: steps [A] to [B] [Export frames]", or while
  // exporting the progress and Cancel. `last`: the last load step shown
  // on the timeline. True when Export frames was pressed with a valid
  // range (then active()); else `error` says why.
  bool draw(int last, EventLog& log, std::string& error);
  bool active() const { return active_; }
  int first() const { return a_; }
  int last() const { return b_; }
  int step() const { return a_ + done_; }  // the step to export next
  int done() const { return done_; }
  int total() const { return b_ - a_ + 1; }
  // The frame of step() was handed over: on to the next (false: all done).
  bool advance();
  void cancel() { active_ = false; }

 private:
  int a_ = 0, b_ = 0, done_ = 0;
  bool active_ = false;
  std::string logged_;
};

}  // namespace femxdem::explorer
