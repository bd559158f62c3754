#pragma once
// "Export panel": one view of the explorer (the macro view, the VE, the
// compared VE, any plot) drawn again off-screen at a width × height the
// user types, through the same renderer from the same frame data (not the
// screen's pixels scaled), for the shell to write as a PNG named by the step
// shown: explorer-stepNNNNN-PANEL-WxH.png, or -2, -3, ... (never over a
// file; export_names.hpp). Here: the widgets and the sizes' check.
#include <string>
#include <vector>

#include "event_log.hpp"

namespace femxdem::explorer {

inline constexpr int kExportMin = 16, kExportMax = 8192;  // px, each side

class PanelExportControls {
 public:
  struct Choice {
    std::string name;   // in the file name: "macro", "ve", "ve-compared", "plot1", ...
    std::string label;  // in the list: the name and the plot's title
  };
  // The widgets under Screenshot / Export CSV: the panel (one of `choices`,
  // what can be exported now), W and H, and the button. True when the
  // button was pressed with a size in range; else `error` says why (and
  // names the field and the range).
  bool draw(const std::vector<Choice>& choices, EventLog& log, std::string& error);
  const std::string& panel() const { return panel_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  std::string panel_ = "macro";
  int w_ = 1600, h_ = 1200;
  std::string logged_;           // the widgets' positions last logged
  bool choices_logged_ = false;  // the open list's entries logged
};

}  // namespace femxdem::explorer
