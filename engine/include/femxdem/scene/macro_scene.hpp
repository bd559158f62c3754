#pragma once
#include <cstdint>
// A macro (FEM) biaxial scene: the FEM problem under "macro", the material
// under "material", and — for a DEM material — the VE keys shared with the
// single-VE scenes (seed, sigma3, ve, bonds, contact, dem, driver). Keys,
// defaults and ranges: docs/scenes.md.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/scene/macro_output_settings.hpp"
#include "femxdem/scene/ve_scene.hpp"

namespace femxdem {

struct MacroScene {
  std::string name;
  fem::BiaxialConfig config;
  std::string material_type;          // "dem_ve", "linear_elastic", "neo_hookean"
  nlohmann::json material_json;       // the "material" object (closed-form laws read it)
  double weak_pstar_factor = 1.0;     // dem_ve: p* scale in the imperfection element
  double weak_friction_factor = 1.0;  // dem_ve: μ scale in the imperfection element
  // dem_ve: the packing seed of the imperfection element's VEs (0 = the
  // scene's own packing): a different packing in one element, the trigger
  // of Shahin et al. (2016), with or without the two factors above.
  std::uint64_t weak_packing_seed = 0;
  bool continue_trials = false;  // dem_ve: material.trial_start "last_iterate" (docs/solver.md)
  // dem_ve: material.elastic_skip (DemMaterial's ElasticSkipSettings,
  // docs/performance.md "Elastic skip"): enabled, check_every, safety.
  bool elastic_skip = false;
  int elastic_skip_check_every = 10;
  double elastic_skip_safety = 2.0;
  double elastic_skip_tolerance = 0.0;
  VeScene ve;  // dem_ve: how every Gauss point's VE is made
  MacroOutputSettings
      output;  // "macro.output": fabric.csv, VE snapshots (macro_output_settings.hpp)
  std::string where;
  bool uses_dem() const { return material_type == "dem_ve"; }
};

MacroScene parse_macro_scene(const LoadedScene& scene);

// Builds the material; for dem_ve, prepares (or loads) the one VE that every
// Gauss point starts from.
std::unique_ptr<fem::Material> make_macro_material(const MacroScene& scene,
                                                   dem::PreparationReport* report = nullptr);
// The DEM coupling of a "dem_ve" scene (InputError for another material).
class DemMaterial;
std::unique_ptr<DemMaterial> make_dem_material(const MacroScene& scene,
                                               dem::PreparationReport* report = nullptr);
// The same from a VE prepared before (make_ve_state(scene.ve)).
std::unique_ptr<DemMaterial> make_dem_material(const MacroScene& scene, dem::VeState prepared);

}  // namespace femxdem
