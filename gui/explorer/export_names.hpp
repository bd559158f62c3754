#pragma once
// The names of the files the explorer's exports make, named by the step
// shown and never over a file: a name that is taken gets -2, -3, ... The
// desktop writes them in the working folder; the browser build asks with a
// folder of its in-memory file system (where nothing is kept, so the name
// is the first one) and hands the file to the browser under that name.
// `folder` "" is the working folder, and the name then has no folder part.
#include <string>

namespace femxdem::explorer {

// Screenshot: explorer-stepNNNNN, for NAME.png (the window) and
// NAME-macro.png (the macro view); with -2, ... when either is there.
std::string unused_shot_name(const std::string& folder, long long step);
// Export CSV: explorer-stepNNNNN-plots.csv, or -plots-2.csv, ...
std::string unused_csv_name(const std::string& folder, long long step);
// Export panel: explorer-stepNNNNN-PANEL-WxH.png, or -2.png, ...
std::string unused_panel_png(const std::string& folder, long long step, const std::string& panel,
                             int w, int h);
// Export frames' folder: explorer-frames-PANEL-stepAAAAA-BBBBB, or -2, ...
std::string unused_frames_dir(const std::string& folder, const std::string& panel, int first,
                              int last);
// frame-00001.png, ...: frame `k` (from 1) in that folder.
std::string frame_file_name(int k);

}  // namespace femxdem::explorer
