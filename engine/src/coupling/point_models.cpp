#include "femxdem/coupling/point_models.hpp"

#include <string>
#include <utility>

#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/error.hpp"

namespace femxdem {

PointModels::PointModels(dem::VeModel model, dem::VeState prepared, double weak_pstar_factor)
    : model_(std::move(model)), prepared_(std::move(prepared)), weak_factor_(weak_pstar_factor) {}

void PointModels::set_weak_packing(dem::VeState prepared) {
  if (prepared.discs.size() != prepared_.discs.size())
    throw InputError("material.weak_packing_seed: the imperfection element's packing has " +
                     std::to_string(prepared.discs.size()) + " discs, the scene's " +
                     std::to_string(prepared_.discs.size()));
  weak_prepared_ = std::move(prepared);
}

dem::VeState PointModels::start_state(bool weak) const {
  return point_start_state(weak && weak_prepared_ ? *weak_prepared_ : prepared_, weak,
                           weak_factor_);
}

}  // namespace femxdem
