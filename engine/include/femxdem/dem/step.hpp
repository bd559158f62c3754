#pragma once
// One explicit DEM time step of a Volume Element in its deforming periodic cell.
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/neighbors.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// How the cell moves during one step: h ← E·h; every disc also turns by
// `spin` (the rotation part of E), so that a rigid rotation of the cell is a
// rigid rotation of the whole assembly and loads no contact.
struct CellMotion {
  Mat2 E = Mat2::Identity();
  double spin = 0;  // [rad]
};

// Advances the state by one time step, rebuilding the neighbour list
// (dem/neighbors.hpp, `ws` its scratch) when it may have expired. Throws
// SimulationError (naming the disc or contact) on non-finite values or
// runaway overlap.
void ve_step(const VeModel& model, VeState& state, VeWorkspace& ws, const CellMotion& motion);

// Observes the forces of the current configuration without changing the
// state's future: fills discs.fx/fy/torque, state.stress and the normal force
// of contacts that stay active (computed on a copy, increments taken as zero).
void ve_evaluate_forces(const VeModel& model, VeState& state);

// Unbalanced-force ratio: mean |resultant force on a disc| / mean |contact
// normal force| over active contacts (0 when there is no contact force).
double unbalanced_force_ratio(const VeState& state);

}  // namespace femxdem::dem
