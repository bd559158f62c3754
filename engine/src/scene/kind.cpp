#include "femxdem/scene/kind.hpp"

#include "femxdem/error.hpp"
#include "femxdem/scene/registry.hpp"

namespace femxdem {

const char* scene_kind_name(SceneKind kind) {
  switch (kind) {
    case SceneKind::VeBiaxial:
      return "ve-biaxial";
    case SceneKind::FemBiaxial:
      return "fem-biaxial";
  }
  return "?";
}

std::optional<SceneKind> scene_kind_from_name(const std::string& name) {
  for (SceneKind k : {SceneKind::VeBiaxial, SceneKind::FemBiaxial})
    if (name == scene_kind_name(k)) return k;
  return std::nullopt;
}

SceneKind scene_kind(const nlohmann::json& scene, const std::string& where) {
  check_scene_shape(scene, where);
  const auto it = scene.find("kind");
  if (it == scene.end()) return kDefaultSceneKind;
  const std::string kind = it->is_string() ? it->get<std::string>() : it->dump();
  if (const auto k = it->is_string() ? scene_kind_from_name(kind) : std::nullopt) return *k;
  throw InputError(where + ": kind = " + (it->is_string() ? "\"" + kind + "\"" : kind) +
                   " is not one of \"" + scene_kind_name(SceneKind::VeBiaxial) + "\", \"" +
                   scene_kind_name(SceneKind::FemBiaxial) + "\"");
}

}  // namespace femxdem
