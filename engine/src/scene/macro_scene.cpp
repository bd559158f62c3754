#include "femxdem/scene/macro_scene.hpp"

#include <optional>

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/error.hpp"
#include "femxdem/scene/fem_config.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/registry.hpp"

namespace femxdem {

MacroScene parse_macro_scene(const LoadedScene& given) {
  // A scene built in memory may name a preset that load_scene never saw.
  LoadedScene scene = given;
  check_scene_shape(scene.json, scene.where);  // an object, no nulls (--set may have added one)
  resolve_scene_preset(scene.json, scene.where);
  SceneReader r(scene.json, scene.where);
  MacroScene s;
  s.name = scene.name;
  s.where = scene.where;
  {
    const std::string kind = scene_kind_name(SceneKind::FemBiaxial);
    r.choice("kind", kind, {kind});
  }
  r.text("description", "");
  r.choice("preset", "", preset_names());

  SceneReader material = r.object("material");
  s.material_type = material.choice("type", "dem_ve", {"dem_ve", "linear_elastic", "neo_hookean"});
  s.material_json = scene.json.value("material", nlohmann::json::object());
  if (s.uses_dem()) {
    FEMXDEM_READ_SETTINGS(material, s, FEMXDEM_DEM_MATERIAL_SETTINGS);
    SceneReader skip = material.object("elastic_skip");
    FEMXDEM_READ_SETTINGS(skip, s.elastic_skip, FEMXDEM_ELASTIC_SKIP_SETTINGS);
    skip.finish();
    material.finish();
    read_ve_sections(r, scene, s.ve);
  } else {
    // Closed-form laws: their keys are read (and checked) by the FEM side;
    // the VE sections make no sense here and are refused by finish().
    s.ve.dem.sigma3 = r.number("sigma3", s.ve.dem.sigma3, fem::kSigma3Min, fem::kSigma3Max);
    (void)fem::closed_form_material_from_json(s.material_json, scene.where, "material");
  }

  nlohmann::json macro = scene.json.value("macro", nlohmann::json::object());
  if (!macro.is_object()) r.fail("macro", "must be a JSON object");
  if (macro.contains("sigma3")) {
    r.fail("macro.sigma3", "is not a key here: the confining pressure is the top-level sigma3");
  }
  macro["sigma3"] = s.ve.dem.sigma3;
  SceneReader macro_reader = r.object("macro");
  // "macro.output" is read here (analysis outputs), the rest by the FEM side.
  const nlohmann::json output = macro.value("output", nlohmann::json::object());
  macro.erase("output");
  s.config = fem::biaxial_config_from_json(macro, scene.where, "macro");
  if (macro_reader.has("output") && !output.is_object())
    macro_reader.fail("output", "must be a JSON object");
  {
    SceneReader out(output, scene.where, "macro.output");
    s.output = read_macro_output(out, s.config.nx * s.config.ny);
    out.finish();
    if (s.output.snapshots() && !s.uses_dem())
      out.fail("ve_snapshots", "needs a DEM material (material.type \"dem_ve\")");
  }
  r.finish();
  if (s.weak_packing_seed != 0 && s.config.weak_element == 0)
    r.fail("material.weak_packing_seed",
           "= " + std::to_string(s.weak_packing_seed) +
               " needs an imperfection element: set macro.weak_element in [1, nx*ny]");
  // A VE call's strain is of a load step's order: the ramp-length check
  // takes the largest step the run will make, a schedule's included.
  s.ve.increment = s.config.load_step;
  s.ve.increment_key = "macro.load_step";
  for (std::size_t i = 0; i < s.config.load_schedule.size(); ++i)
    if (s.config.load_schedule[i].load_step > s.ve.increment) {
      s.ve.increment = s.config.load_schedule[i].load_step;
      s.ve.increment_key = "macro.load_schedule[" + std::to_string(i) + "]";
    }
  if (s.uses_dem()) check_ve_sections(r, s.ve);
  return s;
}

std::vector<SettingInfo> macro_settings_table() {
  return join_settings(
      {FEMXDEM_SETTING_INFOS("material", FEMXDEM_DEM_MATERIAL_SETTINGS),
       FEMXDEM_SETTING_INFOS("material.elastic_skip", FEMXDEM_ELASTIC_SKIP_SETTINGS),
       fem::biaxial_settings_table(),
       FEMXDEM_SETTING_INFOS("macro.output", FEMXDEM_MACRO_OUTPUT_SETTINGS),
       FEMXDEM_SETTING_INFOS("macro.output.ve_snapshots", FEMXDEM_VE_SNAPSHOT_SETTINGS)});
}

std::unique_ptr<fem::Material> make_macro_material(const MacroScene& scene,
                                                   dem::PreparationReport* report) {
  if (!scene.uses_dem()) {
    return fem::closed_form_material_from_json(scene.material_json, scene.where, "material");
  }
  return make_dem_material(scene, report);
}

std::unique_ptr<DemMaterial> make_dem_material(const MacroScene& scene,
                                               dem::PreparationReport* report) {
  if (!scene.uses_dem())
    throw InputError(scene.where + ": material.type is \"" + scene.material_type +
                     "\", not \"dem_ve\"");
  return make_dem_material(scene, make_ve_state(scene.ve, report));
}

std::unique_ptr<DemMaterial> make_dem_material(const MacroScene& scene, dem::VeState prepared) {
  const dem::VeModel model = dem::make_ve_model(scene.ve.dem, prepared.discs);
  // material.weak_packing_seed: the imperfection element's VEs are prepared
  // like every other, from another seed. Each process prepares it from the
  // scene (ve_start.bin holds the scene's packing only): preparation is
  // deterministic, so replay and MPI workers get the same VE.
  std::optional<dem::VeState> weak_packing;
  if (scene.weak_packing_seed != 0) {
    VeScene other = scene.ve;
    other.packing.seed = scene.weak_packing_seed;
    weak_packing = make_ve_state(other);
  }
  std::optional<dem::VeModel> weak_model;
  if (scene.weak_friction_factor != 1.0 || weak_packing) {
    dem::DemSettings weak = scene.ve.dem;
    weak.friction *= scene.weak_friction_factor;
    weak_model = dem::make_ve_model(weak, weak_packing ? weak_packing->discs : prepared.discs);
  }
  PointModels points(model, std::move(prepared), scene.weak_pstar_factor);
  if (weak_model) points.set_weak_model(*weak_model);
  if (weak_packing) points.set_weak_packing(std::move(*weak_packing));
  return std::make_unique<DemMaterial>(std::move(points), scene.ve.driver, scene.continue_trials(),
                                       scene.elastic_skip);
}

}  // namespace femxdem
