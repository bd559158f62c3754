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

// Whether a step sums the Love–Weber stress and the affine stiffness over its
// pairs. They feed nothing in the step itself (forces, histories and bonds are
// the same either way), so a step whose stress no one reads skips them, as
// LAMMPS computes its virial only on the steps that output it: the driver
// reads the stress at its equilibrium checks, at the end of a ramp, in an
// averaging window and, with a stress-controlled servo, at every step
// (dem/driver.cpp). `Skip` leaves state.stress and state.affine_stiffness as
// the last step that summed them left them.
enum class StressSums { Compute, Skip };

// Advances the state by one time step, rebuilding the neighbour list
// (dem/neighbors.hpp, `ws` its scratch) when it may have expired. Throws
// SimulationError (naming the disc or contact) on non-finite values or
// runaway overlap.
void ve_step(const VeModel& model, VeState& state, VeWorkspace& ws, const CellMotion& motion,
             StressSums sums = StressSums::Compute);

// Observes the forces of the current configuration without changing the
// state's future: fills discs.fx/fy/torque, state.stress and the normal force
// of contacts that stay active (computed on a copy, increments taken as zero).
void ve_evaluate_forces(const VeModel& model, VeState& state);

// Unbalanced-force ratio: mean |resultant force on a disc| / mean |contact
// normal force| over active contacts (0 when there is no contact force).
double unbalanced_force_ratio(const VeState& state);

}  // namespace femxdem::dem
