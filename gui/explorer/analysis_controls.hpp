#pragma once
// ImGui widgets of the analysis overlay (analysis_overlay.hpp) for the
// explorer's control panel: band outline and polar histogram switches, and
// the band's angle, width and elements at the step shown.
#include "analysis_overlay.hpp"
#include "event_log.hpp"

namespace femxdem::explorer {
// s: the step shown (the timeline's choice). Logs "band checkbox at X Y" and,
// when the band text changes, "band at step K: angle A deg, width W m (...)".
void analysis_controls(AnalysisOverlay& overlay, const frame::RunSnapshot& s, EventLog& log);
}  // namespace femxdem::explorer
