#pragma once
// One explicit DEM time step of a Volume Element in its deforming periodic cell.
#include <vector>

#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// How the cell moves during one step: h ← E·h; every disc also turns by
// `spin` (the rotation part of E), so that a rigid rotation of the cell is a
// rigid rotation of the whole assembly and loads no contact.
struct CellMotion {
  Mat2 E = Mat2::Identity();
  double spin = 0;  // [rad]
};

// Scratch space reused across steps so the step loop never allocates.
struct VeWorkspace {
  std::vector<std::int32_t> bin_head, bin_next;
  std::vector<std::uint64_t> keys;
  std::vector<std::int32_t> cand_shx, cand_shy;
  ContactArrays scratch;
};

// Advances the state by one time step. Throws SimulationError (naming the
// disc or contact) on non-finite values or runaway overlap.
void ve_step(const VeModel& model, VeState& state, VeWorkspace& ws, const CellMotion& motion);

// Rebuilds the neighbour list (contact candidates within the skin, plus every
// intact bond) and carries contact histories over. Called by ve_step when the
// list could have become invalid; public for preparation and tests.
void rebuild_neighbors(const VeModel& model, VeState& state, VeWorkspace& ws);

// Observes the forces of the current configuration without changing the
// state's future: fills discs.fx/fy/torque, state.stress and the normal force
// of contacts that stay active (computed on a copy, increments taken as zero).
void ve_evaluate_forces(const VeModel& model, VeState& state);

// Unbalanced-force ratio: mean |resultant force on a disc| / mean |contact
// normal force| over active contacts (0 when there is no contact force).
double unbalanced_force_ratio(const VeState& state);

}  // namespace femxdem::dem
