#pragma once
// What each Gauss point's VE starts from and runs with: the prepared VE and
// the VE model, or, inside the imperfection element (the "weak" points),
// the prepared VE with every bond's p* scaled (material.weak_pstar_factor),
// optionally its own packing (material.weak_packing_seed) and its own model
// (material.weak_friction_factor). Its own class because three users must
// agree on it bit for bit: the material's allocate() and every VE call, and
// a replay of a point's path (run/ve_replay.hpp), which has no material
// state beyond this.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem {

class PointModels {
 public:
  PointModels(dem::VeModel model, dem::VeState prepared, double weak_pstar_factor);

  // The weak points' model, if it differs from the others'.
  void set_weak_model(dem::VeModel weak) { weak_model_ = std::move(weak); }
  // The weak points' own packing, with as many discs as the scene's
  // (InputError naming material.weak_packing_seed otherwise).
  void set_weak_packing(dem::VeState prepared);

  // Which of `weak.size()` points are weak (the material's allocate()).
  void assign(std::vector<std::uint8_t> weak) { weak_ = std::move(weak); }
  bool weak(std::size_t point) const { return weak_[point] != 0; }

  // A weak point's or another point's start state and model.
  dem::VeState start_state(bool weak) const;
  const dem::VeModel& model_for(bool weak) const {
    return weak && weak_model_ ? *weak_model_ : model_;
  }
  // Point p's model (after assign()).
  const dem::VeModel& model_of(std::size_t point) const { return model_for(weak(point)); }
  // The scene's model and prepared VE (not the weak points' own).
  const dem::VeModel& model() const { return model_; }
  const dem::VeState& prepared() const { return prepared_; }

 private:
  dem::VeModel model_;
  std::optional<dem::VeModel> weak_model_;  // set_weak_model
  dem::VeState prepared_;
  std::optional<dem::VeState> weak_prepared_;  // set_weak_packing
  double weak_factor_;                         // p* factor of the weak points' bonds
  std::vector<std::uint8_t> weak_;             // [points] in the imperfection element
};

}  // namespace femxdem
