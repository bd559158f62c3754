// Keyframes (run/ve_keyframes.hpp, docs/replay.md "Keyframes"): a replay that
// starts from a point's nearest keyframe at or before the step asked for
// gives the VE the run committed there, bit for bit — the same bytes as the
// replay from step 0 — and does fewer sub-steps. A keyframe that does not
// belong to the folder's journal (another point's, another scene's, other
// paths) is not used: the replay goes the long way and says why.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <string>

#include "dem_test_helpers.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/run/ve_keyframes.hpp"
#include "femxdem/run/ve_paths_output.hpp"
#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/registry.hpp"
#include "scratch_dir.hpp"

using namespace femxdem;
namespace fs = std::filesystem;

namespace {

std::string scratch(const std::string& name) {
  return femxdem_test::scratch_dir("femxdem_keyframes", name);
}

LoadedScene tiny(const nlohmann::json& changes = nlohmann::json::object()) {
  LoadedScene l = load_scene("femxdem-tiny");
  l.json.merge_patch(changes);
  return l;
}

std::string bytes_of(const dem::VeState& ve) {
  CheckpointWriter w;
  dem::save_ve_state(w, ve);
  return w.bytes();
}

// Committed VE of every point after each nominal step, by committed step.
using Committed = std::map<int, std::vector<dem::VeState>>;

Committed run_recorded(const LoadedScene& loaded, const std::string& dir) {
  MacroRun m(loaded);
  VePathsRecorder paths(true, m.dem_material(), dir, m.name(), m.fingerprint());
  paths.start(m.run());
  Committed out;
  const auto keep = [&] {
    auto& v = out[m.run().fem.step];
    for (int p = 0; p < m.run().problem.mesh.gauss_count(); ++p)
      v.push_back(m.dem_material()->committed(p));
  };
  keep();
  while (!m.finished()) {
    m.advance();
    paths.after_step(m.run());
    keep();
  }
  return out;
}

}  // namespace

TEST_CASE("keyframes: a replay from a keyframe is the full replay, bit for bit", "[run][replay]") {
  const std::string dir = scratch("tiny");
  const LoadedScene l = tiny();
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  REQUIRE(replay.last_step() == 3);
  REQUIRE(committed.size() == 4);
  // No keyframes yet: from step 0.
  VeReplay::From from;
  replay.replay(5, 3, {}, {}, nullptr, &from);
  CHECK_FALSE(from.keyframe);
  CHECK(from.step == 0);

  CHECK(ve_keyframe_substeps(replay.log(), 2) == std::vector<std::size_t>{2});
  CHECK(ve_keyframe_substeps(replay.log(), 1) == std::vector<std::size_t>{1, 2, 3});
  for (std::size_t p = 0; p < replay.points(); ++p)
    CHECK(write_ve_keyframes(replay, dir, p, 2) > 0);
  for (std::size_t p = 0; p < replay.points(); ++p) {
    for (const auto& [step, ves] : committed) {
      INFO("point " << p << ", step " << step);
      VeReplay::From f;
      int total = -1;
      const dem::VeState fast = replay.replay(
          static_cast<int>(p), step, {}, [&](int, int t) { total = t; }, nullptr, &f);
      const dem::VeState slow = replay.replay(static_cast<int>(p), step, {}, {}, nullptr, nullptr,
                                              /*keyframes=*/false);
      // The run's committed VE, every field, and the same bytes as from step 0.
      CHECK(dem_test::state_differences(fast, ves[p]) == "");
      CHECK(bytes_of(fast) == bytes_of(slow));
      CHECK(f.keyframe == (step >= 2));
      CHECK(f.step == (step >= 2 ? 2 : 0));
      CHECK(f.note == "");
      if (step == 3) CHECK(total == 1);  // one sub-step after the keyframe, not three
    }
  }
}

