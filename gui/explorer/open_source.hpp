#pragma once
// What the explorer can open (its --scene and --open options, and File →
// Open in the GUI, desktop and browser alike): a run folder written by
// `femxdem run` (it has steps.bin: explored without recomputing,
// run_dir_source.hpp), or a macro scene — a built-in name or a JSON file —
// computed live (macro_source.hpp).
#include <memory>
#include <string>
#include <vector>

#include "sim_source.hpp"

namespace femxdem::explorer {

// The source for `what` (a folder: a run folder; else a scene). InputError
// naming what is wrong (not a run folder, an unknown scene, a non-macro one).
std::unique_ptr<SimulationSource> open_source(const std::string& what);

// For the explorer's shells (desktop, browser) at start: the run folder
// `open_dir` if given (the point `select`, −1 none, replayed once it has
// started), else the scene (open_for_shell, macro_source.hpp), checked
// before any window; on failure it says why on stderr and returns null.
std::unique_ptr<SimulationSource> open_for_shell(const std::string& scene,
                                                 const std::string& open_dir, int select,
                                                 const char* select_option);

struct OpenChoice {
  std::string path;   // what open_source takes
  std::string label;  // as listed
};
// What the Open dialog lists: the run folders in `dir` and in its
// subfolders one level down (those with steps.bin), then the built-in macro
// scenes. A folder that cannot be read lists nothing.
std::vector<OpenChoice> open_choices(const std::string& dir);

}  // namespace femxdem::explorer
