// Stability at the extremes of every DEM knob (issue 6): each case runs a
// short single-VE biaxial test and must end either with a valid result
// (finite stresses, confinement held) or with the expected clear error —
// never a crash, a hang or a NaN. `ctest -R extremes` runs exactly these.
// The table with the expected outcomes: docs/speed-accuracy.md.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "dem/forces.hpp"
#include "dem_test_helpers.hpp"
#include "femxdem/dem/measures.hpp"
#include "femxdem/dem/prepare.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/ve_scene.hpp"

using namespace femxdem;

namespace {

enum class Outcome { completes, input_error };
// What a completed case must show beyond finite, valid stresses.
enum class Check { valid, finite_only, all_bonds_broken, no_bond_broken, lattice_stress };
// How the VE is made: prepared as the scene says, or (3000 discs in seconds)
// a triangular lattice of equal discs whose overlap carries exactly σ3.
enum class Packing { prepared, hex_lattice };

struct ExtremeCase {
  const char* name;
  std::vector<std::string> sets;  // --set style overrides of cgm2-ve-small
  Outcome expected;
  const char* message;  // expected in the error (input_error only)
  Check check = Check::valid;
  Packing packing = Packing::prepared;
};

struct RunResult {
  std::vector<dem::BiaxialRow> rows;
  dem::VeState final_state;
  double target = 0;  // the test's axial strain
  double sigma3 = 0;
  Mat2 initial_stress = Mat2::Zero();
};

// nx × ny equal discs of diameter ā on a triangular lattice at spacing a <
// ā: each of the 3 contacts per disc carries fn = kn·δ (δ = ā − a) along
// 0°, 60°, 120° (Σ n⊗n = 3/2·I), the area per disc is (√3/2)·a², so the
// Love–Weber stress is −p·I with p = √3·kn·δ/a. δ is chosen for p = σ3.
dem::VeState lattice_at_sigma3(const VeScene& scene, int nx, int ny) {
  const double d = scene.packing.mean_diameter;
  const double kn = scene.dem.stiffness_level * scene.dem.sigma3;
  const double a = d / (1 + scene.dem.sigma3 / (std::sqrt(3.0) * kn));
  return dem_test::hex_lattice(nx, ny, a, 0.5 * d, Mat2::Identity(), scene.dem.density);
}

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
  r.target = scene.test.axial_strain;
  r.sigma3 = scene.dem.sigma3;
  if (c.packing == Packing::hex_lattice) {
    r.final_state = lattice_at_sigma3(scene, 60, 50);
    const dem::VeModel m0 = dem::make_ve_model(scene.dem, r.final_state.discs);
    dem_test::rebuild(m0, r.final_state);
    dem::compute_forces(m0, r.final_state, false);
    r.initial_stress = r.final_state.stress;
    Rng rng(scene.packing.seed);
    dem::assign_bonds(r.final_state, scene.bonds,
                      rng);  // meso-grains and cement on the lattice contacts
    dem_test::rebuild(m0, r.final_state);
  } else {
    r.final_state = make_ve_state(scene);
  }
  const dem::VeModel model = dem::make_ve_model(scene.dem, r.final_state.discs);
  dem::BiaxialCallbacks cb;
  cb.row = [&](const dem::BiaxialRow& row) { r.rows.push_back(row); };
  dem::run_ve_biaxial(model, r.final_state, scene.driver, scene.test, cb);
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
  CHECK(r.rows.back().eps_axial == Approx(r.target).margin(1e-9));
  // The stress is a compression of the order of σ3 (the lateral one held by the servo).
  CHECK(r.rows.back().s11 < 0);
  CHECK(r.rows.back().s22 < 0);
  CHECK(std::fabs(r.rows.back().s11) < 10 * r.sigma3);
}

}  // namespace

