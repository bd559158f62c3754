#pragma once
// Force evaluation of a VE (internal to the step; public for tests).
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/dem/step.hpp"

namespace femxdem::dem {

// Evaluates every neighbour-list pair at the current configuration, updates
// contact histories (with the increments since the last evaluation when
// `with_increments`), breaks bonds whose criterion is reached, and fills the
// disc resultants, and with StressSums::Compute state.stress and
// state.affine_stiffness (dem/step.hpp).
// Runs the kernel dem/kernel.hpp selects (the batched one where it covers the
// law); both give bit-identical results.
void compute_forces(const VeModel& model, VeState& state, bool with_increments,
                    StressSums sums = StressSums::Compute);

// The one-pass reference kernel (forces.cpp).
void compute_forces_scalar(const VeModel& model, VeState& state, bool with_increments,
                           StressSums sums = StressSums::Compute);

// The three-pass batched kernel (forces_batched.cpp), for laws it covers.
bool batched_law_covers(const ContactParams& contact);
void compute_forces_batched(const VeModel& model, VeState& state, bool with_increments,
                            StressSums sums = StressSums::Compute);

}  // namespace femxdem::dem
