#include "femxdem/scene/ve_scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "dem/forces.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/neighbors.hpp"
#include "femxdem/dem/packing_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/scene/fem_config.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/settings_table.hpp"

namespace femxdem {
namespace {

void read_packing(SceneReader r, VeScene& s, const LoadedScene& scene) {
  FEMXDEM_READ_SETTINGS(r, s.packing, FEMXDEM_PACKING_SETTINGS);
  const std::string file = r.text("packing_file", "");
  if (!file.empty()) {
    std::filesystem::path path(file);
    if (path.is_relative()) path = std::filesystem::path(scene.folder) / path;
    s.packing_file = path.string();
  }
  r.finish();
}

void read_bonds(SceneReader r, VeScene& s) {
  FEMXDEM_READ_SETTINGS(r, s.bonds, FEMXDEM_BOND_SETTINGS);
  r.finish();
}

void read_contact(SceneReader r, VeScene& s) {
  FEMXDEM_READ_SETTINGS(r, s.dem, FEMXDEM_CONTACT_SETTINGS);
  r.finish();
}

void read_dem(SceneReader r, VeScene& s) {
  FEMXDEM_READ_SETTINGS(r, s.dem, FEMXDEM_DEM_SETTINGS);
  r.finish();
}

void read_driver(SceneReader r, VeScene& s) {
  dem::DriverSettings& d = s.driver;
  FEMXDEM_READ_SETTINGS(r, d, FEMXDEM_DRIVER_SETTINGS);
  r.finish();
  if (d.average_last_steps > 0 && d.fixed_relax_steps == 0)
    r.fail("average_last_steps",
           "needs driver.fixed_relax_steps > 0 (it averages the end of a fixed relaxation)");
  if (d.tangent_relax_steps > 0 && d.fixed_relax_steps > 0)
    r.fail("tangent_relax_steps",
           "needs driver.fixed_relax_steps = 0 (with a fixed relaxation every call already has "
           "one length)");
  if (d.average_last_steps > d.fixed_relax_steps)
    r.fail("average_last_steps", "= " + std::to_string(d.average_last_steps) +
                                     ": must be in [0, driver.fixed_relax_steps = " +
                                     std::to_string(d.fixed_relax_steps) + "]");
}

void read_test(SceneReader r, VeScene& s) {
  dem::BiaxialSettings& t = s.test;
  FEMXDEM_READ_SETTINGS(r, t, FEMXDEM_VE_TEST_SETTINGS);
  t.snapshot_strains = r.number_list("snapshots", {0.003, 0.0115, 0.06}, 0, 0.5);
  // Each snapshot is a copy of the VE held until the end.
  if (t.snapshot_strains.size() > 1000)
    r.fail("snapshots",
           "has " + std::to_string(t.snapshot_strains.size()) + " strains; at most 1000");
  r.finish();
}

}  // namespace

std::vector<SettingInfo> ve_settings_table() {
  return join_settings({FEMXDEM_SETTING_INFOS("ve", FEMXDEM_PACKING_SETTINGS),
                        FEMXDEM_SETTING_INFOS("bonds", FEMXDEM_BOND_SETTINGS),
                        FEMXDEM_SETTING_INFOS("contact", FEMXDEM_CONTACT_SETTINGS),
                        FEMXDEM_SETTING_INFOS("dem", FEMXDEM_DEM_SETTINGS),
                        FEMXDEM_SETTING_INFOS("driver", FEMXDEM_DRIVER_SETTINGS),
                        FEMXDEM_SETTING_INFOS("test", FEMXDEM_VE_TEST_SETTINGS)});
}

void read_ve_sections(SceneReader& r, const LoadedScene& scene, VeScene& s) {
  s.name = scene.name;
  s.where = scene.where;
  s.packing.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, 2147483647));
  s.dem.sigma3 = r.number("sigma3", s.dem.sigma3, fem::kSigma3Min, fem::kSigma3Max);
  read_packing(r.object("ve"), s, scene);
  read_bonds(r.object("bonds"), s);
  read_contact(r.object("contact"), s);
  read_dem(r.object("dem"), s);
  read_driver(r.object("driver"), s);
}

