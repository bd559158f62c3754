#pragma once
// Loads a scene given on the command line, applies --preset, then --set
// overrides (the layers of presets.hpp).
#include <string>
#include <vector>

#include "femxdem/scene/registry.hpp"

namespace femxdem::cli {

LoadedScene load_scene_with_overrides(const std::string& scene,
                                      const std::vector<std::string>& sets,
                                      const std::string& preset = "");

}  // namespace femxdem::cli
