#include "femxdem/fem/material.hpp"

#include <vector>

#include "femxdem/error.hpp"

namespace femxdem::fem {

// The optional operators throw if called on a material that lacks them: the
// solver checks has_*() when the run starts, so reaching these is a bug.
void Material::analytic_tangent(std::span<const TrialRequest>, std::span<Tangent4>) {
  throw SimulationError("material '" + name() + "' has no analytic tangent");
}

void Material::elastic_operator(std::span<Tangent4>) const {
  throw SimulationError("material '" + name() + "' has no elastic operator");
}

std::vector<TrialRequest> point_requests(std::span<const Mat2> dF) {
  std::vector<TrialRequest> req(dF.size());
  for (std::size_t p = 0; p < dF.size(); ++p) req[p] = TrialRequest{static_cast<int>(p), dF[p]};
  return req;
}

void Material::advance(std::span<const Mat2> dF, std::span<Mat2> sigma) {
  trial(point_requests(dF), sigma);
}

void Material::mark_iterate() {
  if (continues_trials())
    throw SimulationError("material " + name() +
                          " continues its trials but cannot mark an iterate");
}

void Material::return_to_mark() {
  if (continues_trials())
    throw SimulationError("material " + name() +
                          " continues its trials but cannot return to a marked iterate");
}

Material::WorkCounters Material::evaluate_from_committed(std::span<const Mat2> dF,
                                                         std::span<Mat2> sigma) {
  if (continues_trials())
    throw SimulationError("material " + name() +
                          " continues its trials but cannot evaluate from the committed state "
                          "(newton.restart_check)");
  const WorkCounters before = work_counters();
  trial(point_requests(dF), sigma);
  const WorkCounters after = work_counters();
  return WorkCounters{after.ve_calls - before.ve_calls, after.dem_steps - before.dem_steps,
                      after.relax_capped - before.relax_capped,
                      after.ve_skipped - before.ve_skipped};
}

void Material::save(CheckpointWriter&) const {
  throw InputError("material " + name() + " cannot be checkpointed");
}

void Material::load(CheckpointReader&) {
  throw InputError("material " + name() + " cannot be checkpointed");
}

void Material::committed_scalars(int, std::span<double> out) const {
  if (!out.empty()) throw SimulationError("material '" + name() + "' has no output scalars");
}

}  // namespace femxdem::fem
