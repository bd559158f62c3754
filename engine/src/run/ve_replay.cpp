// Replaying one Gauss point's VE (run/ve_replay.hpp).
#include "femxdem/run/ve_replay.hpp"

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/ve_keyframes.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/ve_scene.hpp"

namespace femxdem {

VeReplay::VeReplay(const MacroScene& scene, std::uint64_t fingerprint, const std::string& dir)
    : log_(read_ve_paths(dir, fingerprint)),
      dir_(dir),
      fingerprint_(fingerprint),
      where_(dir + "/" + kVePathsFile) {
  check_scene(scene);
  dem::VeState prepared;
  if (!read_ve_start(dir, fingerprint, prepared)) {
    prepared = make_ve_state(scene.ve);  // ve_start.bin missing: the run's preparation again
    prepared_again_ = true;
  }
  make_material(scene, std::move(prepared),
                prepared_again_ ? "the one this femxdem prepares for the scene "
                                  "(ve_start.bin is missing)"
                                : dir + "/" + kVeStartFile);
}

VeReplay::VeReplay(const MacroScene& scene, VePathsLog log, dem::VeState prepared)
    : log_(std::move(log)), where_("VE paths (in memory)") {
  check_scene(scene);
  make_material(scene, std::move(prepared), "the prepared VE given");
}

void VeReplay::check_scene(const MacroScene& scene) const {
  if (!scene.uses_dem())
    throw InputError(scene.where + ": material.type is \"" + scene.material_type +
                     "\"; only DEM runs record VE paths");
  const std::size_t points = 4 * static_cast<std::size_t>(scene.config.nx * scene.config.ny);
  if (log_.points() != points)
    throw InputError(where_ + ": holds " + std::to_string(log_.points()) +
                     " Gauss points, the scene's mesh has " + std::to_string(points));
}

void VeReplay::make_material(const MacroScene& scene, dem::VeState prepared,
                             const std::string& start) {
  if (ve_start_hash(prepared) != log_.header.start_hash)
    throw InputError(where_ + ": recorded from another prepared VE than " + start);
  material_ = make_dem_material(scene, std::move(prepared));
}

VeReplay::~VeReplay() = default;

dem::VeState VeReplay::replay(int point, int step, const Progress& progress,
                              const std::atomic<bool>* stop) const {
  return replay(point, step, AtStep{}, progress, stop);
}

dem::VeState VeReplay::start_state(int point) const {
  if (point < 0 || static_cast<std::size_t>(point) >= points())
    throw InputError("replay: Gauss point " + std::to_string(point) + " is not in the mesh (" +
                     std::to_string(points()) + " points)");
  return material_->start_state(log_.header.weak[static_cast<std::size_t>(point)] != 0);
}

dem::VeState VeReplay::replay(int point, int step, const AtStep& at_step, const Progress& progress,
                              const std::atomic<bool>* stop, From* from, bool keyframes) const {
  return run(point, step, Known{}, keyframes, at_step, progress, stop, from);
}

dem::VeState VeReplay::replay_from(int point, int step, const Known& known, const AtStep& at_step,
                                   const Progress& progress, const std::atomic<bool>* stop,
                                   From* from) const {
  return run(point, step, known, true, at_step, progress, stop, from);
}

dem::VeState VeReplay::run(int point, int step, const Known& known, bool keyframes,
                           const AtStep& at_step, const Progress& progress,
                           const std::atomic<bool>* stop, From* from) const {
  if (point < 0 || static_cast<std::size_t>(point) >= points())
    throw InputError("replay: Gauss point " + std::to_string(point) + " is not in the mesh (" +
                     std::to_string(points()) + " points)");
  if (step < 0 || step > last_step())
    throw InputError(where_ + ": holds committed steps 0 … " + std::to_string(last_step()) +
                     ", not step " + std::to_string(step));
  const auto p = static_cast<std::size_t>(point);
  const bool weak = log_.header.weak[p] != 0;
  const dem::VeModel& model = material_->model_for(weak);
  int end = 0;  // sub-steps up to `step`
  while (end < static_cast<int>(log_.substeps.size()) &&
         log_.substeps[static_cast<std::size_t>(end)].step <= step)
    ++end;
  // From the nearest keyframe at or before `step` (its path hash matched
  // the log: the same chain, so the same bits from there on), else step 0.
  From start;
  std::optional<VeKeyframe> kf;
  if (keyframes && !dir_.empty())
    kf = find_ve_keyframe(dir_, fingerprint_, log_, p, step, &start.note);
  int first = 0;
  dem::VeState ve;
  if (known.ve && known.step <= step && known.step > (kf ? kf->step : 0)) {
    kf.reset();  // the VE given is later: from there
    while (first < end && log_.substeps[static_cast<std::size_t>(first)].step <= known.step)
      ++first;
    if (first == 0 || log_.substeps[static_cast<std::size_t>(first) - 1].step != known.step)
      throw InputError(where_ + ": no committed step " + std::to_string(known.step) +
                       " to replay from");
    start.step = known.step;
    ve = *known.ve;
  } else if (kf) {
    first = static_cast<int>(kf->substeps);
    start.step = kf->step;
    start.keyframe = true;
    ve = std::move(kf->ve);
  } else {
    ve = material_->start_state(weak);
  }
  if (from) *from = start;
  if (at_step) at_step(start.step, ve);
  const int total = end - first;
  for (int k = first; k < end; ++k) {
    const VePathsSubstep& s = log_.substeps[static_cast<std::size_t>(k)];
    apply_ve_path(model, ve, s.path(p), material_->driver(), stop);
    if (at_step) at_step(s.step, ve);
    if (progress) progress(k + 1 - first, total);
  }
  return ve;
}

}  // namespace femxdem
