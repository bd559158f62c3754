#pragma once
// The explorer's preset selector (Controls window): a combo of the
// speed-accuracy presets (presets.hpp); the choice is sent to the simulation
// thread and takes effect at the next Reset.
#include "sim_thread.hpp"

namespace femxdem::explorer {

void preset_selector(SimThread& sim);

}  // namespace femxdem::explorer
