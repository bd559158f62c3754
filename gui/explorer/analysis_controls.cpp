#include "analysis_controls.hpp"

#include <imgui.h>

#include <cmath>
#include <string>

namespace femxdem::explorer {

void analysis_controls(AnalysisOverlay& o, const frame::RunSnapshot& s) {
  ImGui::TextUnformatted("Analysis");
  ImGui::Checkbox("shear band outline", &o.show_band);
  ImGui::Checkbox("polar histogram of the point", &o.show_polar);
  if (!o.show_band || s.gauss_points.empty()) return;
  const analysis::Band b = o.band(s);
  if (b.empty()) {
    ImGui::TextUnformatted("no band (invariant < mean + std)");
    return;
  }
  std::string els;
  for (int e : b.elements) els += (els.empty() ? "" : " ") + std::to_string(e + 1);
  ImGui::TextWrapped("band: %zu elements (%s)", b.elements.size(), els.c_str());
  // The angle is the main segment's: a band reflected at a platen is two parts.
  if (std::isfinite(b.angle_deg))
    ImGui::Text("main segment: %zu elements of %d parts; angle %.1f deg, width %.3g m",
                b.segment.size(), b.segments, b.angle_deg, b.width);
}

}  // namespace femxdem::explorer
