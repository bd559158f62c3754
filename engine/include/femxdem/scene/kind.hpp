#pragma once
// What a scene models, from its "kind" key (docs/scenes.md): the one place
// that names the kinds and the default, so front ends switch on an enum
// instead of comparing strings.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace femxdem {

enum class SceneKind {
  VeBiaxial,   // "ve-biaxial": one Volume Element under a biaxial test
  FemBiaxial,  // "fem-biaxial": the macro biaxial test on a Q8 mesh
};

// A scene without "kind" is a single-VE scene: the first scenes were.
inline constexpr SceneKind kDefaultSceneKind = SceneKind::VeBiaxial;

// "ve-biaxial" or "fem-biaxial".
const char* scene_kind_name(SceneKind kind);
// The kind a name spells, or nothing.
std::optional<SceneKind> scene_kind_from_name(const std::string& name);

// The scene's kind (kDefaultSceneKind without the key); InputError naming
// `where` for a scene that is not an object or has a null, and for a kind
// that is not one of the names above (another string, a number).
SceneKind scene_kind(const nlohmann::json& scene, const std::string& where);

}  // namespace femxdem
