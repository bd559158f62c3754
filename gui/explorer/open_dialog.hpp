#pragma once
// File → Open in the explorer's control panel (desktop and browser): a
// button, then a dialog that takes a run folder (explored without
// recomputing) or a scene (computed live) — typed, picked from the run
// folders found in the working folder (open_source.hpp) and the built-in
// scenes, or found with the folder browser (folder_browser.hpp) — and asks
// the simulation side to open it (Request::Open).
#include <array>
#include <string>
#include <vector>

#include "event_log.hpp"
#include "folder_browser.hpp"
#include "open_source.hpp"
#include "sim_control.hpp"

namespace femxdem::explorer {

class OpenDialog {
 public:
  // `folder`: where run folders are looked for ("" = the working folder).
  explicit OpenDialog(std::string folder = "") : folder_(folder), browser_(std::move(folder)) {}
  void draw(SimControl& sim, EventLog& log);

 private:
  std::string folder_;
  char path_[1024] = {};
  std::vector<OpenChoice> choices_;  // listed when the dialog opens
  bool logged_ = false, focus_ = false;
  bool shown_logged_ = false;  // "open dialog shown" written since it was opened
  FolderBrowser browser_;      // the "Browse folders" tab
  std::array<int, 2> tab_logged_{-1, -1}, open_logged_{-1, -1};  // for the GUI tests' clicks
};

}  // namespace femxdem::explorer
