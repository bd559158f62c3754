// The VE's relaxed elastic operator (coupling/ve_elastic.hpp) and the elastic
// skip it drives (material.elastic_skip, DemMaterial): the operator against
// a VE the DEM relaxed to tight rest, the error control that sends an
// inelastic increment to the DEM, a spared point's stress, the pending
// increment a later DEM call applies, the DEM check interval, and a run with
// the skip that replays and resumes like any other.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include "dem_test_helpers.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/coupling/ve_elastic.hpp"
#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/run/ve_paths_output.hpp"
#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "scratch_dir.hpp"

using namespace femxdem;
namespace fs = std::filesystem;

namespace {

LoadedScene tiny(const nlohmann::json& changes = nlohmann::json::object()) {
  LoadedScene l = load_scene("femxdem-tiny");
  l.json.merge_patch(changes);
  return l;
}

Mat2 mat(double a00, double a01, double a10, double a11) {
  return dem_test::mat(a00, a01, a10, a11);
}

Mat2 sym(const Mat2& s) {
  return 0.5 * (s + s.transpose());
}

Mat2 apply(const fem::Tangent4& C, const Mat2& dF) {
  const Eigen::Vector4d v = C * flatten(dF);
  return mat(v(0), v(1), v(2), v(3));
}

bool same_bits(const Mat2& a, const Mat2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

// A driver that relaxes until the VE is at a tight rest.
dem::DriverSettings tight(dem::DriverSettings d) {
  d.fixed_relax_steps = 0;
  d.average_last_steps = 0;
  d.max_relax_steps = 1000000;
  d.max_unbalanced = 1e-7;
  d.max_stress_change = 1e-9;
  return d;
}

struct Ve {
  dem::VeModel model;
  dem::VeState state;
  dem::DriverSettings driver;
};

// The femxdem-tiny VE (60 bonded discs, isotropically prepared), relaxed to
// tight rest.
Ve rested_tiny_ve() {
  const MacroScene s = parse_macro_scene(tiny());
  Ve ve{dem::VeModel{}, make_ve_state(s.ve), tight(s.ve.driver)};
  ve.model = dem::make_ve_model(s.ve.dem, ve.state.discs);
  const dem::IncrementReport r = apply_ve_increment(ve.model, ve.state, Mat2::Zero(), ve.driver);
  REQUIRE_FALSE(r.capped);
  return ve;
}

std::string scratch(const std::string& name) {
  return femxdem_test::scratch_dir("femxdem_skip", name);
}

// femxdem-tiny in steps small enough to stay elastic at first (ε = 1e-5),
// with the skip on.
LoadedScene tiny_skip(int check_every = 10) {
  return tiny({{"material", {{"elastic_skip", {{"enabled", true}, {"check_every", check_every}}}}},
               {"macro", {{"load_step", 1e-5}, {"axial_strain_target", 4e-5}}}});
}

}  // namespace

TEST_CASE("the relaxed elastic operator is what a VE relaxed to tight rest does",
          "[coupling][elastic_skip]") {
  const Ve ve = rested_tiny_ve();
  const VeElasticResponse resp = relaxed_elastic_response(ve.model, ve.state);
  // Shear, compression, and a mix: 1e-6, far below any sliding or bond
  // failure (the error control agrees).
  for (const Mat2& dF :
       {mat(0, 1e-6, 0, 0), mat(0, 0, 0, -1e-6), mat(-1e-6, 5e-7, 0, 1e-6), mat(0, 0, 1e-6, 0)}) {
    REQUIRE(elastic_increment(ve.model, ve.state, resp, dF, 2.0) == InelasticReason::None);
    dem::VeState after = ve.state;
    const dem::IncrementReport r = apply_ve_increment(ve.model, after, dF, ve.driver);
    REQUIRE_FALSE(r.capped);
    const Mat2 dem_change = sym(after.stress - ve.state.stress);
    const Mat2 predicted = apply(resp.C, dF);
    INFO("ΔF " << flatten(dF).transpose() << "\nDEM Δσ " << flatten(dem_change).transpose()
               << "\nC:ΔF " << flatten(predicted).transpose());
    // 1 %: the rest criterion leaves ~1e-7·σ3 of noise (0.01 Pa against a
    // Δσ of tens of Pa), and the neglected geometric stiffness of the disc
    // equilibrium is of order overlap/diameter (~1e-3) of the response.
    CHECK((dem_change - predicted).norm() <= 1e-2 * dem_change.norm());
  }
  // A rigid rotation rotates σ, nothing else: Wσ − σW.
  const Mat2 W = mat(0, -1e-6, 1e-6, 0);
  const Mat2 s = sym(ve.state.stress);
  CHECK((apply(resp.C, W) - (W * s - s * W)).norm() <= 1e-6 * s.norm() * 1e-6 + 1e-9 * s.norm());
}

TEST_CASE("the relaxed operator is much softer in shear than the affine one",
          "[coupling][elastic_skip]") {
  const Ve ve = rested_tiny_ve();
  const fem::Tangent4 C = relaxed_elastic_operator(ve.model, ve.state);
  const fem::Tangent4 V = contact_stiffness_operator(ve.model, ve.state);
  // The discs' relaxation softens the network below the affine (Voigt)
  // bound: the Voigt operator is an upper bound of the relaxed one in every
  // symmetric mode (the relaxation minimises the same spring energy over more
  // freedom), and well below it in the deviatoric ones (measured 0.68–0.70
  // on this isotropic 60-disc packing; 0.91 in bulk). Modes as ΔF = e:
  // pure shear (12 = 21), deviatoric (11 = −22), bulk (11 = 22).
  const auto response = [](const fem::Tangent4& T, const Eigen::Vector4d& e) {
    // Symmetric part of Δσ projected on e (σ is symmetric, e too).
    Eigen::Vector4d s = T * e;
    const double sh = 0.5 * (s(1) + s(2));
    s(1) = s(2) = sh;
    return e.dot(s) / e.squaredNorm();
  };
  const Eigen::Vector4d shear(0, 1, 1, 0), dev(1, 0, 0, -1), bulk(1, 0, 0, 1);
  CHECK(response(C, shear) < 0.8 * response(V, shear));
  CHECK(response(C, dev) < 0.8 * response(V, dev));
  CHECK(response(C, bulk) < response(V, bulk));
  CHECK(response(C, shear) > 0);
  CHECK(response(C, bulk) > 0);
}

TEST_CASE("an increment that would slide, break or open goes to the DEM",
          "[coupling][elastic_skip]") {
  const Ve ve = rested_tiny_ve();
  const VeElasticResponse resp = relaxed_elastic_response(ve.model, ve.state);
  CHECK(elastic_increment(ve.model, ve.state, resp, mat(0, 1e-6, 0, 0), 2.0) ==
        InelasticReason::None);
  // 2 % shear: far past the bonds' and the contacts' limits.
  CHECK(elastic_increment(ve.model, ve.state, resp, mat(0, 2e-2, 0, 0), 2.0) !=
        InelasticReason::None);
  // 2 % extension: the unbonded contacts open, the bonds fail in tension.
  CHECK(elastic_increment(ve.model, ve.state, resp, mat(2e-2, 0, 0, 2e-2), 2.0) !=
        InelasticReason::None);
  // The DEM agrees that 2 % shear is inelastic: bonds break or contacts slide.
  dem::VeState after = ve.state;
  apply_ve_increment(ve.model, after, mat(0, 2e-2, 0, 0), ve.driver);
  int broken = 0;
  for (std::size_t b = 0; b < after.bonds.size(); ++b)
    broken += after.bonds.broken[b] != ve.state.bonds.broken[b];
  int sliding = 0;
  for (std::size_t k = 0; k < after.contacts.size(); ++k)
    if (after.contacts.active[k] && after.contacts.bond[k] < 0 &&
        std::fabs(after.contacts.ft[k]) >= 0.999 * ve.model.contact.mu * after.contacts.fn[k])
      ++sliding;
  CHECK(broken + sliding > 0);
}

TEST_CASE("the error control's tolerance spares slips, never a bond failure",
          "[coupling][elastic_skip]") {
  // The tiny VE without its cement (frictional contacts only, relaxed to
  // rest again), where slips come before any bond could fail.
  Ve ve = rested_tiny_ve();
  ve.model.contact.bonds = false;
  REQUIRE_FALSE(apply_ve_increment(ve.model, ve.state, Mat2::Zero(), ve.driver).capped);
  const VeElasticResponse resp = relaxed_elastic_response(ve.model, ve.state);
  // Along a shear path: a tolerance only ever spares more (what tolerance 0
  // spares, 1e-2 spares too), and somewhere it spares an increment that
  // tolerance 0 sends to the DEM for a slip, a roll, an opening or a closing.
  bool spared_more = false;
  for (double g = 1e-6; g < 3e-2; g *= 1.5) {
    const Mat2 dF = mat(-0.3 * g, g, 0, 0.3 * g);
    const InelasticReason strict = elastic_increment(ve.model, ve.state, resp, dF, 2.0, 0.0);
    const InelasticReason loose = elastic_increment(ve.model, ve.state, resp, dF, 2.0, 1e-2);
    INFO("γ " << g << ": " << int(strict) << " / " << int(loose));
    if (strict == InelasticReason::None) CHECK(loose == InelasticReason::None);
    CHECK(strict != InelasticReason::BondFails);
    if (strict != InelasticReason::None && strict != InelasticReason::BondFails &&
        loose == InelasticReason::None)
      spared_more = true;
  }
  CHECK(spared_more);
  // With the cement: wherever tolerance 0 sees a bond fail first, no
  // tolerance spares the increment (a bond failure is never allowed).
  const Ve cemented = rested_tiny_ve();
  const VeElasticResponse cr = relaxed_elastic_response(cemented.model, cemented.state);
  int bond_first = 0;
  for (double g = 1e-5; g < 3e-2; g *= 1.5) {
    const Mat2 dF = mat(0, g, 0, 0);
    if (elastic_increment(cemented.model, cemented.state, cr, dF, 2.0, 0.0) !=
        InelasticReason::BondFails)
      continue;
    ++bond_first;
    CHECK(elastic_increment(cemented.model, cemented.state, cr, dF, 2.0, 1.0) !=
          InelasticReason::None);
  }
  CHECK(bond_first > 0);
}

TEST_CASE("elastic skip: a spared point, its pending increment, and the DEM fallback",
          "[coupling][elastic_skip]") {
  const MacroScene scene = parse_macro_scene(tiny_skip(2));
  std::unique_ptr<DemMaterial> m = make_dem_material(scene);
  REQUIRE(m->elastic_skip().enabled);
  m->allocate(std::vector<fem::PointInfo>(2));
  m->committed_paths().record(true);
  const dem::VeState start = m->committed(0);
  const VeElasticResponse resp = relaxed_elastic_response(m->model(), start);

  // A small increment: answered by the operator, exactly σ_ref + C:ΔF.
  const Mat2 small = mat(-2e-7, 1e-7, 0, 1e-7);
  std::vector<fem::TrialRequest> req{{0, small}, {1, small}};
  std::vector<Mat2> sigma(2);
  m->trial(req, sigma);
  CHECK(m->stats().skipped == 2);
  CHECK(m->stats().ve_calls == 0);
  CHECK(same_bits(sigma[0], sym(start.stress) + apply(resp.C, small)));
  m->commit(std::vector<Mat2>{small, small});
  // The committed VE is still the DEM's; the increment waits.
  CHECK(dem_test::state_differences(m->committed(0), start) == "");
  CHECK(same_bits(m->pending_increment(0), small));
  std::vector<Mat2> committed(2);
  m->committed_stress(committed);
  CHECK(same_bits(committed[0], sigma[0]));

  // A point forced inelastic (1 % shear) runs the DEM, from the committed VE
  // with the pending increment composed in front of its own.
  const Mat2 big = mat(0, 1e-2, 0, 0);
  req = {{0, big}, {1, small}};
  m->trial(req, sigma);
  CHECK(m->stats().ve_calls == 1);
  CHECK(m->stats().skipped == 3);
  const Mat2 total = (Mat2::Identity() + big) * (Mat2::Identity() + small) - Mat2::Identity();
  dem::VeState by_hand = start;
  apply_ve_increment(m->model(), by_hand, total, m->driver());
  CHECK(same_bits(sigma[0], sym(by_hand.stress)));
  // Point 1's second spared answer is the whole increment from its VE.
  const Mat2 total1 = (Mat2::Identity() + small) * (Mat2::Identity() + small) - Mat2::Identity();
  CHECK(same_bits(sigma[1], sym(start.stress) + apply(resp.C, total1)));
  m->commit(std::vector<Mat2>{big, small});
  CHECK(dem_test::state_differences(m->committed(0), by_hand) == "");
  CHECK(same_bits(m->pending_increment(0), Mat2::Zero()));

  // The paths: nothing for a spared commit, the composed increment for the
  // DEM call that applied it (what a replay needs).
  const auto paths = m->committed_paths().take();
  REQUIRE(paths.size() == 2);
  CHECK(paths[0][0].empty());
  REQUIRE(paths[1][0].size() == 1);
  CHECK(same_bits(paths[1][0][0], total));
  CHECK(paths[1][1].empty());

  // check_every = 2: point 1 was spared twice in a row, so the DEM checks it.
  req = {{1, small}};
  std::vector<Mat2> one(1);
  m->trial(req, one);
  CHECK(m->stats().ve_calls == 2);
  CHECK(m->stats().skipped == 3);
}

TEST_CASE("elastic skip: scene keys are checked", "[coupling][elastic_skip][scene]") {
  CHECK_THROWS_WITH(
      parse_macro_scene(tiny({{"material", {{"elastic_skip", {{"check_every", 0}}}}}})),
      Catch::Contains("material.elastic_skip.check_every"));
  CHECK_THROWS_WITH(parse_macro_scene(tiny({{"material", {{"elastic_skip", {{"safety", 0.5}}}}}})),
                    Catch::Contains("material.elastic_skip.safety"));
  CHECK_THROWS_WITH(
      parse_macro_scene(tiny({{"material", {{"elastic_skip", {{"tolerance", -1e-3}}}}}})),
      Catch::Contains("material.elastic_skip.tolerance"));
  CHECK_THROWS_WITH(parse_macro_scene(tiny({{"material", {{"elastic_skip", {{"enable", true}}}}}})),
                    Catch::Contains("enable"));
  CHECK_FALSE(parse_macro_scene(tiny()).elastic_skip.enabled);
}

namespace {

using Committed = std::map<int, std::vector<dem::VeState>>;

Committed run_recorded(const LoadedScene& l, const std::string& dir, std::int64_t& skipped,
                       int stop_after = -1, int checkpoint_at = -1) {
  MacroRun m(l);
  VePathsRecorder paths(true, m.dem_material(), dir, m.name(), m.fingerprint());
  paths.start(m.run());
  Committed out;
  auto keep = [&] {
    auto& v = out[m.run().fem.step];
    for (int p = 0; p < m.run().problem.mesh.gauss_count(); ++p)
      v.push_back(m.dem_material()->committed(p));
  };
  keep();
  while (!m.finished() && m.run().nominal_steps_done != stop_after) {
    m.advance();
    paths.after_step(m.run());
    keep();
    if (m.run().nominal_steps_done == checkpoint_at) m.write_checkpoint(dir + "/checkpoint.bin");
  }
  skipped = m.dem_material()->stats().skipped;
  return out;
}

}  // namespace

TEST_CASE("elastic skip: a run replays and resumes bit for bit", "[coupling][elastic_skip][run]") {
  const LoadedScene l = tiny_skip(2);
  const std::string dir = scratch("whole");
  std::int64_t skipped = 0;
  const Committed committed = run_recorded(l, dir, skipped);
  CHECK(skipped > 0);  // the small steps are elastic at some points

  // Every point's committed VE at every step from its recorded paths.
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  for (std::size_t p = 0; p < replay.points(); ++p) {
    replay.replay(static_cast<int>(p), replay.last_step(), [&](int step, const dem::VeState& ve) {
      const auto it = committed.find(step);
      if (it == committed.end()) return;
      INFO("point " << p << ", step " << step);
      CHECK(dem_test::state_differences(ve, it->second[p]) == "");
    });
  }

  // Checkpointed after step 2 and resumed: the same committed VEs and
  // stresses as the run that never stopped.
  const std::string part = scratch("part");
  std::int64_t ignored = 0;
  run_recorded(l, part, ignored, 2, 2);
  const CheckpointFile ck =
      read_checkpoint(part + "/checkpoint.bin", scene_fingerprint(l.json), "femxdem-tiny");
  MacroRunStart start;
  start.checkpoint = &ck;
  MacroRun m(l, start);
  while (!m.finished()) m.advance();
  CHECK(m.dem_material()->stats().skipped == skipped);
  const auto& last = committed.rbegin()->second;
  for (int p = 0; p < m.run().problem.mesh.gauss_count(); ++p) {
    INFO("point " << p);
    CHECK(dem_test::state_differences(m.dem_material()->committed(p),
                                      last[static_cast<std::size_t>(p)]) == "");
  }
}
