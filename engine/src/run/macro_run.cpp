#include "femxdem/run/macro_run.hpp"

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/bifurcation.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/memory_budget.hpp"
#include "femxdem/scene/fingerprint.hpp"

namespace femxdem {

namespace {

// The material of `scene`; `dem` is set when it is the DEM coupling.
std::unique_ptr<fem::Material> material_of(const MacroScene& scene, const MacroRunStart& start,
                                           DemMaterial*& dem) {
  if (!scene.uses_dem()) return make_macro_material(scene, start.preparation);
  std::unique_ptr<DemMaterial> m = start.prepared ? make_dem_material(scene, *start.prepared)
                                                  : make_dem_material(scene, start.preparation);
  dem = m.get();
  return m;
}

}  // namespace

MacroRun::MacroRun(const LoadedScene& loaded, const MacroRunStart& start)
    : MacroRun(loaded, parse_macro_scene(loaded), start) {}

MacroRun::MacroRun(const LoadedScene& loaded, MacroScene parsed, const MacroRunStart& start)
    : loaded_(loaded),
      scene_(std::move(parsed)),
      fingerprint_(scene_fingerprint(loaded_.json)),
      stop_(start.stop ? start.stop : std::make_shared<std::atomic<bool>>(false)) {
  check_macro_memory(scene_);
  material_ = material_of(scene_, start, dem_);
  material_->set_stop_flag(stop_.get());
  run_ = fem::biaxial_start(scene_.config, *material_);
  run_.bifurcation = scene_.output.bifurcation;
  if (start.checkpoint) restore_checkpoint(*start.checkpoint, run_, *material_);
  // The step the run starts at, before anything records it (steps.bin, the
  // explorer): biaxial_run finds it done.
  if (run_.bifurcation) fem::update_bifurcation(run_, *material_);
}

DemRunView* MacroRun::dem_view() {
  return dem_;
}
const DemRunView* MacroRun::dem_view() const {
  return dem_;
}

void MacroRun::advance() {
  // A closed-form material never looks at the flag: check between steps too.
  if (stop_requested()) throw RunStopped();
  fem::biaxial_advance(run_, *material_);
  // The explorer's live run: the indicator of every step (biaxial_run, which
  // does not come here, computes it at its Gauss output steps).
  if (run_.bifurcation) fem::update_bifurcation(run_, *material_);
}

std::string MacroRun::checkpoint_payload() const {
  return femxdem::checkpoint_payload(scene_.name, run_, *material_);
}

void MacroRun::write_checkpoint(const std::string& path) const {
  femxdem::write_checkpoint(path, fingerprint_, scene_.name, run_, *material_);
}

}  // namespace femxdem
