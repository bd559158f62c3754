#include "analysis_controls.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "flow_row.hpp"

namespace femxdem::explorer {

void analysis_controls(AnalysisOverlay& o, const frame::RunSnapshot& s, EventLog& log) {
  ImGui::TextUnformatted("Analysis");
  ImGui::Checkbox(flow::fitted_check_label("shear band outline").c_str(), &o.show_band);
  {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const std::array<int, 2> at{static_cast<int>(0.5f * (a.x + b.x)),
                                static_cast<int>(0.5f * (a.y + b.y))};
    if (at != o.band_box_logged) log.write("band checkbox at %d %d", at[0], at[1]);
    o.band_box_logged = at;
  }
  ImGui::Checkbox(flow::fitted_check_label("polar histogram of the point").c_str(), &o.show_polar);
  if (!o.show_band || s.gauss_points.empty()) {
    o.band_logged.clear();
    return;
  }
  // The band of the step shown (s is the timeline's choice, not the live run).
  const analysis::Band b = o.band(s);
  const auto step = static_cast<long long>(s.step);
  char line[160];
  if (b.empty()) {
    std::snprintf(line, sizeof line, "band at step %lld: none (invariant < mean + std)", step);
    ImGui::TextWrapped("%s", line);
  } else {
    // Angle and width first, wrapped: the main segment's (a band reflected
    // at a platen is two parts).
    if (std::isfinite(b.angle_deg))
      std::snprintf(line, sizeof line, "band at step %lld: angle %.1f deg, width %.3g m", step,
                    b.angle_deg, b.width);
    else
      std::snprintf(line, sizeof line, "band at step %lld: no angle (one element)", step);
    ImGui::TextWrapped("%s", line);
    std::string els;
    for (int e : b.elements) els += (els.empty() ? "" : " ") + std::to_string(e + 1);
    ImGui::TextWrapped("main segment: %zu of %zu elements, %d parts", b.segment.size(),
                       b.elements.size(), b.segments);
    ImGui::TextWrapped("elements: %s", els.c_str());
  }
  if (line != o.band_logged) {
    // How wide the first line is, wrapped to the panel: the tests check it fits.
    const float avail = ImGui::GetContentRegionAvail().x;
    const ImVec2 size = ImGui::CalcTextSize(line, nullptr, false, avail);
    log.write("%s (text %d x %d px, panel %d px)", line, static_cast<int>(size.x),
              static_cast<int>(size.y), static_cast<int>(avail));
    o.band_logged = line;
  }
}

}  // namespace femxdem::explorer
