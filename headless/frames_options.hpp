#pragma once
// Options of `femxdem run --frames` and `femxdem render` (frames.hpp), kept
// light for commands.hpp.
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace femxdem::cli {

struct FramesOptions {
  std::vector<double> eps;         // ε11 [%] at which to write a frame (empty: no frames)
  std::string size = "1600x500";   // WxH of each frame [pixels]
  std::vector<std::string> gauss;  // "E:G" (element 1-based, gp 1..4, as in gauss.csv);
                                   // empty: the point of largest strain invariant at each frame
  std::string field = "eps_invariant";  // eps_invariant, void_ratio, broken_fraction, s22, s11, s12
  std::string views = "macro,ve,plots";  // any of macro, ve, plots
  std::string field_range;  // "MIN:MAX": the macro field's colour range (empty: the data's)
  bool field_log = false;   // log10 colours (MIN > 0)
  bool requested() const { return !eps.empty(); }
};

// Why a femxdem without FEMXDEM_HAVE_OFFSCREEN draws nothing (--frames,
// render, the report's figures); the tests look for "built without the renderer".
inline constexpr const char* kNoRenderer =
    "this femxdem was built without the renderer (FEMXDEM_BUILD_OFFSCREEN=OFF, or OSMesa, EGL "
    "or Dear ImGui not found)";

// --frame-size, --frame-gauss, --frame-field and --frame-views, registered
// once for the two commands that draw frames so that they cannot drift
// apart; `run` writes several frames, `render` one, and the help says so.
// (--frames, the strains, is run's alone: render draws the checkpoint's.)
enum class FrameCount { Several, One };
void add_frame_options(CLI::App& command, FramesOptions& o, FrameCount count);

// Every key --frame-field accepts (frame::macro_field_keys), comma-separated:
// its help and its error name the same list.
std::string frame_field_list();

}  // namespace femxdem::cli
