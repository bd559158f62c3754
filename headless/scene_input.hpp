#pragma once
// Loads a scene given on the command line and applies --set overrides.
#include <string>
#include <vector>

#include "femxdem/scene_registry.hpp"

namespace femxdem::cli {

LoadedScene load_scene_with_overrides(const std::string& scene, const std::vector<std::string>& sets);

}  // namespace femxdem::cli
