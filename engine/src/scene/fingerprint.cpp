#include "femxdem/scene/fingerprint.hpp"

#include <string>

#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem {

std::uint64_t scene_fingerprint(const nlohmann::json& scene) {
  const std::string text = scene.dump();
  return fnv1a64(text.data(), text.size());
}

}  // namespace femxdem
