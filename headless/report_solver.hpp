#pragma once
// The report's solver section: the path error that newton.restart_check
// measured (macro.csv restart_force_ratio) before and after the peak, and
// where the frozen operator froze and was refreshed (aeo_frozen), with how
// far q climbed above the level it froze at. Empty for a run that has
// neither column filled (runs made before them, or with both unused).
#include <string>

#include "femxdem/analysis/run_data.hpp"

namespace femxdem::cli {

std::string solver_markdown(const analysis::RunData& r);

}  // namespace femxdem::cli
