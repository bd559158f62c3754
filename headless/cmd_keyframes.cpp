// `femxdem keyframes DIR --every K [--gauss E:G,...] [--threads N]`: writes
// the keyframes of a DEM run folder (run/ve_keyframes.hpp) after the run, by
// replaying each point once from step 0 (run/ve_replay.hpp) and keeping its
// VE at the end of every K-th load step. A replay of that point then starts
// from the nearest keyframe (docs/replay.md, "Keyframes"). Points are
// independent: each is one thread's work and one file, so the files do not
// depend on --threads.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/ve_keyframes.hpp"
#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "frames.hpp"
#include "progress.hpp"

namespace femxdem::cli {
namespace {

namespace fs = std::filesystem;

struct KeyframesOptions {
  std::string dir;
  int every = 0;
  std::vector<std::string> gauss;
  int threads = 0;
};

int keyframes_command(const KeyframesOptions& o) {
  // Options first: nothing is read or replayed for a typo.
  if (o.every < 1)
    throw InputError("--every: expected a number of load steps ≥ 1, got " +
                     std::to_string(o.every));
  FramesOptions gauss_only;  // --frame-gauss's checks, for the same E:G syntax
  gauss_only.gauss = o.gauss;
  const auto as_gauss = [](const InputError& e) {  // named as this command's option
    std::string m = e.what();
    if (m.rfind("--frame-gauss", 0) == 0) m = "--gauss" + m.substr(13);
    return InputError(m);
  };
  try {
    check_frame_options(gauss_only);
  } catch (const InputError& e) {
    throw as_gauss(e);
  }
  const fs::path dir(o.dir);
  const fs::path copy = dir / "scene.json";
  std::error_code ec;
  if (!fs::is_regular_file(copy, ec))
    throw InputError(copy.string() + " is missing: not a run folder written by femxdem run");
  const LoadedScene loaded = load_scene(copy.string());
  const MacroScene scene = parse_macro_scene(loaded);
  const VeReplay replay(scene, scene_fingerprint(loaded.json), dir.string());
  std::vector<std::int32_t> points;
  try {
    points = frame_gauss_points(gauss_only, replay.points());
  } catch (const InputError& e) {
    throw as_gauss(e);
  }
  if (points.empty())
    for (std::size_t p = 0; p < replay.points(); ++p)
      points.push_back(static_cast<std::int32_t>(p));
  const std::vector<std::size_t> at = ve_keyframe_substeps(replay.log(), o.every);
  if (at.empty())
    throw InputError("--every " + std::to_string(o.every) + ": " + (dir / kVePathsFile).string() +
                     " holds " + std::to_string(replay.log().nominal_steps) +
                     " load steps, fewer than K: no keyframe to write");
  const int last = replay.log().substeps[at.back() - 1].step;

  const unsigned threads = o.threads > 0
                               ? static_cast<unsigned>(o.threads)
                               : std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<std::uint64_t> bytes{0};
  std::exception_ptr error;
  std::mutex mutex;
  Progress progress("keyframes");
  const auto work = [&] {
    for (std::size_t i; (i = next++) < points.size();) {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (error) return;
      }
      try {
        bytes +=
            write_ve_keyframes(replay, dir.string(), static_cast<std::size_t>(points[i]), o.every);
        const std::lock_guard<std::mutex> lock(mutex);
        const std::size_t n = ++done;
        progress.update(static_cast<double>(n) / points.size(),
                        std::to_string(n) + " / " + std::to_string(points.size()) + " points");
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  progress.finish();
  if (error) std::rethrow_exception(error);
  std::printf(
      "keyframes: %zu points x %zu keyframes (every %d load steps, last at step %d), "
      "%.1f MB in %s\n",
      points.size(), at.size(), o.every, last, static_cast<double>(bytes.load()) / 1e6,
      (dir / kVeKeyframesDir).string().c_str());
  return 0;
}

}  // namespace

Command add_keyframes_command(CLI::App& app) {
  auto o = std::make_shared<KeyframesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "keyframes",
      "DEM run folder: write keyframes of the VEs (DIR/ve_keyframes/), every K load steps, so "
      "that replaying a point (render DIR --step N, the explorer) starts near N "
      "(docs/replay.md)");
  cmd->add_option("dir", o->dir, "A DEM run's output folder (its scene.json and ve_paths.bin)")
      ->required();
  cmd->add_option("--every", o->every, "A keyframe every K load steps (K ≥ 1)")->required();
  cmd->add_option("--gauss", o->gauss,
                  "Only these Gauss points, ELEMENT:GP (gauss.csv numbering), comma-separated "
                  "(default: every point)")
      ->delimiter(',');
  cmd->add_option("--threads", o->threads, "Points replayed at once (default: up to 2)")
      ->check(CLI::Range(0, 256));
  return {cmd, [o] { return keyframes_command(*o); }};
}

}  // namespace femxdem::cli
