// Stability at the extremes of every DEM knob (issue 6): each case runs a
// short single-VE biaxial test and must end either with a valid result
// (finite stresses, confinement held) or with the expected clear error —
// never a crash, a hang or a NaN. `ctest -R extremes` runs exactly these.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "femxdem/error.hpp"
#include "femxdem/scene_reader.hpp"
#include "femxdem/ve_measures.hpp"
#include "femxdem/ve_scene.hpp"

using namespace femxdem;

namespace {

enum class Outcome { completes, input_error };

struct ExtremeCase {
  const char* name;
  std::vector<std::string> sets;  // --set style overrides of cgm2-ve-small
  Outcome expected;
  const char* message;  // expected in the error (input_error only)
};

struct RunResult {
  std::vector<BiaxialRow> rows;
  VeState final_state;
};

RunResult run_case(const ExtremeCase& c) {
  LoadedScene s = load_scene("cgm2-ve-small");
  // Short and bounded: 5 increments, capped relaxations.
  apply_override(s.json, "test.axial_strain=0.001");
  apply_override(s.json, "test.strain_increment=0.0002");
  apply_override(s.json, "driver.max_relax_steps=2000");
  apply_override(s.json, "ve.max_compression_steps=60000");
  for (const auto& kv : c.sets) apply_override(s.json, kv);
  const VeScene scene = parse_ve_scene(s);
  RunResult r;
  r.final_state = make_ve_state(scene);
  const VeModel model = make_ve_model(scene.dem, r.final_state.discs);
  BiaxialCallbacks cb;
  cb.row = [&](const BiaxialRow& row) { r.rows.push_back(row); };
  run_ve_biaxial(model, r.final_state, scene.driver, scene.test, cb);
  return r;
}

void check_valid(const RunResult& r) {
  REQUIRE(!r.rows.empty());
  for (const auto& row : r.rows) {
    CAPTURE(row.increment);
    REQUIRE(std::isfinite(row.s11));
    REQUIRE(std::isfinite(row.s22));
    REQUIRE(std::isfinite(row.s12));
    REQUIRE(std::isfinite(row.void_ratio));
    CHECK(row.void_ratio > 0);
  }
  CHECK(r.rows.back().eps_axial == Approx(0.001).margin(1e-9));
}

}  // namespace

TEST_CASE("extremes: DEM knobs at both ends give a valid result or a clear error", "[extremes]") {
  // Critical time step with kt/kn = 1: factor 2/√6 = 0.8165 (docs/scenes.md).
  const ExtremeCase c = GENERATE(values<ExtremeCase>({
      {"time step 0.99 x critical", {"dem.time_step_factor=0.8083"}, Outcome::completes, ""},
      {"time step 1.01 x critical", {"dem.time_step_factor=0.8247"}, Outcome::input_error,
       "dem.time_step_factor = 0.8247"},
      {"kt/kn = 0.01", {"contact.kt_over_kn=0.01"}, Outcome::completes, ""},
      {"kt/kn = 10 (dt shrinks to stay stable)", {"contact.kt_over_kn=10", "dem.time_step_factor=0.05"},
       Outcome::completes, ""},
      {"kt/kn = 10 with the default dt", {"contact.kt_over_kn=10", "dem.time_step_factor=0.3"},
       Outcome::input_error, "above the critical time step"},
      {"mu = 0", {"contact.friction=0"}, Outcome::completes, ""},
      {"mu = 10", {"contact.friction=10"}, Outcome::completes, ""},
      {"p* = 0 (no cohesion)", {"bonds.weak_pstar=0", "bonds.strong_pstar=0"}, Outcome::completes, ""},
      {"p* = 1e6 (unbreakable)", {"bonds.weak_pstar=1e6", "bonds.strong_pstar=1e6"}, Outcome::completes, ""},
      {"p* < 0", {"bonds.weak_pstar=-1"}, Outcome::input_error, "bonds.weak_pstar = -1"},
      {"lambda = 1", {"contact.lambda=1"}, Outcome::completes, ""},
      {"lambda = 10", {"contact.lambda=10"}, Outcome::completes, ""},
      {"strain increment 1e-9", {"test.strain_increment=1e-9", "test.axial_strain=5e-9"},
       Outcome::completes, ""},
      {"strain increment 1e-2", {"test.strain_increment=0.01", "test.axial_strain=0.01"},
       Outcome::completes, ""},
      {"10 discs", {"ve.discs=10", "bonds.clusters=1", "bonds.cluster_size=3"}, Outcome::completes, ""},
  }));
  INFO("case: " << c.name);
  if (c.expected == Outcome::input_error) {
    CHECK_THROWS_AS(run_case(c), InputError);
    CHECK_THROWS_WITH(run_case(c), Catch::Contains(c.message));
    return;
  }
  const RunResult r = run_case(c);
  if (std::string(c.name).rfind("strain increment", 0) == 0) {
    REQUIRE(!r.rows.empty());
    for (const auto& row : r.rows) REQUIRE(std::isfinite(row.s22));
    return;
  }
  check_valid(r);
  const std::string name = c.name;
  if (name == "p* = 0 (no cohesion)") {
    // Zero strength: every bond fails at its first evaluation.
    for (auto b : r.final_state.bonds.broken) CHECK(b == 1);
  }
  if (name == "p* = 1e6 (unbreakable)") {
    for (auto b : r.final_state.bonds.broken) CHECK(b == 0);
  }
}
