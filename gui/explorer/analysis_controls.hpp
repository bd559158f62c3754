#pragma once
// ImGui widgets of the analysis overlay (analysis_overlay.hpp) for the
// explorer's control panel: band outline and polar histogram switches, and
// the band's angle, width and elements.
#include "analysis_overlay.hpp"

namespace femxdem::explorer {
void analysis_controls(AnalysisOverlay& overlay, const frame::RunSnapshot& s);
}
