// `femxdem render DIR --step N --frame-gauss E:G[,E:G]`: the VE view of those
// Gauss points at committed step N of the run in DIR, each VE rebuilt by
// replaying that one point from DIR/ve_paths.bin (run/ve_replay.hpp,
// docs/replay.md) — any point at any step, not only those with a snapshot or
// a checkpoint. Only the VE view: the macro field and the plots need the
// whole run's state at that step, which a checkpoint holds (render CHECKPOINT).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "femxdem/error.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "frames.hpp"
#include "progress.hpp"
#include "run_folder.hpp"
#include "scene_input.hpp"
#ifdef FEMXDEM_HAVE_OFFSCREEN
#include "femxdem/offscreen/offscreen.hpp"
#endif

namespace femxdem::cli {
namespace {

namespace fs = std::filesystem;

// The run's scene: --scene/--set/--preset if given, else the scene.json the
// run wrote (VeReplay checks it against ve_paths.bin's fingerprint).
LoadedScene run_scene(const fs::path& dir, const RenderOptions& o) {
  if (!o.scene.empty() || !o.sets.empty() || !o.preset.empty()) {
    if (o.scene.empty()) throw InputError("--set/--preset: give the run's scene with --scene too");
    return load_scene_with_overrides(o.scene, o.sets, o.preset);
  }
  const fs::path copy = dir / "scene.json";
  std::error_code ec;
  if (!fs::is_regular_file(copy, ec))
    throw InputError(copy.string() +
                     " is missing: give the run's scene with --scene and its --set overrides");
  return load_scene(copy.string());
}

}  // namespace

int render_replay_command(const RenderOptions& o) {
  const fs::path dir(o.checkpoint);
  // Options first: nothing is loaded or computed for a typo.
  FramesOptions frames = o.frames;
  if (frames.views == FramesOptions{}.views) frames.views = "ve";
  const FrameLayout layout = check_frame_options(frames);
  if (layout.views.macro || layout.views.plots)
    throw InputError(
        "--frame-views: rendering a run folder draws the VE view only (replayed); "
        "the macro field and the plots need the run's state at that step: render a "
        "checkpoint for them");
  if (frames.gauss.empty())
    throw InputError(
        "--frame-gauss: rendering a run folder needs the Gauss points whose VEs to "
        "replay, ELEMENT:GP (gauss.csv numbering)");
  const fs::path out = o.out.empty() ? dir : fs::path(o.out);
  check_output_folder(out);

  const LoadedScene loaded = run_scene(dir, o);
  const MacroScene scene = parse_macro_scene(loaded);
  const VeReplay replay(scene, scene_fingerprint(loaded.json), dir.string());
  const std::vector<std::int32_t> points = frame_gauss_points(frames, replay.points());
  const int step = o.step >= 0 ? o.step : replay.last_step();
  if (step > replay.last_step())
    throw InputError("--step " + std::to_string(step) + ": " + (dir / kVePathsFile).string() +
                     " holds committed steps 0 … " + std::to_string(replay.last_step()));

#ifndef FEMXDEM_HAVE_OFFSCREEN
  (void)layout;
  throw InputError(std::string("render: ") + kNoRenderer);
#else
  try {  // GL is checked before anything is replayed
    const std::string gl = offscreen::Context::shared().description();
    std::fprintf(stderr, "femxdem: rendering headless (%s)\n", gl.c_str());
  } catch (const std::exception& e) {
    throw InputError(std::string("render: ") + e.what());
  }
  if (replay.prepared_again())
    std::fprintf(stderr, "femxdem: %s is missing: the VE was prepared again from the scene\n",
                 (dir / kVeStartFile).string().c_str());

  frame::RunSnapshot s;
  s.scene = replay.log().header.scene;
  s.step = step;
  for (const VePathsSubstep& sub : replay.log().substeps)
    if (sub.step == step) s.eps11 = 100 * sub.eps11;
  auto ves = std::make_shared<frame::VeSet>(replay.points());
  s.ve_start_step.assign(replay.points(), 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::int32_t p = points[k];
    if ((*ves)[static_cast<std::size_t>(p)]) continue;  // listed twice
    Progress progress("replay " + frame::gauss_point_label(p));
    const dem::VeState ve = replay.replay(
        p, step,
        [&](int at, const dem::VeState& v) {
          if (at == 0) s.ve_start_step[static_cast<std::size_t>(p)] = v.step;
        },
        [&](int done, int total) {
          progress.update(static_cast<double>(done) / total,
                          std::to_string(done) + " / " + std::to_string(total) + " steps");
        });
    progress.finish();
    (*ves)[static_cast<std::size_t>(p)] = std::make_shared<const dem::VeState>(ve);
  }
  s.ve = ves;
  const frame::FrameSet set = frame::run_frame_set(s, 0, points, layout.views);

  std::error_code ec;
  fs::create_directories(out / "frames", ec);
  if (ec) throw OutputError("--out " + out.string() + ": cannot create frames/: " + ec.message());
  char name[64];
  std::snprintf(name, sizeof name, "render_step%06d.png", step);
  const std::string path = (out / "frames" / name).string();
  std::string err;
  if (!offscreen::render_frame_png(set, layout.width, layout.height, path, &err))
    throw OutputError("render: cannot write " + path + ": " + err);
  std::fprintf(stderr, "femxdem: step %d, e11 = %.3f %%, %s replayed\n", step, s.eps11,
               frame::gauss_point_label(points[0]).c_str());
  std::printf("frame: %s\n", path.c_str());
  return 0;
#endif
}

}  // namespace femxdem::cli
