#pragma once
// Force evaluation of a VE (internal to the step; public for tests).
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// Evaluates every neighbour-list pair at the current configuration, updates
// contact histories (with the increments since the last evaluation when
// `with_increments`), breaks bonds whose criterion is reached, and fills the
// disc resultants, state.stress and state.affine_stiffness.
void compute_forces(const VeModel& model, VeState& state, bool with_increments);

}  // namespace femxdem::dem
