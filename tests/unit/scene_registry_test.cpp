// Every shipped scene parses and validates: the scenes the README, the
// explorer, the tests and the benchmarks name must never rot.
#include <algorithm>
#include <catch2/catch.hpp>

#include "femxdem/error.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/scene/ve_scene.hpp"

using namespace femxdem;

TEST_CASE("every embedded scene parses and validates", "[scenes]") {
  const auto names = embedded_scene_names();
  REQUIRE(names.size() >= 10);
  for (const auto& name : names) {
    INFO("scene " << name);
    const LoadedScene s = load_scene(name);
    const std::string kind = s.json.value("kind", std::string("ve-biaxial"));
    if (kind == "ve-biaxial") {
      CHECK_NOTHROW(parse_ve_scene(s));
    } else {
      REQUIRE(kind == "fem-biaxial");
      CHECK_NOTHROW(parse_macro_scene(s));
    }
  }
}

TEST_CASE("the paper scenes are at paper fidelity", "[scenes]") {
  for (const char* name : {"cgm1", "cgm2", "cgm3"}) {
    INFO("scene " << name);
    const MacroScene s = parse_macro_scene(load_scene(name));
    CHECK(s.config.nx == 5);
    CHECK(s.config.ny == 10);
    CHECK(s.config.height == Approx(2 * s.config.width));
    CHECK(s.ve.packing.discs == 400);
    CHECK(s.ve.packing.radius_ratio == Approx(5.0 / 3.0));
    CHECK(s.config.axial_strain_target == Approx(0.06));
    CHECK(s.uses_dem());
  }
  CHECK(parse_macro_scene(load_scene("cgm1")).ve.bonds.layout == dem::BondLayout::uniform_weak);
  CHECK(parse_macro_scene(load_scene("cgm2")).ve.bonds.layout == dem::BondLayout::meso_grains);
  CHECK(parse_macro_scene(load_scene("cgm3")).ve.bonds.layout == dem::BondLayout::uniform_strong);
}

TEST_CASE("a macro scene refuses sigma3 inside macro and VE keys for closed-form materials",
          "[scenes]") {
  LoadedScene s = load_scene("elastic-biaxial");
  s.json["macro"]["sigma3"] = 5;
  CHECK_THROWS_WITH(parse_macro_scene(s), Catch::Contains("macro.sigma3"));
  s = load_scene("elastic-biaxial");
  s.json["ve"] = {{"discs", 100}};
  CHECK_THROWS_WITH(parse_macro_scene(s), Catch::Contains("ve is not a known key"));
  s = load_scene("femxdem-tiny");
  s.json["material"]["E"] = 1e6;
  CHECK_THROWS_WITH(parse_macro_scene(s), Catch::Contains("material.E is not a known key"));
}

TEST_CASE("each front end's default scene is embedded and of a kind it can run", "[scenes]") {
  const auto names = embedded_scene_names();
  for (const FrontEnd f : {FrontEnd::Cli, FrontEnd::Explorer, FrontEnd::Browser}) {
    const std::string name = default_scene(f);
    INFO("default scene " << name);
    REQUIRE(std::find(names.begin(), names.end(), name) != names.end());
    // The explorers show macro runs only; `femxdem run` runs either kind.
    if (f != FrontEnd::Cli) CHECK(scene_kind(load_scene(name).json, name) == SceneKind::FemBiaxial);
  }
  // What the README says: a bare `femxdem run` runs cgm2-ve ("Using femxdem",
  // and docs/scenes.md), the main job's explorer cgm2-teaching.
  CHECK(std::string(default_scene(FrontEnd::Cli)) == "cgm2-ve");
  CHECK(std::string(default_scene(FrontEnd::Explorer)) == "cgm2-teaching");
}