VeScene parse_ve_scene(const LoadedScene& given) {
  // A scene built in memory may name a preset that load_scene never saw.
  LoadedScene scene = given;
  check_scene_shape(scene.json, scene.where);  // an object, no nulls (--set may have added one)
  resolve_scene_preset(scene.json, scene.where);
  SceneReader r(scene.json, scene.where);
  VeScene s;
  {
    const std::string kind = scene_kind_name(SceneKind::VeBiaxial);
    r.choice("kind", kind, {kind});
  }
  r.text("description", "");
  r.choice("preset", "", preset_names());
  read_ve_sections(r, scene, s);
  read_test(r.object("test"), s);
  s.increment = s.test.strain_increment;
  r.finish();
  // Consistency that no single key can check, reported with the keys involved.
  if (s.test.strain_increment > s.test.axial_strain) {
    r.fail("test.strain_increment", "must not exceed test.axial_strain");
  }
  // The increments are counted in an int, and each costs DEM steps: a tiny
  // increment inside (0, 0.05] would overflow the count and run none.
  if (const double n = std::ceil(s.test.axial_strain / s.test.strain_increment - 1e-9);
      !(n <= dem::kMaxIncrements)) {
    std::ostringstream msg;
    msg << "= " << s.test.strain_increment << " gives " << n
        << " increments to test.axial_strain = " << s.test.axial_strain << ", more than "
        << dem::kMaxIncrements << "; allowed range [" << s.test.axial_strain / dem::kMaxIncrements
        << ", " << std::min(0.05, s.test.axial_strain) << "]";
    r.fail("test.strain_increment", msg.str());
  }
  check_ve_sections(r, s);
  return s;
}

void check_ve_sections(const SceneReader& r, const VeScene& s) {
  if (!s.packing_file.empty()) {
    std::error_code ec;
    const auto status = std::filesystem::status(s.packing_file, ec);
    if (!std::filesystem::exists(status))
      r.fail("ve.packing_file", "= \"" + s.packing_file + "\": no such file");
    if (!std::filesystem::is_regular_file(status))
      r.fail("ve.packing_file",
             "= \"" + s.packing_file + "\": is " +
                 (std::filesystem::is_directory(status) ? "a folder" : "not a regular file") +
                 ", not a packing file");
  }
  // The DEM ranges that depend on the packing (time step) are checked when
  // the model is made; check the packing-independent ones now.
  dem::VeState probe;
  probe.discs.resize(2);
  probe.discs.r = {s.packing.mean_diameter / (1 + s.packing.radius_ratio),
                   s.packing.radius_ratio * s.packing.mean_diameter / (1 + s.packing.radius_ratio)};
  if (s.packing_file.empty()) check_ramp_length(s, dem::make_ve_model(s.dem, probe.discs));
}

void check_ramp_length(const VeScene& s, const dem::VeModel& model) {
  Mat2 dF = Mat2::Zero();
  dF(1, 1) = -s.increment;
  const double n = static_cast<double>(dem::ramp_steps_for(model, dF, s.driver));
  if (n <= kMaxRampSteps) return;
  std::ostringstream msg;
  msg << s.where << ": driver.inertial_number = " << s.driver.inertial_number
      << " with dem.time_step_factor = " << s.dem.time_step_factor << " and " << s.increment_key
      << " = " << s.increment << " ramps one increment over about " << n << " DEM steps, more than "
      << kMaxRampSteps << " (the run would not end); both set the ramp's length: raise";
  // The length is inversely proportional to each, so either can fix it.
  const double inertial = s.driver.inertial_number * n / kMaxRampSteps;
  const double factor = s.dem.time_step_factor * n / kMaxRampSteps;
  if (inertial <= 1) msg << " driver.inertial_number to at least " << inertial << " (range (0, 1])";
  if (inertial <= 1 && factor <= 1) msg << " or";
  if (factor <= 1 || inertial > 1)
    msg << " dem.time_step_factor to at least " << factor << " (below its critical value)";
  throw InputError(msg.str());
}

dem::VeState make_ve_state(const VeScene& scene, dem::PreparationReport* report) {
  if (scene.packing_file.empty()) {
    return dem::prepare_ve(scene.packing, scene.bonds, scene.dem, scene.driver, report);
  }
  dem::VeState st = dem::load_packing(scene.packing_file);
  dem::assign_disc_masses(st.discs, scene.dem.density);
  const dem::VeModel model = dem::make_ve_model(scene.dem, st.discs);
  check_ramp_length(scene, model);  // the time step depends on the packing's radii
  dem::VeWorkspace ws;
  try {
    dem::rebuild_neighbors(model, st, ws);
    dem::compute_forces(model, st, false);
  } catch (const SimulationError& e) {
    // Before any step: discs that overlap too much, a cell too thin for
    // them. The file is at fault, not the run.
    throw InputError("ve.packing_file " + scene.packing_file +
                     ": not a usable packing: " + e.what());
  }
  return st;
}

}  // namespace femxdem
