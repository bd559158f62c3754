#pragma once
// The explorer's preset selector (Controls window): a combo of the
// speed-accuracy presets (presets.hpp); the choice is queued like any
// request and takes effect at the next Reset.
#include "sim_control.hpp"

namespace femxdem::explorer {

void preset_selector(SimControl& sim);

}  // namespace femxdem::explorer
