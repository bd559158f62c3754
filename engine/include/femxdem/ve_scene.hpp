#pragma once
// A single-VE scene: how the VE is made (prepared or loaded) and the biaxial
// test run on it. Keys, defaults and ranges: docs/scenes.md.
#include <string>

#include "femxdem/scene_registry.hpp"
#include "femxdem/ve_biaxial.hpp"
#include "femxdem/ve_prepare.hpp"

namespace femxdem {

struct VeScene {
  std::string name;
  PackingSettings packing;
  BondSettings bonds;
  DemSettings dem;
  DriverSettings driver;
  BiaxialSettings test;
  std::string packing_file;  // if set, the VE is loaded instead of prepared (absolute path)
};

// Validates everything; throws InputError naming the key and the range.
VeScene parse_ve_scene(const LoadedScene& scene);

// Prepares the VE, or loads it from the packing file and sets its masses.
VeState make_ve_state(const VeScene& scene, PreparationReport* report = nullptr);

}  // namespace femxdem
