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

// Reads the keys that describe a VE (seed, sigma3, ve, bonds, contact, dem,
// driver) into `out`, for scenes that embed VEs (the macro scenes).
class SceneReader;
void read_ve_sections(SceneReader& reader, const LoadedScene& scene, VeScene& out);
// Checks that need several keys or the file system (after read_ve_sections).
void check_ve_sections(const SceneReader& reader, const VeScene& s);

// Prepares the VE, or loads it from the packing file and sets its masses.
VeState make_ve_state(const VeScene& scene, PreparationReport* report = nullptr);

}  // namespace femxdem
