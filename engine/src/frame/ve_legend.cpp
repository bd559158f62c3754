// The VE view's colour legend (see ve_legend.hpp).
#include "femxdem/frame/ve_legend.hpp"

#include <algorithm>

namespace femxdem::frame {

std::vector<VeLegendEntry> ve_legend(const VeFrame& f) {
  const auto n = [](int k) { return std::to_string(k); };
  std::vector<VeLegendEntry> out = {
      {VeLegendSwatch::Line, colors::strong_bond, "strong bond " + n(f.counts.strong)},
      {VeLegendSwatch::Line, colors::weak_bond, "weak bond " + n(f.counts.weak)},
      {VeLegendSwatch::Line, colors::cohesionless, "no bond " + n(f.counts.cohesionless)},
      {VeLegendSwatch::Cross, colors::broken_mark, "broken bond " + n(f.counts.broken)},
  };
  bool single = false, fragment = false, released = false;
  for (const auto& d : f.discs) {
    if (d.fill == colors::single_disc)
      single = true;
    else if (d.fill == colors::released_grain)
      released = true;
    else
      fragment = true;  // a fragment_palette() colour
  }
  if (single) out.push_back({VeLegendSwatch::Disc, colors::single_disc, "disc"});
  if (fragment) out.push_back({VeLegendSwatch::Palette, colors::ink, "meso-grain fragment"});
  if (released) out.push_back({VeLegendSwatch::Disc, colors::released_grain, "released disc"});
  return out;
}

}  // namespace femxdem::frame
