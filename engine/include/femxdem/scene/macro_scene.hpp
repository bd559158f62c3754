#pragma once
#include <cstdint>
// A macro (FEM) biaxial scene: the FEM problem under "macro", the material
// under "material", and — for a DEM material — the VE keys shared with the
// single-VE scenes (seed, sigma3, ve, bonds, contact, dem, driver). Keys,
// defaults and ranges: docs/scenes.md.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "femxdem/coupling/elastic_skip_settings.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/scene/macro_output_settings.hpp"
#include "femxdem/scene/ve_scene.hpp"

namespace femxdem {

// material.trial_start: where a Newton iterate's VE starts (docs/solver.md).
enum class TrialStart { Committed, LastIterate };
FEMXDEM_SETTING_CHOICES(TrialStart, {TrialStart::Committed, "committed"},
                        {TrialStart::LastIterate, "last_iterate"})

// The keys material.* of a dem_ve material, one table
// (femxdem/settings_table.hpp; material.elastic_skip.* is
// coupling/elastic_skip_settings.hpp's):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// weak_packing_seed: every process prepares the imperfection element's VEs
// from the scene (ve_start.bin holds the scene's packing only), and
// preparation is deterministic, so replay and MPI workers get the same VE.
#define FEMXDEM_DEM_MATERIAL_SETTINGS(X)                                                         \
  X(double, weak_pstar_factor, 1.0, 0, 1, false, "",                                             \
    "dem_ve: every bond's p* in `macro.weak_element` is scaled by this (the localisation "       \
    "trigger)")                                                                                  \
  X(double, weak_friction_factor, 1.0, 0, 1, true, "",                                           \
    "dem_ve: the friction coefficient μ of the VEs in `macro.weak_element` is scaled by this "  \
    "(with it μr = μ·l too): a trigger that lasts after the cement is gone "                  \
    "([solver.md](solver.md#the-trigger))")                                                      \
  X(int, weak_packing_seed, 0, 0, 2147483647, false, "",                                         \
    "dem_ve: the VEs of `macro.weak_element` are prepared like every other VE but from this "    \
    "packing seed instead of the scene's `seed` (0 = the scene's packing): a different "         \
    "packing in one element, the trigger of Shahin et al. (2016), alone (set "                   \
    "`weak_pstar_factor` 1) or with the factors above; needs `macro.weak_element` ≥ 1. Every " \
    "process prepares it from the scene (`ve_start.bin` holds the scene's packing only), so "    \
    "replay and MPI workers get the same VE")                                                    \
  X(TrialStart, trial_start, TrialStart::Committed, 0, 0, false, "",                             \
    "dem_ve: where a Newton iterate's VE starts. `committed`: every iterate re-runs the "        \
    "whole increment from the committed VE (the paper's; its answers jump under tiny changes "   \
    "of ΔF after the peak). `last_iterate`: it continues from the previous iterate's VE with "  \
    "only the correction, and the step commits the last iterate ([solver.md](solver.md)). "      \
    "Every shipped DEM scene uses `last_iterate`")

struct MacroScene {
  std::string name;
  fem::BiaxialConfig config;
  std::string material_type;     // "dem_ve", "linear_elastic", "neo_hookean"
  nlohmann::json material_json;  // the "material" object (closed-form laws read it)
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_DEM_MATERIAL_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
  ElasticSkipSettings elastic_skip;  // dem_ve: material.elastic_skip
  VeScene ve;                        // dem_ve: how every Gauss point's VE is made
  MacroOutputSettings
      output;  // "macro.output": fabric.csv, VE snapshots (macro_output_settings.hpp)
  std::string where;
  bool uses_dem() const {
    return material_type == "dem_ve";
  }
  bool continue_trials() const {
    return trial_start == TrialStart::LastIterate;
  }
};

MacroScene parse_macro_scene(const LoadedScene& scene);

// The rows of the macro settings tables (macro.*, macro.newton.*,
// macro.tangent.*, macro.output.*, material.*), keys in full, as
// ve_settings_table() gives the VE ones.
std::vector<SettingInfo> macro_settings_table();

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
