// Presets (issue 6): named knob sets, layered under a scene's own keys when
// the scene names one, over the scene with --preset, refused by name when unknown.
#include <catch2/catch.hpp>

#include "femxdem/error.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/scene/ve_scene.hpp"

using namespace femxdem;

namespace {

nlohmann::json without_labels(nlohmann::json j) {
  j.erase("description");
  j.erase("preset");
  return j;
}

}  // namespace

TEST_CASE("the shipped presets are teaching, standard and paper", "[presets]") {
  const auto names = preset_names();
  for (const char* n : {"teaching", "standard", "paper"}) {
    INFO(n);
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
    CHECK_FALSE(find_preset(n).description.empty());
  }
}

TEST_CASE("an unknown preset is an InputError listing the valid names", "[presets]") {
  CHECK_THROWS_AS(find_preset("fastest"), InputError);
  CHECK_THROWS_WITH(find_preset("fastest"),
                    Catch::Contains("\"fastest\"") && Catch::Contains("\"teaching\"") &&
                        Catch::Contains("\"standard\"") && Catch::Contains("\"paper\""));
  LoadedScene s = load_scene("cgm2-ve-small");
  s.json["preset"] = "fastest";
  CHECK_THROWS_WITH(parse_ve_scene(s),
                    Catch::Contains("embedded:cgm2-ve-small.json") && Catch::Contains("paper"));
  nlohmann::json j = load_scene("cgm2").json;
  CHECK_THROWS_AS(apply_preset(j, "fastest"), InputError);
}

TEST_CASE("cgm2-teaching is cgm2 with the teaching preset", "[presets]") {
  nlohmann::json cgm2 = load_scene("cgm2").json;
  apply_preset(cgm2, "teaching");
  // Its own trigger: 80-disc VEs lose their cement everywhere by 1 %, so the
  // weak element is weaker in friction too (docs/solver.md "The trigger").
  cgm2["material"]["weak_friction_factor"] = 0.5;
  const LoadedScene teaching = load_scene("cgm2-teaching");
  CHECK(teaching.json.value("preset", "") == "teaching");
  CHECK(without_labels(cgm2) == without_labels(teaching.json));
  // And the effective scene: what the preset says, where cgm2 said otherwise.
  const MacroScene m = parse_macro_scene(teaching);
  const nlohmann::json& p = find_preset("teaching").overrides;
  CHECK(m.ve.packing.discs == p["ve"]["discs"].get<int>());
  CHECK(m.config.nx == p["macro"]["nx"].get<int>());
  CHECK(m.config.ny == p["macro"]["ny"].get<int>());
  CHECK(m.config.load_step == p["macro"]["load_step"].get<double>());
  CHECK(m.ve.driver.fixed_relax_steps == p["driver"]["fixed_relax_steps"].get<int>());
  CHECK(m.config.newton.max_iterations == p["macro"]["newton"]["max_iterations"].get<int>());
  CHECK(m.continue_trials());
  CHECK(m.config.newton.predictor == fem::Predictor::PreviousStep);
  CHECK(m.ve.bonds.layout == dem::BondLayout::meso_grains);  // cgm2's physics stays
  CHECK(m.weak_pstar_factor == 0.5);
  CHECK(m.weak_friction_factor == 0.5);  // teaching's own trigger (docs/solver.md)
}

TEST_CASE("the paper-fidelity scenes run the paper preset's solver and VE", "[presets]") {
  // cgm1, cgm2, cgm3 (and cgm2-fine) are the paper preset applied to each
  // case: what bench/paper-runs.sh runs must be what docs/solver.md measures
  // for "paper" (until 5c67e23 refresh_on_stall was in the preset only).
  const nlohmann::json& p = find_preset("paper").overrides;
  for (const char* name : {"cgm1", "cgm2", "cgm3", "cgm2-fine"}) {
    INFO(name);
    const nlohmann::json plain = load_scene(name).json;
    nlohmann::json with_preset = plain;
    apply_preset(with_preset, "paper");
    for (const char* block : {"newton", "tangent"})
      CHECK(with_preset["macro"][block] == plain["macro"][block]);
    for (const char* block : {"material", "dem"}) CHECK(with_preset[block] == plain[block]);
    CHECK(plain["macro"]["load_step"] == p["macro"]["load_step"]);
    CHECK(plain["ve"]["discs"] == p["ve"]["discs"]);
    // The driver as parsed: the preset spells out two defaults the scenes leave out.
    LoadedScene a = load_scene(name), b = a;
    b.json = with_preset;
    const dem::DriverSettings da = parse_macro_scene(a).ve.driver,
                              db = parse_macro_scene(b).ve.driver;
    CHECK(da.inertial_number == db.inertial_number);
    CHECK(da.fixed_relax_steps == db.fixed_relax_steps);
    CHECK(da.max_relax_steps == db.max_relax_steps);
    CHECK(da.max_unbalanced == db.max_unbalanced);
    CHECK(da.max_stress_change == db.max_stress_change);
    CHECK(da.average_last_steps == db.average_last_steps);
  }
}

