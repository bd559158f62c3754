#include "scene_input.hpp"

#include "femxdem/error.hpp"
#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/reader.hpp"

namespace femxdem::cli {

LoadedScene load_scene_with_overrides(const std::string& scene,
                                      const std::vector<std::string>& sets,
                                      const std::string& preset) {
  LoadedScene loaded = load_scene(scene.empty() ? default_scene(FrontEnd::Cli) : scene);
  if (!preset.empty()) {
    try {
      apply_preset(loaded.json, preset);
    } catch (const InputError& e) {
      throw InputError(std::string("--preset: ") + e.what());
    }
  }
  for (const auto& s : sets) {
    // The preset is resolved when the scene is read: a later --set of it
    // would silently change nothing.
    if (s.rfind("preset=", 0) == 0)
      throw InputError("--set " + s + ": use --preset NAME to choose a preset");
    apply_override(loaded.json, s);
  }
  return loaded;
}

}  // namespace femxdem::cli
