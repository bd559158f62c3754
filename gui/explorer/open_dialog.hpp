#pragma once
// File → Open in the explorer's control panel (desktop and browser): a
// button, then a dialog that takes a run folder (explored without
// recomputing) or a scene (computed live) — typed, or picked from the run
// folders found in the working folder (open_source.hpp) and the built-in
// scenes — and asks the simulation side to open it (Request::Open).
#include <string>
#include <vector>

#include "event_log.hpp"
#include "open_source.hpp"
#include "sim_control.hpp"

namespace femxdem::explorer {

class OpenDialog {
 public:
  // `folder`: where run folders are looked for ("" = the working folder).
  explicit OpenDialog(std::string folder = "") : folder_(std::move(folder)) {}
  void draw(SimControl& sim, EventLog& log);

 private:
  std::string folder_;
  char path_[1024] = {};
  std::vector<OpenChoice> choices_;  // listed when the dialog opens
  bool logged_ = false, focus_ = false;
  bool shown_logged_ = false;  // "open dialog shown" written since it was opened
};

}  // namespace femxdem::explorer