TEST_CASE("no shipped scene or preset accepts unconverged steps", "[presets]") {
  // accept_unconverged is for exploration, by --set; a shipped result is a
  // converged one (docs/solver.md).
  for (const auto& scene : embedded_scene_names()) {
    const LoadedScene plain = load_scene(scene);
    if (scene_kind(plain.json, plain.where) != SceneKind::FemBiaxial) continue;
    std::vector<std::string> presets = preset_names();
    presets.push_back("");  // the scene as shipped
    for (const auto& preset : presets) {
      INFO(scene << " + preset '" << preset << "'");
      LoadedScene s = plain;
      if (!preset.empty()) apply_preset(s.json, preset);
      const double target = s.json["macro"].value("axial_strain_target", 0.1);
      if (!preset.empty() &&
          find_preset(preset).overrides["macro"]["load_step"].get<double>() > target)
        continue;  // refused by name (above)
      const MacroScene m = parse_macro_scene(s);
      CHECK_FALSE(m.config.newton.accept_unconverged);
      if (m.uses_dem()) CHECK(m.continue_trials());
    }
  }
}

TEST_CASE("preset layers: a scene refines its own preset, --preset replaces the scene's knobs",
          "[presets]") {
  LoadedScene s = load_scene("cgm2-teaching");
  s.json["ve"]["discs"] = 100;  // the scene's own key over its preset
  CHECK(parse_macro_scene(s).ve.packing.discs == 100);
  nlohmann::json j = load_scene("cgm2-teaching").json;
  apply_preset(j, "paper");  // --preset over the scene
  CHECK(j["preset"] == "paper");
  LoadedScene paper = load_scene("cgm2-teaching");
  paper.json = j;
  const MacroScene m = parse_macro_scene(paper);
  CHECK(m.ve.packing.discs == 400);
  CHECK(m.config.nx == 5);
  apply_override(paper.json, "macro.nx=3");  // --set last
  CHECK(parse_macro_scene(paper).config.nx == 3);
  // Resolving is idempotent: a resolved scene (scene.json of a run) reads the same.
  nlohmann::json once = load_scene("cgm2-teaching").json, twice = once;
  resolve_scene_preset(twice, "test");
  CHECK(once == twice);
}

TEST_CASE("every preset applies to every embedded scene, touching only what the scene reads",
          "[presets]") {
  for (const auto& scene : embedded_scene_names()) {
    for (const auto& preset : preset_names()) {
      INFO(scene << " + " << preset);
      LoadedScene s = load_scene(scene);
      apply_preset(s.json, preset);
      const std::string kind = s.json.value("kind", std::string("ve-biaxial"));
      if (kind == "ve-biaxial") {
        CHECK_FALSE(s.json.contains("macro"));
        const VeScene v = parse_ve_scene(s);
        CHECK(v.packing.discs == find_preset(preset).overrides["ve"]["discs"].get<int>());
      } else {
        CHECK_FALSE(s.json.contains("test"));
        // A preset's load step longer than a short scene's whole test is refused by name.
        const double target = s.json["macro"].value("axial_strain_target", 0.1);
        if (find_preset(preset).overrides["macro"]["load_step"].get<double>() > target) {
          CHECK_THROWS_WITH(parse_macro_scene(s), Catch::Contains("load_step"));
          continue;
        }
        const MacroScene m = parse_macro_scene(s);
        CHECK(m.config.nx == find_preset(preset).overrides["macro"]["nx"].get<int>());
        if (!m.uses_dem()) CHECK_FALSE(s.json.contains("driver"));
      }
    }
  }
}
