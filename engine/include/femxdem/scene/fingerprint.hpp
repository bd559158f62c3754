#pragma once
// The fingerprint of a resolved scene, which checkpoints and a run's
// journals carry so that a file written for another scene is refused:
// FNV-1a 64 of scene.dump() (presets and --set overrides applied; keys
// sorted, so the text is canonical).
#include <cstdint>
#include <nlohmann/json.hpp>

namespace femxdem {

std::uint64_t scene_fingerprint(const nlohmann::json& scene);

}  // namespace femxdem