TEST_CASE("extremes: DEM knobs at both ends give a valid result or a clear error", "[extremes]") {
  // Critical time step with kt/kn = 1: factor 2/√6 = 0.8165 (docs/scenes.md).
  const ExtremeCase c = GENERATE(values<ExtremeCase>({
      {"time step 0.99 x critical", {"dem.time_step_factor=0.8083"}, Outcome::completes, ""},
      {"time step 1.01 x critical",
       {"dem.time_step_factor=0.8247"},
       Outcome::input_error,
       "dem.time_step_factor = 0.8247"},
      {"kt/kn = 0.01", {"contact.kt_over_kn=0.01"}, Outcome::completes, ""},
      {"kt/kn = 0.1", {"contact.kt_over_kn=0.1"}, Outcome::completes, ""},
      {"kt/kn = 10 (dt shrinks to stay stable)",
       {"contact.kt_over_kn=10", "dem.time_step_factor=0.05"},
       Outcome::completes,
       ""},
      {"kt/kn = 10 with the default dt",
       {"contact.kt_over_kn=10", "dem.time_step_factor=0.3"},
       Outcome::input_error,
       "above the critical time step"},
      {"mu = 0", {"contact.friction=0"}, Outcome::completes, ""},
      {"mu = 10", {"contact.friction=10"}, Outcome::completes, ""},
      {"p* = 0 (no cohesion)",
       {"bonds.weak_pstar=0", "bonds.strong_pstar=0"},
       Outcome::completes,
       "",
       Check::all_bonds_broken},
      {"p* = 1e6 (unbreakable)",
       {"bonds.weak_pstar=1e6", "bonds.strong_pstar=1e6"},
       Outcome::completes,
       "",
       Check::no_bond_broken},
      {"p* < 0", {"bonds.weak_pstar=-1"}, Outcome::input_error, "bonds.weak_pstar = -1"},
      {"lambda = 1", {"contact.lambda=1"}, Outcome::completes, ""},
      {"lambda = 10", {"contact.lambda=10"}, Outcome::completes, ""},
      {"strain increment 1e-9",
       {"test.strain_increment=1e-9", "test.axial_strain=5e-9"},
       Outcome::completes,
       "",
       Check::finite_only},
      {"strain increment 1e-6",
       {"test.strain_increment=1e-6", "test.axial_strain=5e-6"},
       Outcome::completes,
       "",
       Check::finite_only},
      {"strain increment 1e-2",
       {"test.strain_increment=0.01", "test.axial_strain=0.01"},
       Outcome::completes,
       "",
       Check::finite_only},
      {"16 discs (the fewest allowed)",
       {"ve.discs=16", "bonds.clusters=1", "bonds.cluster_size=3"},
       Outcome::completes,
       ""},
      {"15 discs",
       {"ve.discs=15"},
       Outcome::input_error,
       "ve.discs = 15 is out of range [16, 100000]"},
      // 3000 discs in seconds: a 60 × 50 triangular lattice at σ3 (no
      // preparation), 90 meso-grains, three increments of 1e-4.
      {"3000 discs (lattice at sigma3)",
       {"bonds.clusters=90", "test.axial_strain=0.0003", "test.strain_increment=0.0001",
        "driver.max_relax_steps=600"},
       Outcome::completes,
       "",
       Check::lattice_stress,
       Packing::hex_lattice},
  }));
  INFO("case: " << c.name);
  if (c.expected == Outcome::input_error) {
    CHECK_THROWS_AS(run_case(c), InputError);
    CHECK_THROWS_WITH(run_case(c), Catch::Contains(c.message));
    return;
  }
  const RunResult r = run_case(c);
  if (c.check == Check::finite_only) {
    // Increments far below or above the usual: only finiteness is asked for
    // (1e-9 is below the servo's resolution; 1e-2 in one go is violent).
    REQUIRE(!r.rows.empty());
    for (const auto& row : r.rows) REQUIRE(std::isfinite(row.s22));
    return;
  }
  check_valid(r);
  // Zero strength: every bond fails at its first evaluation.
  if (c.check == Check::all_bonds_broken)
    for (auto b : r.final_state.bonds.broken) CHECK(b == 1);
  if (c.check == Check::no_bond_broken)
    for (auto b : r.final_state.bonds.broken) CHECK(b == 0);
  if (c.check == Check::lattice_stress) {
    CHECK(r.final_state.discs.size() == 3000);
    CHECK(r.initial_stress(0, 0) == Approx(-r.sigma3).epsilon(1e-6));
    CHECK(r.initial_stress(1, 1) == Approx(-r.sigma3).epsilon(1e-6));
    CHECK(r.initial_stress(0, 1) == Approx(0).margin(1e-6 * r.sigma3));
    CHECK(r.final_state.bonds.size() == 3 * 3000);  // every lattice contact cemented
    // Loaded axially with σ11 held: the axial stress grows beyond σ3.
    CHECK(r.rows.back().s22 < -r.sigma3);
  }
}

