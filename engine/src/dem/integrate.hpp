#pragma once
// The integration pass of a DEM step (internal to step.cpp; public for tests).
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// What one pass over the discs learnt besides moving them.
struct IntegrationPass {
  double max_displacement2 = 0;  // largest |x − x_ref|² since the list was built
  bool finite = true;            // every new position and spin is finite
};

// Leapfrog with Cundall's local damping on the fluctuating motion, the cell
// going from st.h to h_new (the caller then sets st.h). The batched form is
// the same arithmetic disc by disc, vectorised (the maximum of a set does not
// depend on the order it is taken in): bit-identical to the reference.
IntegrationPass integrate_scalar(const VeModel& model, VeState& st, const Mat2& h_new, double spin);
IntegrationPass integrate_batched(const VeModel& model, VeState& st, const Mat2& h_new,
                                  double spin);

}  // namespace femxdem::dem
