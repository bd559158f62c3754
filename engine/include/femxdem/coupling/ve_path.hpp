#pragma once
// How a Gauss point's VE gets from one committed state to the next, as data,
// so that the VE of any point at any committed step can be rebuilt by
// replaying that one point (run/ve_replay.hpp, docs/replay.md).
//
// A committed VE is the end of a chain of VE calls, not one call with the
// committed ΔF: with continuing trials (fem::Material::continues_trials) the
// attempt's first iterate is applied to the committed VE, and each later
// iterate only as the correction (I + ΔF_k)(I + ΔF_{k−1})⁻¹ − I to the
// previous iterate's VE. begin_attempt() (a new attempt, a cut, a final
// restart) starts a new chain from the committed VE. A VePath is that chain,
// the increments exactly as they were handed to the VE (bits, not the ΔF
// they came from): the first is applied to the point's previous committed
// VE, each next to the end state of the one before. That is the only shape a
// commit can have, so no per-increment "start" flag is needed.
//
// apply_ve_increment is the one VE call DemMaterial makes, and apply_ve_path
// replays a chain with it, so the run and a replay cannot drift apart.
#include <atomic>
#include <span>
#include <vector>

#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem {

using VePath = std::vector<Mat2>;

// One VE call: `dF` applied to `state` with a fresh workspace (the
// workspace holds nothing that reaches the result, and a fresh one makes
// that independent of which thread ran the call before).
dem::IncrementReport apply_ve_increment(const dem::VeModel& model, dem::VeState& state,
                                        const Mat2& dF, const dem::DriverSettings& driver);

// Applies every increment of `path` in order. If `stop` is raised, throws
// RunStopped before the next increment (`state` is then mid-path).
void apply_ve_path(const dem::VeModel& model, dem::VeState& state, std::span<const Mat2> path,
                   const dem::DriverSettings& driver, const std::atomic<bool>* stop = nullptr);

// The VE a Gauss point starts from: the prepared VE, with every bond's p*
// scaled by `weak_pstar_factor` in the imperfection element (`weak`).
dem::VeState point_start_state(const dem::VeState& prepared, bool weak, double weak_pstar_factor);

}  // namespace femxdem