// A macro load step so large that Newton fails with few iterations allowed:
// the step cutter halves it until it converges, or — with no cuts left and
// accept_unconverged off — the run stops with an error naming the step and
// the knobs to change; with accept_unconverged on, the step is taken and flagged.
namespace {

enum class MacroOutcome { recovered_by_cutting, clear_error, flagged };

struct MacroCase {
  const char* name;
  std::vector<std::string> sets;  // over femxdem-tiny made smaller (below)
  MacroOutcome expected;
};

}  // namespace

TEST_CASE("extremes: a macro load step too large for Newton is cut, or stops with a clear error",
          "[extremes]") {
  // 1 × 2 mesh of 40-disc VEs, one load step of 0.4 % (8 times femxdem-tiny's,
  // about twice the largest a preset uses), 5 iterations per attempt.
  const std::vector<std::string> big_step = {"macro.nx=1",
                                             "macro.ny=2",
                                             "macro.weak_element=1",
                                             "ve.discs=40",
                                             "bonds.clusters=1",
                                             "bonds.cluster_size=6",
                                             "driver.fixed_relax_steps=200",
                                             "driver.inertial_number=0.005",
                                             "macro.axial_strain_target=0.004",
                                             "macro.load_step=0.004",
                                             "macro.newton.tol_force=0.02",
                                             "macro.newton.tol_disp=0.02",
                                             "macro.newton.max_iterations=5"};
  const MacroCase c = GENERATE(values<MacroCase>({
      {"cut up to 5 times: recovered",
       {"macro.newton.max_cuts=5"},
       MacroOutcome::recovered_by_cutting},
      {"no cuts, accept_unconverged off: clear error",
       {"macro.newton.max_cuts=0", "macro.newton.accept_unconverged=false"},
       MacroOutcome::clear_error},
      {"no cuts, accept_unconverged on: flagged",
       {"macro.newton.max_cuts=0", "macro.newton.accept_unconverged=true"},
       MacroOutcome::flagged},
  }));
  INFO("case: " << c.name);
  LoadedScene s = load_scene("femxdem-tiny");
  for (const auto& kv : big_step) apply_override(s.json, kv);
  for (const auto& kv : c.sets) apply_override(s.json, kv);
  const MacroScene scene = parse_macro_scene(s);
  auto material = make_macro_material(scene);
  fem::BiaxialRun run = fem::biaxial_start(scene.config, *material);
  if (c.expected == MacroOutcome::clear_error) {
    CHECK_THROWS_WITH(fem::biaxial_advance(run, *material),
                      Catch::Contains("macro step 1") && Catch::Contains("Newton-Raphson failed") &&
                          Catch::Contains("newton.max_cuts = 0") &&
                          Catch::Contains("accept_unconverged"));
    CHECK(run.history.size() == 1);  // nothing committed
    return;
  }
  fem::biaxial_advance(run, *material);
  REQUIRE(fem::biaxial_finished(run));
  CHECK(run.history.back().eps11 == Approx(0.004).epsilon(1e-12));
  for (const auto& h : run.history) {
    REQUIRE(std::isfinite(h.q_over_sigma3));
    REQUIRE(std::isfinite(h.eps_v));
  }
  if (c.expected == MacroOutcome::flagged) {
    REQUIRE(run.history.size() == 2);
    CHECK_FALSE(run.history.back().converged);
    return;
  }
  // Recovered: more than one sub-step, every one converged and cut at least once.
  CHECK(run.history.size() > 2);
  double total = 0;
  for (std::size_t k = 1; k < run.history.size(); ++k) {
    CHECK(run.history[k].converged);
    CHECK(run.history[k].cuts >= 1);
    total += run.history[k].load_step;
  }
  CHECK(total == Approx(0.004).epsilon(1e-12));
  CHECK(run.history.back().q_over_sigma3 > 0);  // still a compression test
}
