#pragma once
// The VE view's colour legend: what each colour of a VeFrame means, with its
// count. One list for the GUI, headless frames and the browser (the renderer
// lays it out under the VE), so every colour drawn is explained.
#include <string>
#include <vector>

#include "femxdem/frame/ve.hpp"

namespace femxdem::frame {

enum class VeLegendSwatch : std::uint8_t { Line, Cross, Disc, Palette };

struct VeLegendEntry {
  VeLegendSwatch swatch = VeLegendSwatch::Line;
  Rgba color = colors::ink;  // Palette: the first fragment colours are drawn
  std::string label;
};

// Contacts by bond status (always listed: a zero count says "none"), broken
// bonds, and the disc fills the frame uses (single discs, meso-grain
// fragments, released grains).
std::vector<VeLegendEntry> ve_legend(const VeFrame& f);

}  // namespace femxdem::frame
