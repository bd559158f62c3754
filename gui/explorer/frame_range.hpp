#pragma once
// "Export frames": load steps A..B of the run shown as numbered PNGs of the
// panel chosen in Export panel (panel_export.hpp), at its W × H. The
// timeline is moved to each step in turn; once the views have drawn it (a
// VE replayed first where the step kept none), the panel is drawn again
// off-screen and handed to the shell, which writes
// explorer-frames-PANEL-stepAAAAA-BBBBB/frame-00001.png, ... and, with
// "video" ticked, frames.mp4 in that folder (io/video.hpp); the browser
// build hands them over as one .zip download instead. The tick box is there
// only when ffmpeg is on the PATH; else a greyed line says why not. Progress and Cancel meanwhile.
// Here: the widgets and the state; panels.cpp drives it.
#include <string>

#include "event_log.hpp"

namespace femxdem::explorer {

// Why there is no video tick box: the greyed line says "no video: WHY
// (HINT)", the event log "frames video unavailable: WHY".
struct NoVideo {
  std::string why = "ffmpeg is not installed";
  std::string hint = "apt-get install ffmpeg";
};

class FrameRangeControls {
 public:
  // The widgets: "Frames: steps [A] to [B] [Export frames] [x] video", or
  // while exporting the progress and Cancel. `last`: the last load step
  // shown on the timeline; `can_video`: ffmpeg was found, else `no_video`
  // says why not; `download`: the frames are a download (the tooltip). True
  // when Export frames was pressed with a valid range (then active()); else
  // `error` says why.
  bool draw(int last, bool can_video, const NoVideo& no_video, bool download, EventLog& log,
            std::string& error);
  // The export under way (or the last) makes a video of its frames.
  bool video() const { return video_on_; }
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
  bool video_ = true;      // the tick box
  bool video_on_ = false;  // what the export started with
  std::string logged_, video_logged_;
};

}  // namespace femxdem::explorer
