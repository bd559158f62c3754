#include "femxdem/scene/presets.hpp"

#include <algorithm>

#include "femxdem/error.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/reader.hpp"
#include "scene/embedded_file.hpp"

namespace femxdem {
namespace {

const EmbeddedFile kPresets[] = {
#include "embedded_presets.inc"
};

const std::vector<Preset>& all_presets() {
  static const std::vector<Preset> presets = [] {
    std::vector<Preset> out;
    for (const auto& p : kPresets) {
      const std::string file = p.file;
      const std::string where = "embedded preset " + file;
      const nlohmann::json j = parse_json_text(p.text, where);
      // The shipped presets are checked here once; a malformed one is a build
      // mistake that the scene tests catch.
      SceneReader r(j, where);
      Preset preset;
      preset.name = file.substr(0, file.size() - 5);
      preset.description = r.text("description", "");
      (void)r.object("scene");
      r.finish();
      preset.overrides = j.value("scene", nlohmann::json::object());
      out.push_back(std::move(preset));
    }
    std::sort(out.begin(), out.end(),
              [](const Preset& a, const Preset& b) { return a.name < b.name; });
    return out;
  }();
  return presets;
}

// Sections of a scene that a preset may set, by what the scene models.
std::vector<std::string> sections_of(const nlohmann::json& scene) {
  // A malformed kind or material type gets no preset sections: the scene
  // parser then names the key.
  if (!scene.is_object()) return {};
  const auto k = scene.find("kind");
  if (k != scene.end() && !k->is_string()) return {};
  const std::optional<SceneKind> kind =
      k == scene.end() ? kDefaultSceneKind : scene_kind_from_name(k->get<std::string>());
  const std::vector<std::string> ve = {"ve", "bonds", "contact", "dem", "driver"};
  if (kind == SceneKind::VeBiaxial) {
    auto s = ve;
    s.push_back("test");
    return s;
  }
  if (kind == SceneKind::FemBiaxial) {
    std::string material = "dem_ve";
    if (scene.contains("material") && scene["material"].is_object() &&
        scene["material"].contains("type") && scene["material"]["type"].is_string())
      material = scene["material"]["type"].get<std::string>();
    if (material != "dem_ve") return {"macro"};
    auto s = ve;
    s.push_back("macro");
    s.push_back("material");  // trial_start (how Newton iterates reach the VEs)
    return s;
  }
  return {};
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& p : all_presets()) names.push_back(p.name);
  return names;
}

const Preset& find_preset(const std::string& name) {
  for (const auto& p : all_presets())
    if (p.name == name) return p;
  std::string list;
  for (const auto& n : preset_names()) list += (list.empty() ? "" : ", ") + ("\"" + n + "\"");
  throw InputError("preset \"" + name + "\" is not one of " + list);
}

nlohmann::json preset_overrides_for(const nlohmann::json& scene, const std::string& name) {
  const Preset& p = find_preset(name);
  nlohmann::json out = nlohmann::json::object();
  for (const auto& section : sections_of(scene))
    if (p.overrides.contains(section)) out[section] = p.overrides[section];
  return out;
}

void merge_json(nlohmann::json& target, const nlohmann::json& patch) {
  if (!patch.is_object() || !target.is_object()) {
    target = patch;
    return;
  }
  for (auto it = patch.begin(); it != patch.end(); ++it) {
    if (it->is_object() && target.contains(it.key()) && target[it.key()].is_object()) {
      merge_json(target[it.key()], *it);
    } else {
      target[it.key()] = *it;
    }
  }
}

void apply_preset(nlohmann::json& scene, const std::string& name) {
  if (!scene.is_object()) throw InputError("--preset " + name + ": the scene is not a JSON object");
  merge_json(scene, preset_overrides_for(scene, name));
  scene["preset"] = name;
}

void resolve_scene_preset(nlohmann::json& scene, const std::string& where) {
  if (!scene.is_object() || !scene.contains("preset") || scene["preset"].is_null()) return;
  if (!scene["preset"].is_string()) {
    std::string list;
    for (const auto& n : preset_names()) list += (list.empty() ? "" : ", ") + ("\"" + n + "\"");
    throw InputError(where + ": preset must be one of " + list);
  }
  const std::string name = scene["preset"].get<std::string>();
  nlohmann::json base;
  try {
    base = preset_overrides_for(scene, name);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  merge_json(base, scene);  // the scene's own keys win over its preset
  scene = std::move(base);
}

}  // namespace femxdem
