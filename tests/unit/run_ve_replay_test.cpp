// Any VE at any step, on demand (run/ve_replay.hpp, docs/replay.md): a run
// records every Gauss point's committed VE paths; replaying one point from
// them rebuilds its committed VE bit for bit (positions, velocities, forces,
// contact histories, bond states: every field of the VE's field lists), at
// every recorded step — with continuing trials, with trials from the
// committed VE, with cut steps and final restarts, and across a resume from
// a checkpoint. A replay that drops one increment does differ, a torn last
// record is dropped, and a journal of another scene is refused.

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "dem_test_helpers.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/record_journal.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/run/ve_paths.hpp"
#include "femxdem/run/ve_paths_output.hpp"
#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/registry.hpp"
#include "scratch_dir.hpp"

using namespace femxdem;
namespace fs = std::filesystem;

namespace {

std::string scratch(const std::string& name) {
  return femxdem_test::scratch_dir("femxdem_replay", name);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// femxdem-tiny with `changes` merged into its JSON.
LoadedScene tiny(const nlohmann::json& changes = nlohmann::json::object()) {
  LoadedScene l = load_scene("femxdem-tiny");
  l.json.merge_patch(changes);
  return l;
}

// The committed VE of every point at the end of every nominal step, by
// committed step (macro.csv's numbering).
using Committed = std::map<int, std::vector<dem::VeState>>;

void keep(const MacroRun& m, Committed& out) {
  std::vector<dem::VeState>& v = out[m.run().fem.step];
  v.clear();
  for (int p = 0; p < m.run().problem.mesh.gauss_count(); ++p)
    v.push_back(m.dem_material()->committed(p));
}

// Runs `loaded` to its end (or `stop_after` nominal steps, writing
// DIR/checkpoint.bin after step `checkpoint_at`), recording into `dir`.
Committed run_recorded(const LoadedScene& loaded, const std::string& dir, int stop_after = -1,
                       int checkpoint_at = -1) {
  MacroRun m(loaded);
  VePathsRecorder paths(true, m.dem_material(), dir, m.name(), m.fingerprint());
  paths.start(m.run());
  Committed out;
  keep(m, out);
  while (!m.finished() && m.run().nominal_steps_done != stop_after) {
    m.advance();
    paths.after_step(m.run());
    keep(m, out);
    if (m.run().nominal_steps_done == checkpoint_at) m.write_checkpoint(dir + "/checkpoint.bin");
  }
  return out;
}

// Replays every point to the last step and compares at every recorded step
// that `committed` holds; returns how many (point, step) pairs were compared.
int check_replay(const VeReplay& replay, const Committed& committed) {
  int compared = 0;
  for (std::size_t p = 0; p < replay.points(); ++p) {
    int progress_calls = 0, last_done = 0, last_total = 0;
    replay.replay(
        static_cast<int>(p), replay.last_step(),
        [&](int step, const dem::VeState& ve) {
          const auto it = committed.find(step);
          if (it == committed.end()) return;  // a sub-step inside a nominal step
          INFO("point " << p << ", step " << step);
          CHECK(dem_test::state_differences(ve, it->second[p]) == "");
          ++compared;
        },
        [&](int done, int total) {
          ++progress_calls;
          last_done = done;
          last_total = total;
        });
    CHECK(progress_calls == static_cast<int>(replay.log().substeps.size()));
    CHECK(last_done == last_total);
  }
  return compared;
}

}  // namespace

TEST_CASE("replay: continuing trials (the shipped scenes)", "[run][replay]") {
  const std::string dir = scratch("continuing");
  const LoadedScene l = tiny();
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  CHECK_FALSE(replay.prepared_again());
  CHECK(replay.points() == 32);
  CHECK(replay.last_step() == 3);
  CHECK(replay.steps() == std::vector<int>{0, 1, 2, 3});
  // Continued iterates: chains of more than one increment.
  std::size_t longest = 0;
  for (const auto& s : replay.log().substeps)
    for (std::size_t p = 0; p < 32; ++p) longest = std::max(longest, s.path(p).size());
  CHECK(longest > 1);
  CHECK(check_replay(replay, committed) == 32 * 4);
}

TEST_CASE("replay: final restarts start the chain again from the committed VE", "[run][replay]") {
  // A converged attempt is re-run from the committed VE (begin_attempt):
  // the committed path is the one after the restart only.
  const std::string dir = scratch("restarts");
  const LoadedScene l =
      tiny({{"macro", {{"axial_strain_target", 0.001}, {"newton", {{"final_restarts", 1}}}}}});
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  CHECK(replay.last_step() == 2);
  CHECK(check_replay(replay, committed) == 32 * 3);
}

TEST_CASE("replay: trials from the committed VE, the weak element's models, cut steps",
          "[run][replay]") {
  // trial_start committed: a commit is a trial's end state or, for the best
  // of an unconverged attempt, computed in commit(); the weak element has
  // its own p* and friction; two iterations and accept_unconverged cut
  // every step into sub-steps.
  const std::string dir = scratch("committed");
  const LoadedScene l = tiny(
      {{"material",
        {{"trial_start", "committed"}, {"weak_pstar_factor", 0.5}, {"weak_friction_factor", 0.5}}},
       {"macro",
        {{"axial_strain_target", 0.001},
         {"newton", {{"max_iterations", 2}, {"max_cuts", 1}, {"accept_unconverged", true}}}}}});
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  CHECK(replay.log().nominal_steps == 2);
  CHECK(replay.log().substeps.size() > 2);  // cut: more committed steps than nominal ones
  std::size_t longest = 0;
  for (const auto& s : replay.log().substeps)
    for (std::size_t p = 0; p < 32; ++p) longest = std::max(longest, s.path(p).size());
  CHECK(longest == 1);  // every commit is one VE call from the committed VE
  CHECK(std::count(replay.log().header.weak.begin(), replay.log().header.weak.end(), 1) == 4);
  CHECK(check_replay(replay, committed) == 32 * 3);
}

TEST_CASE("replay: the weak element's own packing (material.weak_packing_seed)", "[run][replay]") {
  // Shahin et al.'s trigger: the imperfection element's VEs come from
  // another packing of the same discs count, prepared like the scene's. Its
  // points start from that packing, every other point from the scene's, and
  // the replay (which prepares it again from the scene) rebuilds them all.
  const std::string dir = scratch("weak_packing");
  const LoadedScene l = tiny({{"material", {{"weak_pstar_factor", 1.0}, {"weak_packing_seed", 7}}},
                              {"macro", {{"axial_strain_target", 0.001}, {"weak_element", 2}}}});
  const MacroScene scene = parse_macro_scene(l);
  REQUIRE(scene.weak_packing_seed == 7);
  const auto material = make_dem_material(scene);
  LoadedScene other = l;
  other.json["seed"] = 7;
  const dem::VeState seven = make_ve_state(parse_macro_scene(other).ve);
  const dem::VeState weak = material->start_state(true), strong = material->start_state(false);
  REQUIRE(weak.discs.size() == strong.discs.size());
  CHECK(weak.h == seven.h);
  CHECK(weak.discs.sx == seven.discs.sx);
  CHECK(weak.discs.r == seven.discs.r);
  CHECK(weak.discs.sx != strong.discs.sx);
  CHECK(strong.discs.sx == material->prepared().discs.sx);
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(scene, scene_fingerprint(l.json), dir);
  CHECK(std::count(replay.log().header.weak.begin(), replay.log().header.weak.end(), 1) == 4);
  CHECK(check_replay(replay, committed) == 32 * 3);
  // Without an imperfection element the key has nothing to act on.
  const LoadedScene none =
      tiny({{"material", {{"weak_packing_seed", 7}}}, {"macro", {{"weak_element", 0}}}});
  CHECK_THROWS_WITH(parse_macro_scene(none), Catch::Contains("material.weak_packing_seed") &&
                                                 Catch::Contains("macro.weak_element"));
}

TEST_CASE("replay: continuing trials with cut steps", "[run][replay]") {
  const std::string dir = scratch("cuts");
  const LoadedScene l = tiny(
      {{"macro",
        {{"axial_strain_target", 0.001},
         {"newton", {{"max_iterations", 2}, {"max_cuts", 1}, {"accept_unconverged", true}}}}}});
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  CHECK(replay.log().substeps.size() == 4);  // two nominal steps, each cut in two
  CHECK(replay.steps() == std::vector<int>{0, 1, 2, 3, 4});
  CHECK(check_replay(replay, committed) == 32 * 3);
}

TEST_CASE("replay: a run resumed from a checkpoint, its journal cut and continued",
          "[run][replay]") {
  const LoadedScene l = tiny();
  const std::string whole = scratch("whole"), resumed = scratch("resumed");
  const Committed committed = run_recorded(l, whole);
  // A run checkpointed after step 1 that went on to step 2 before it was
  // killed: its journal holds a record past the checkpoint.
  run_recorded(l, resumed, 2, 1);
  CHECK(read_ve_paths(resumed, scene_fingerprint(l.json)).nominal_steps == 2);
  {
    const CheckpointFile ck =
        read_checkpoint(resumed + "/checkpoint.bin", scene_fingerprint(l.json), "femxdem-tiny");
    MacroRunStart start;
    start.checkpoint = &ck;
    MacroRun m(l, start);
    VePathsRecorder paths(true, m.dem_material(), resumed, m.name(), m.fingerprint());
    paths.resume(m.run(), resumed);
    CHECK(paths.note().empty());
    paths.start(m.run());
    while (!m.finished()) {
      m.advance();
      paths.after_step(m.run());
    }
  }
  // The same bytes as the run that never stopped, and the same VEs.
  CHECK(slurp(resumed + "/ve_paths.bin") == slurp(whole + "/ve_paths.bin"));
  CHECK(slurp(resumed + "/ve_start.bin") == slurp(whole + "/ve_start.bin"));
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), resumed);
  CHECK(check_replay(replay, committed) == 32 * 4);

  {  // a replay that drops one increment differs (the comparison can fail)
    // The journal written again from its decoded paths, point 5's last path
    // one increment short: the records re-encode to the same bytes, and the
    // replay of point 5 differs at the last step only.
    const std::string cut = scratch("dropped");
    const JournalContents j = read_journal(whole + "/ve_paths.bin", kVePathsKind);
    const VePathsLog log = read_ve_paths(whole, scene_fingerprint(l.json));
    {
      JournalWriter w(cut + "/ve_paths.bin", kVePathsKind, j.fingerprint);
      w.append(j.records[0]);
      for (int n = 1; n <= log.nominal_steps; ++n) {
        std::vector<int> steps;
        std::vector<double> eps;
        std::vector<std::vector<VePath>> paths;
        for (const VePathsSubstep& s : log.substeps) {
          if (s.nominal != n) continue;
          steps.push_back(s.step);
          eps.push_back(s.eps11);
          paths.emplace_back();
          for (std::size_t p = 0; p < log.points(); ++p)
            paths.back().emplace_back(s.path(p).begin(), s.path(p).end());
        }
        CHECK(ve_paths_step_record(n, steps, eps, paths) == j.records[static_cast<std::size_t>(n)]);
        if (n == log.nominal_steps) {
          REQUIRE(paths.back()[5].size() > 1);  // continued iterates
          paths.back()[5].pop_back();
        }
        w.append(ve_paths_step_record(n, steps, eps, paths));
      }
    }
    fs::copy_file(whole + "/ve_start.bin", cut + "/ve_start.bin");
    const VeReplay dropped(parse_macro_scene(l), scene_fingerprint(l.json), cut);
    CHECK(dem_test::state_differences(dropped.replay(5, 2), committed.at(2)[5]) == "");
    CHECK(dem_test::state_differences(dropped.replay(5, 3), committed.at(3)[5]) != "");
    CHECK(dem_test::state_differences(dropped.replay(6, 3), committed.at(3)[6]) == "");
  }
  {  // a journal of another scene is refused
    const LoadedScene other = tiny({{"seed", 2}});
    CHECK_THROWS_WITH(VeReplay(parse_macro_scene(other), scene_fingerprint(other.json), resumed),
                      Catch::Contains("ve_paths.bin: written for another scene"));
  }
  {  // a replay without ve_start.bin prepares the VE again, to the same bits
    fs::remove(resumed + "/ve_start.bin");
    const VeReplay again(parse_macro_scene(l), scene_fingerprint(l.json), resumed);
    CHECK(again.prepared_again());
    CHECK(dem_test::state_differences(again.replay(5, 3), committed.at(3)[5]) == "");
  }
  {  // a torn last record is dropped; the steps before it replay
    const std::string path = resumed + "/ve_paths.bin";
    const auto size = fs::file_size(path);
    fs::resize_file(path, size - 100);  // killed while appending step 3
    // A finished run's folder (no INCOMPLETE marker): not a torn tail but damage.
    CHECK_THROWS_WITH(VeReplay(parse_macro_scene(l), scene_fingerprint(l.json), resumed),
                      Catch::Contains("ve_paths.bin: damaged: record 3") &&
                          Catch::Contains("the run is finished (no INCOMPLETE marker)"));
    std::ofstream(resumed + "/INCOMPLETE") << "killed\n";  // as a killed run leaves it
    const VeReplay torn(parse_macro_scene(l), scene_fingerprint(l.json), resumed);
    CHECK(torn.log().torn_tail);
    CHECK(torn.last_step() == 2);
    CHECK(dem_test::state_differences(torn.replay(7, 2), committed.at(2)[7]) == "");
    CHECK_THROWS_WITH(torn.replay(7, 3), Catch::Contains("holds committed steps 0 … 2"));
  }
}

