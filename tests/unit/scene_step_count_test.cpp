// A tiny increment inside its documented range used to overflow the int
// step count and run zero steps, reporting success (issue 16). The count is
// now bounded (kMaxIncrements, kMaxLoadSteps): beyond it the scene is
// refused naming the key and the range, at the bound it is accepted.
#include <catch2/catch.hpp>

#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/scene/fem_config.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/ve_scene.hpp"

using namespace femxdem;
using Catch::Contains;

TEST_CASE("a VE strain increment giving too many increments is refused with its range",
          "[scenes][steps]") {
  LoadedScene s = load_scene("cgm2-ve-small");
  const double target = s.json["test"]["axial_strain"].get<double>();
  apply_override(s.json, "test.strain_increment=1e-300");
  CHECK_THROWS_WITH(parse_ve_scene(s),
                    Contains("test.strain_increment = 1e-300") && Contains("allowed range"));
  // At the bound: kMaxIncrements increments, accepted.
  s.json["test"]["strain_increment"] = target / dem::kMaxIncrements;
  const VeScene ok = parse_ve_scene(s);
  CHECK(ok.test.axial_strain / ok.test.strain_increment <= dem::kMaxIncrements + 1e-6);
  // Below it, by a hair: refused.
  s.json["test"]["strain_increment"] = target / dem::kMaxIncrements / 1.01;
  CHECK_THROWS_AS(parse_ve_scene(s), InputError);
}

TEST_CASE("run_ve_biaxial refuses a count it cannot hold instead of running none", "[steps]") {
  const VeScene scene = parse_ve_scene(load_scene("cgm2-ve-small"));
  dem::BiaxialSettings test = scene.test;
  test.strain_increment = 1e-300;  // as a program could set it, bypassing the scene parser
  dem::VeState st;
  const dem::VeModel model{};
  CHECK_THROWS_AS(dem::run_ve_biaxial(model, st, scene.driver, test, {}), InputError);
}

TEST_CASE("a macro load step giving too many steps is refused with its range", "[fem][steps]") {
  LoadedScene s = load_scene("femxdem-tiny");
  apply_override(s.json, "macro.load_step=1e-300");
  CHECK_THROWS_WITH(parse_macro_scene(s),
                    Contains("macro.load_step = 1e-300") && Contains("allowed range"));
  // The config check itself (a config built in code) refuses it too.
  fem::BiaxialConfig c;
  c.load_step = 1e-300;
  CHECK_THROWS_WITH(fem::validate(c), Contains("load_step"));
  c.load_step = c.axial_strain_target / fem::kMaxLoadSteps;
  CHECK_NOTHROW(fem::validate(c));
}

TEST_CASE("more snapshot strains than a run can hold are refused", "[scenes][steps]") {
  LoadedScene s = load_scene("cgm2-ve-small");
  s.json["test"]["snapshots"] = std::vector<double>(1001, 0.001);
  CHECK_THROWS_WITH(parse_ve_scene(s), Contains("test.snapshots") && Contains("at most 1000"));
}

TEST_CASE("a ramp too long to end is refused, and the value it suggests is accepted",
          "[scenes][steps]") {
  // A tiny inertial number (inside (0, 1]) ramps an increment over 1e11 DEM
  // steps: a run that would never end.
  LoadedScene s = load_scene("femxdem-tiny");
  apply_override(s.json, "driver.inertial_number=1e-12");
  std::string msg;
  try {
    parse_macro_scene(s);
  } catch (const InputError& e) {
    msg = e.what();
  }
  CHECK_THAT(msg, Contains("driver.inertial_number = 1e-12") && Contains("macro.load_step") &&
                      Contains("the run would not end"));
  const std::string at = "driver.inertial_number to at least ";
  REQUIRE(msg.find(at) != std::string::npos);
  const double suggested = std::stod(msg.substr(msg.find(at) + at.size()));
  s.json["driver"]["inertial_number"] = suggested * 1.01;
  CHECK_NOTHROW(parse_macro_scene(s));
  // A tiny time step does the same to a VE scene.
  LoadedScene v = load_scene("cgm2-ve-small");
  apply_override(v.json, "dem.time_step_factor=1e-12");
  CHECK_THROWS_WITH(parse_ve_scene(v), Contains("dem.time_step_factor to at least"));
}
