#pragma once
// The neighbour list of a VE (implemented in dem/neighbors.cpp): contact
// candidates within the skin, plus every intact bond, found in the deforming
// periodic cell, with the contact histories carried over from the previous
// list. Public because scene preparation (scene/ve_scene.cpp) and the tests
// build lists of their own; ve_step rebuilds it when it may have expired.
#include <cstdint>
#include <vector>

#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// Scratch space of the neighbour search, reused across steps so the step
// loop never allocates.
struct VeWorkspace {
  std::vector<std::int32_t> bin_head, bin_next;
  std::vector<std::uint64_t> keys;
  ContactArrays scratch;
};

// Rebuilds the neighbour list (contact candidates within the skin, plus every
// intact bond) and carries contact histories over.
void rebuild_neighbors(const VeModel& model, VeState& state, VeWorkspace& ws);

}  // namespace femxdem::dem