TEST_CASE("replay: a stop request ends a replay with RunStopped", "[run][replay]") {
  const std::string dir = scratch("stop");
  const LoadedScene l = tiny({{"macro", {{"axial_strain_target", 0.0005}}}});
  run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  std::atomic<bool> stop{true};
  CHECK_THROWS_AS(replay.replay(0, 1, {}, &stop), RunStopped);
  CHECK_THROWS_AS(replay.replay(40, 1), InputError);
  CHECK_THROWS_AS(replay.replay(0, 2), InputError);
}

TEST_CASE("replay: a step that fails after committing sub-steps leaves them in the journal",
          "[run][replay]") {
  // The cut scene's nominal step 2 commits its first half, then is stopped
  // (RunStopped, as a failure ends a run): after_failure records that
  // half, so the journal covers every row of macro.csv.
  const std::string dir = scratch("failed");
  const LoadedScene l = tiny(
      {{"macro",
        {{"axial_strain_target", 0.001},
         {"newton", {{"max_iterations", 2}, {"max_cuts", 1}, {"accept_unconverged", true}}}}}});
  MacroRun m(l);
  VePathsRecorder paths(true, m.dem_material(), dir, m.name(), m.fingerprint());
  paths.start(m.run());
  m.advance();
  paths.after_step(m.run());
  m.run().on_attempt = [&](const fem::StepReport&, double, fem::AttemptOutcome outcome) {
    if (outcome == fem::AttemptOutcome::Committed) m.request_stop();  // after this commit
  };
  CHECK_THROWS_AS(m.advance(), RunStopped);
  REQUIRE(m.run().fem.step == 3);  // one half of step 2 committed
  REQUIRE(m.run().nominal_steps_done == 1);
  paths.after_failure(m.run());
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  CHECK(replay.log().nominal_steps == 2);
  CHECK(replay.last_step() == 3);
  CHECK(replay.log().substeps.back().nominal == 2);
  for (int p : {0, 12, 31})
    CHECK(dem_test::state_differences(replay.replay(p, 3), m.dem_material()->committed(p)) == "");
}

