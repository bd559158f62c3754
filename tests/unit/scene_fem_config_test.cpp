// Scene input for the macro problem: defaults, values, and errors that name
// the key and its range.
#include <catch2/catch.hpp>

#include "fem_test_helpers.hpp"
#include "femxdem/error.hpp"
#include "femxdem/scene/fem_config.hpp"

using namespace femxdem;
using namespace femxdem::fem;
using nlohmann::json;

TEST_CASE("biaxial config from JSON: values and defaults", "[fem]") {
  const json j =
      json::parse(R"({"nx": 4, "ny": 8, "sigma3": 2.5, "top_platen": "rough", "weak_element": 17,
      "axial_strain_target": 0.05, "load_step": 0.001,
      "newton": {"max_cuts": 2, "accept_unconverged": true}, "tangent": {"operator": "aeo", "epsilon": 1e-5}})");
  const BiaxialConfig c = biaxial_config_from_json(j);
  CHECK(c.nx == 4);
  CHECK(c.top_platen == TopPlaten::Rough);
  CHECK(c.weak_element == 17);
  CHECK(c.newton.max_cuts == 2);
  CHECK(c.newton.accept_unconverged);
  CHECK(c.newton.tol_force == BiaxialConfig{}.newton.tol_force);
  CHECK(c.tangent.operator_ == TangentStrategy::Aeo);
  CHECK(c.tangent.epsilon == 1e-5);
}

TEST_CASE("biaxial config errors name the key and the allowed range", "[fem]") {
  CHECK_THROWS_WITH(biaxial_config_from_json(json::parse(R"({"nx": 0})")),
                    Catch::Contains("nx") && Catch::Contains("[1, 1000]"));
  CHECK_THROWS_WITH(biaxial_config_from_json(json::parse(R"({"top_platen": "sticky"})")),
                    Catch::Contains("top_platen") && Catch::Contains("rough"));
  CHECK_THROWS_WITH(biaxial_config_from_json(json::parse(R"({"tangent": {"operator": "kruyt"}})")),
                    Catch::Contains("tangent.operator"));
  CHECK_THROWS_WITH(biaxial_config_from_json(json::parse(R"({"newton": {"tol": 1e-3}})")),
                    Catch::Contains("newton.tol"));
  CHECK_THROWS_WITH(biaxial_config_from_json(json::parse(R"({"weak_element": 51})")),
                    Catch::Contains("weak_element") && Catch::Contains("[1, nx*ny = 50]"));
  CHECK_THROWS_WITH(
      biaxial_config_from_json(json::parse(R"({"load_step": 0.2, "axial_strain_target": 0.1})")),
      Catch::Contains("load_step"));
}

TEST_CASE("closed-form materials from JSON, and operator support checks", "[fem]") {
  auto m = closed_form_material_from_json(
      json::parse(R"({"type": "linear_elastic", "E": 5e7, "nu": 0.2})"));
  CHECK(m->name() == "linear_elastic");
  CHECK_THROWS_WITH(
      closed_form_material_from_json(json::parse(R"({"type": "linear_elastic", "nu": 0.5})")),
      Catch::Contains("material.nu"));
  CHECK_THROWS_WITH(
      closed_form_material_from_json(json::parse(R"({"type": "neo_hookean", "E": -1})")),
      Catch::Contains("material.E"));
  CHECK_THROWS_WITH(
      closed_form_material_from_json(json::parse(R"({"type": "neo_hookean", "mu": 1})")),
      Catch::Contains("material.mu"));
  CHECK_THROWS_AS(LinearElastic(LinearElasticParams{1.0, 0.3, 0.0, 0.0}), InputError);

  // A material without an analytic tangent cannot run with "analytic".
  fem_test::SofteningToy toy(100.0, 0.3, 1.0, 1e-3, 1.0);
  BiaxialConfig c = fem_test::tight_config(1, 2, 0.01, 0.01);
  c.tangent.operator_ = TangentStrategy::Analytic;
  CHECK_THROWS_WITH(biaxial_start(c, toy),
                    Catch::Contains("analytic") && Catch::Contains("softening_toy"));
  c.tangent.operator_ = TangentStrategy::Elastic;
  CHECK_THROWS_AS(biaxial_start(c, toy), InputError);
}
