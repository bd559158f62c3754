#pragma once
// Presets: named sets of the knobs that trade speed against accuracy (VE
// size, relaxation length and tolerances, time-step factor, inertial number,
// load step, Newton tolerances, tangent operator and ε, mesh), shipped in
// assets/presets/*.json and embedded at build time like the scenes.
// Measured time and error of each: docs/speed-accuracy.md.
//
// Layers, each later one winning: a scene's own "preset" key is a base under
// the scene's keys (the scene refines its preset); `femxdem run --preset`
// (or the explorer's selector) is applied over the scene (it replaces the
// scene's knobs); `--set` comes last. A preset only touches the sections the
// scene reads: "test" for single-VE scenes, "macro" for macro scenes, the VE
// sections only where there is a VE.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace femxdem {

struct Preset {
  std::string name;  // file stem, e.g. "teaching"
  std::string description;
  nlohmann::json overrides;  // a partial scene: {"ve": {...}, "driver": {...}, "macro": {...}, ...}
};

std::vector<std::string> preset_names();  // sorted
// InputError naming the valid presets if there is no such preset.
const Preset& find_preset(const std::string& name);

// The preset's overrides that apply to this scene (by its kind and material).
nlohmann::json preset_overrides_for(const nlohmann::json& scene, const std::string& name);

// `femxdem run --preset NAME`: the preset over the scene (its values win),
// and "preset": NAME recorded in the scene.
void apply_preset(nlohmann::json& scene, const std::string& name);

// The scene's own "preset" key (if any) as a base under its keys. Idempotent:
// a resolved scene resolves to itself. `where` prefixes the message of an
// unknown preset.
void resolve_scene_preset(nlohmann::json& scene, const std::string& where);

// Recursively copies `patch` into `target` (objects merged key by key, any
// other value replaced).
void merge_json(nlohmann::json& target, const nlohmann::json& patch);

}  // namespace femxdem