TEST_CASE("keyframes: at the ends of cut load steps", "[run][replay]") {
  // Two nominal steps cut into two sub-steps each: a keyframe ends a load
  // step (committed steps 2 and 4), never a sub-step inside one.
  const std::string dir = scratch("cuts");
  const LoadedScene l = tiny(
      {{"macro",
        {{"axial_strain_target", 0.001},
         {"newton", {{"max_iterations", 2}, {"max_cuts", 1}, {"accept_unconverged", true}}}}}});
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  REQUIRE(replay.log().substeps.size() == 4);
  CHECK(ve_keyframe_substeps(replay.log(), 1) == std::vector<std::size_t>{2, 4});
  for (std::size_t p = 0; p < replay.points(); ++p) write_ve_keyframes(replay, dir, p, 1);
  for (std::size_t p = 0; p < replay.points(); ++p)
    for (int step = 0; step <= 4; ++step) {
      INFO("point " << p << ", step " << step);
      VeReplay::From f;
      const dem::VeState fast = replay.replay(static_cast<int>(p), step, {}, {}, nullptr, &f);
      const dem::VeState slow = replay.replay(static_cast<int>(p), step, {}, {}, nullptr, nullptr,
                                              /*keyframes=*/false);
      CHECK(bytes_of(fast) == bytes_of(slow));
      CHECK(f.step == (step >= 4 ? 4 : step >= 2 ? 2 : 0));
      if (committed.count(step))
        CHECK(dem_test::state_differences(fast, committed.at(step)[p]) == "");
    }
}

TEST_CASE("keyframes: a keyframe of another history is not used", "[run][replay]") {
  const std::string dir = scratch("foreign");
  const LoadedScene l = tiny();
  const Committed committed = run_recorded(l, dir);
  const VeReplay replay(parse_macro_scene(l), scene_fingerprint(l.json), dir);
  write_ve_keyframes(replay, dir, 3, 1);
  write_ve_keyframes(replay, dir, 4, 1);

  SECTION("another point's file") {
    fs::copy_file(ve_keyframes_file(dir, 4), ve_keyframes_file(dir, 3),
                  fs::copy_options::overwrite_existing);
    VeReplay::From f;
    const dem::VeState ve = replay.replay(3, 3, {}, {}, nullptr, &f);
    CHECK_FALSE(f.keyframe);
    CHECK_THAT(f.note, Catch::Contains("another point"));
    CHECK(dem_test::state_differences(ve, committed.at(3)[3]) == "");
  }
  SECTION("a keyframe whose paths are not the journal's") {
    // The right scene, point and start VE, but a path hash that is not
    // that of the journal's paths up to its step (a folder whose
    // ve_paths.bin was rewritten by another run): the VE it holds is
    // another history's (here deliberately another step's).
    VeKeyframeWriter w(dir, replay.fingerprint(), 3, replay.log().header.start_hash, 1);
    w.add(2, ve_path_hash(replay.log(), 3, 1), committed.at(1)[3]);
    w.commit();
    VeReplay::From f;
    const dem::VeState ve = replay.replay(3, 3, {}, {}, nullptr, &f);
    CHECK_FALSE(f.keyframe);
    CHECK_THAT(f.note, Catch::Contains("other paths"));
    CHECK(dem_test::state_differences(ve, committed.at(3)[3]) == "");
  }
  SECTION("another scene's file") {
    const std::string other = scratch("foreign_other");
    const LoadedScene l2 = tiny({{"macro", {{"axial_strain_target", 0.0012}}}});
    run_recorded(l2, other);
    const VeReplay r2(parse_macro_scene(l2), scene_fingerprint(l2.json), other);
    write_ve_keyframes(r2, other, 3, 1);
    fs::copy_file(ve_keyframes_file(other, 3), ve_keyframes_file(dir, 3),
                  fs::copy_options::overwrite_existing);
    VeReplay::From f;
    const dem::VeState ve = replay.replay(3, 3, {}, {}, nullptr, &f);
    CHECK_FALSE(f.keyframe);
    CHECK_THAT(f.note, Catch::Contains("another scene"));
    CHECK(dem_test::state_differences(ve, committed.at(3)[3]) == "");
  }
  SECTION("a damaged file") {
    const std::string path = ve_keyframes_file(dir, 3);
    const auto size = fs::file_size(path);
    fs::resize_file(path, size / 2);
    VeReplay::From f;
    const dem::VeState ve = replay.replay(3, 3, {}, {}, nullptr, &f);
    CHECK(dem_test::state_differences(ve, committed.at(3)[3]) == "");
  }
}
