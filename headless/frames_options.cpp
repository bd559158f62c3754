#include "frames_options.hpp"

#include <CLI/CLI.hpp>
#include <string>

#include "femxdem/frame/run_view.hpp"

namespace femxdem::cli {

std::string frame_field_list() {
  std::string list;
  for (const auto& k : frame::macro_field_keys()) list += (list.empty() ? "" : ", ") + k;
  return list;
}

void add_frame_options(CLI::App& command, FramesOptions& o, FrameCount count) {
  const bool one = count == FrameCount::One;
  command.add_option("--frame-size", o.size, "Frame size WxH in pixels (default 1600x500)");
  command
      .add_option("--frame-gauss", o.gauss,
                  std::string("Gauss points whose VE ") +
                      (one ? "the frame shows" : "the frames show") +
                      ", ELEMENT:GP (gauss.csv numbering), comma-separated (default: the most "
                      "strained point)")
      ->delimiter(',');
  command.add_option("--frame-field", o.field,
                     "Macro field: " + frame_field_list() +
                         " (eps_invariant by default; a run has those its model and outputs make)");
  command.add_option("--field-range", o.field_range,
                     "Colour range of the macro field, MIN:MAX (default: the data's range at "
                     "each frame; the explorer's colour-bar lock)");
  command.add_flag("--field-log", o.field_log,
                   "Colour the macro field by log10 of its value (needs a range with MIN > 0)");
  command.add_option("--frame-views", o.views,
                     std::string("Views in ") + (one ? "the frame" : "a frame") +
                         ": any of macro,ve,plots (default all)");
}

}  // namespace femxdem::cli
