#pragma once
// The explorer's analysis additions (docs/analysis.md), kept out of main.cpp:
// the shear-band outline on the macro view and the selected Gauss point's
// contact-normal polar histogram (initial against now). No GL, no ImGui
// (analysis_controls.cpp has the widgets), so tests can drive it.
// β and void-ratio fields come with the snapshot (run_view.hpp field keys
// beta_deg, void_ratio); fragments are coloured by stable identity in the
// VE view (run_ve_frame).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "femxdem/analysis/band.hpp"
#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/run_view.hpp"

namespace femxdem::explorer {

class AnalysisOverlay {
 public:
  // Off by default: the macro view then stays pixel-identical to the headless
  // frames of the same state (tests/render gui_pixels).
  bool show_band = false;  // outline the shear band on the macro view
  bool show_polar = true;  // add the polar histogram to the selected point's plots
  double band_k = 1.0;     // band criterion: invariant > mean + k·std

  // The band of the snapshot's strain invariant (field "eps_invariant").
  analysis::Band band(const frame::RunSnapshot& s) const;
  // Adds the band outline to a macro view's input when show_band.
  void decorate(const frame::RunSnapshot& s, frame::MacroInput& in) const;
  // The polar histogram of Gauss point gp, now (needs its VE: the point is
  // watched) against step 0 (the snapshot's normals_initial, kept for every
  // point, so a point first clicked late still compares with its initial
  // fabric), or nothing.
  std::optional<frame::PlotFrame> polar(const frame::RunSnapshot& s, std::int32_t gp) const;
  // What analysis_controls logged last (the band text, the checkbox's place).
  std::string band_logged;
  std::array<int, 2> band_box_logged{-1, -1};

  // Changes when an option changes (part of the views' redraw keys).
  int key() const { return (show_band ? 1 : 0) + (show_polar ? 2 : 0); }
};

}  // namespace femxdem::explorer
