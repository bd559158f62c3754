#include "scene_input.hpp"

#include "femxdem/scene_reader.hpp"

namespace femxdem::cli {

LoadedScene load_scene_with_overrides(const std::string& scene, const std::vector<std::string>& sets) {
  LoadedScene loaded = load_scene(scene.empty() ? default_scene_name() : scene);
  for (const auto& s : sets) apply_override(loaded.json, s);
  return loaded;
}

}  // namespace femxdem::cli