TEST_CASE("replay: from the paths kept in memory, as from the file", "[run][replay]") {
  // The explorer replays the run it steps: the same records as the file,
  // decoded by the same code, give the same VEs bit for bit at every step.
  const LoadedScene l = tiny();
  MacroRun m(l);
  m.dem_material()->committed_paths().record(true);
  const auto points = static_cast<std::size_t>(m.run().problem.mesh.gauss_count());
  VePathsLog log = ve_paths_log(ve_paths_header(*m.dem_material(), m.name(), points));
  CHECK(log.points() == 32);
  CHECK(log.nominal_steps == 0);
  Committed committed;
  keep(m, committed);
  while (!m.finished()) {
    m.advance();
    append_ve_paths_step(log, m.run(), m.run().nominal_steps_done,
                         m.dem_material()->committed_paths().take());
    keep(m, committed);
  }
  CHECK(log.nominal_steps == 3);
  const VeReplay replay(m.scene(), log, m.dem_material()->prepared());
  CHECK(replay.steps() == std::vector<int>{0, 1, 2, 3});
  CHECK(check_replay(replay, committed) == 32 * 4);

  // The file of the same run holds the same paths.
  const std::string dir = scratch("memory");
  run_recorded(l, dir);
  const VeReplay from_file(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  REQUIRE(from_file.log().substeps.size() == log.substeps.size());
  for (std::size_t k = 0; k < log.substeps.size(); ++k) {
    CHECK(from_file.log().substeps[k].step == log.substeps[k].step);
    CHECK(from_file.log().substeps[k].begin == log.substeps[k].begin);
    CHECK(from_file.log().substeps[k].increments == log.substeps[k].increments);
  }

  // A record out of order, or of another prepared VE, is refused.
  VePathsLog copy = log;
  CHECK_THROWS_WITH(append_ve_paths_record(copy, ve_paths_step_record(7, {}, {}, {})),
                    Catch::Contains("VE paths (in memory)") && Catch::Contains("nominal step 7"));
  dem::VeState other = m.dem_material()->prepared();
  other.discs.r[0] *= 1.0 + 1e-12;
  CHECK_THROWS_WITH(VeReplay(m.scene(), log, other), Catch::Contains("another prepared VE"));
}
