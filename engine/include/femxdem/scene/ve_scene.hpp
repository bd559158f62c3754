#pragma once
// A single-VE scene: how the VE is made (prepared or loaded) and the biaxial
// test run on it. Keys, defaults and ranges: docs/scenes.md.
#include <string>
#include <vector>

#include "femxdem/dem/biaxial.hpp"
#include "femxdem/dem/prepare.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/settings_table.hpp"

namespace femxdem {

struct VeScene {
  std::string name;
  dem::PackingSettings packing;
  dem::BondSettings bonds;
  dem::DemSettings dem;
  dem::DriverSettings driver;
  dem::BiaxialSettings test;
  std::string packing_file;  // if set, the VE is loaded instead of prepared (absolute path)
  // The largest strain one VE call is given (test.strain_increment, or
  // macro.load_step for a macro scene) and its key: with the time step and
  // the inertial number it sets the ramp's length, which is bounded.
  double increment = 1e-4;
  std::string increment_key = "test.strain_increment";
  std::string where;  // the scene, for messages
};

// At most this many DEM steps in the ramp of one increment: beyond, a run
// would not end (a tiny driver.inertial_number or dem.time_step_factor).
inline constexpr double kMaxRampSteps = 1e7;
// InputError naming the keys if the ramp of `scene.increment` under `model`
// would be longer than kMaxRampSteps.
void check_ramp_length(const VeScene& scene, const dem::VeModel& model);

// Validates everything; throws InputError naming the key and the range.
VeScene parse_ve_scene(const LoadedScene& scene);

// Reads the keys that describe a VE (seed, sigma3, ve, bonds, contact, dem,
// driver) into `out`, for scenes that embed VEs (the macro scenes).
class SceneReader;
void read_ve_sections(SceneReader& reader, const LoadedScene& scene, VeScene& out);
// Checks that need several keys or the file system (after read_ve_sections).
void check_ve_sections(const SceneReader& reader, const VeScene& s);

// The rows of the settings tables a VE is read with (contact.*, dem.*,
// driver.*; femxdem/settings_table.hpp), in reading order: docs/scenes.md's
// rows for these keys are setting_markdown_row of each.
std::vector<SettingInfo> ve_settings_table();

// Prepares the VE, or loads it from the packing file and sets its masses.
dem::VeState make_ve_state(const VeScene& scene, dem::PreparationReport* report = nullptr);

}  // namespace femxdem
