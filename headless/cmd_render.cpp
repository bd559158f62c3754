// `femxdem render CHECKPOINT`: one PNG frame of the explorer's views (macro
// field, VE of chosen Gauss points, plots) for the state a macro-run
// checkpoint holds, drawn by the same frame builder (femxdem/frame/run_view.hpp)
// and headless renderer (femxdem/offscreen/offscreen.hpp) as `run --frames`.
//
// The scene is rebuilt as on --resume (cmd_run_macro.cpp): the checkpoint
// stores the scene's name and fingerprint; the scene is the one given with
// --scene/--set, else the embedded scene of that name, else the scene.json the
// run wrote beside the checkpoint, whichever has the checkpoint's fingerprint.
// Given a run folder instead, render_replay.cpp draws replayed VEs.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>

#include "commands.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/frame/step_journal.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/run/ve_paths.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "frames.hpp"
#include "run_folder.hpp"
#include "scene_input.hpp"
#ifdef FEMXDEM_HAVE_OFFSCREEN
#include "femxdem/offscreen/offscreen.hpp"
#endif

namespace femxdem::cli {
namespace {

namespace fs = std::filesystem;

// The fingerprint stored in the header (bytes 12..20), 0 if the file is too
// short: read_checkpoint then refuses it with the reason.
std::uint64_t header_fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[20];
  if (!in || !in.read(head, sizeof head)) return 0;
  std::uint64_t fp = 0;
  std::memcpy(&fp, head + 12, 8);
  return fp;
}

// The scene the checkpoint was written for (see the file comment).
LoadedScene checkpoint_scene(const CheckpointFile& ck, const RenderOptions& o) {
  std::vector<std::string> tried;
  auto matches = [&](const LoadedScene& l) {
    const bool ok = scene_fingerprint(l.json) == ck.fingerprint;
    if (!ok) tried.push_back(l.where);
    return ok;
  };
  if (!o.scene.empty() || !o.sets.empty() || !o.preset.empty()) {
    const LoadedScene l =
        load_scene_with_overrides(o.scene.empty() ? ck.scene_name : o.scene, o.sets, o.preset);
    if (matches(l)) return l;
    throw InputError("checkpoint " + ck.path + ": written for another scene than " + l.where +
                     " (with the --set overrides given); render with the scene file and --set "
                     "overrides of the run");
  }
  try {
    const LoadedScene l = load_scene(ck.scene_name);
    if (matches(l)) return l;
  } catch (const InputError&) {
    tried.push_back("embedded:" + ck.scene_name + " (not found)");
  }
  fs::path dir = fs::path(ck.path).parent_path();
  if (dir.empty()) dir = ".";
  const fs::path copy = dir / "scene.json";
  if (fs::exists(copy)) {
    LoadedScene l = load_scene(copy.string());
    l.name = ck.scene_name;
    if (matches(l)) return l;
  } else {
    tried.push_back(copy.string() + " (missing)");
  }
  std::string list;
  for (const auto& t : tried) list += (list.empty() ? "" : ", ") + t;
  throw InputError("checkpoint " + ck.path + " (scene '" + ck.scene_name +
                   "'): no scene with its fingerprint (tried " + list +
                   "); give the run's scene with --scene and its --set overrides");
}

}  // namespace

int render_command(const RenderOptions& o) {
  // A run folder (it has the replay journal, or --step asks for one) is
  // replayed; any other folder is refused as a checkpoint file below.
  std::error_code ec0;
  if (!o.steps.empty() && o.step >= 0)
    throw InputError("--steps " + o.steps + " and --step: give one (a range or a step)");
  if (!o.video.empty() && o.steps.empty())
    throw InputError("--video " + o.video +
                     ": a video is of a step range, give --steps A:B (femxdem render DIR --steps "
                     "A:B --video FILE.mp4)");
  if (fs::is_directory(o.checkpoint, ec0) &&
      (o.step >= 0 || !o.steps.empty() || fs::exists(fs::path(o.checkpoint) / kVePathsFile, ec0)))
    return render_replay_command(o);
  if (!o.steps.empty())
    throw InputError(
        "--steps: a checkpoint holds one step; --steps is for a run folder "
        "(femxdem render DIR --steps A:B)");
  if (o.step >= 0)
    throw InputError(
        "--step: a checkpoint holds one step; --step is for a run folder "
        "(femxdem render DIR --step N, docs/replay.md)");
  // Options first: nothing is loaded or computed for a typo.
  const FrameLayout layout = check_frame_options(o.frames);
  fs::path out = o.out;
  if (out.empty()) {
    out = fs::path(o.checkpoint).parent_path();
    if (out.empty()) out = ".";
  }
  check_output_folder(out);
  check_render_outputs(out);

  // The checkpoint (verified: magic, version, size, checksum) and its scene.
  const CheckpointFile ck = read_checkpoint(o.checkpoint, header_fingerprint(o.checkpoint), "");
  const LoadedScene loaded = checkpoint_scene(ck, o);
  if (const SceneKind kind = scene_kind(loaded.json, loaded.where); kind != SceneKind::FemBiaxial)
    throw InputError(loaded.where + ": kind = \"" + scene_kind_name(kind) +
                     "\"; checkpoints are of \"fem-biaxial\" scenes");

#ifndef FEMXDEM_HAVE_OFFSCREEN
  (void)layout;
  throw InputError(std::string("render: ") + kNoRenderer);
#else
  try {  // GL is checked before the VE is prepared
    const std::string gl = offscreen::Context::shared().description();
    std::fprintf(stderr, "femxdem: rendering headless (%s)\n", gl.c_str());
  } catch (const std::exception& e) {
    throw InputError(std::string("render: ") + e.what());
  }

  const MacroScene scene = parse_macro_scene(loaded);
  std::fprintf(stderr, "femxdem: %s: rebuilding the run (material %s) for checkpoint %s, step %d\n",
               ck.scene_name.c_str(), scene.material_type.c_str(), ck.path.c_str(), ck.step);
  MacroRunStart start;
  start.checkpoint = &ck;
  const MacroRun macro(loaded, scene, start);
  const fem::BiaxialRun& run = macro.run();
  const fem::Material& material = macro.material();

  frame::RunRecorder recorder;
  // Only the VEs drawn are copied (the points checked against the mesh first).
  recorder.watch(
      frame_gauss_points(o.frames, static_cast<std::size_t>(run.problem.mesh.gauss_count())));
  recorder.record(run, material);
  frame::RunSnapshot s;
  s.scene = ck.scene_name;
  std::vector<std::int32_t> gps;
  frame::FrameSet set = frame_set_for_scale(
      [&] { return recorded_frame_set(recorder, run, material, o.frames, layout.views, s, gps); },
      o.frames);
  // The run's steps.bin beside the checkpoint, if it reaches the checkpoint's
  // step: the histories and curves as the run had them there (the frame
  // `femxdem run --frames` drew, pixel for pixel), the VEs the checkpoint's.
  fs::path ck_dir = fs::path(o.checkpoint).parent_path();
  if (ck_dir.empty()) ck_dir = ".";
  const fs::path steps = ck_dir / frame::kStepsFile;
  std::error_code jec;
  if (fs::is_regular_file(steps, jec)) {
    try {
      const frame::RunSnapshot live = frame::read_step_journal(ck_dir.string(), ck.fingerprint);
      if (run.nominal_steps_done < static_cast<int>(live.history.size())) {
        frame::RunSnapshot j = frame::snapshot_live_at(live, run.nominal_steps_done);
        j.ve = s.ve;  // the checkpoint's committed VEs of the points drawn
        j.scene = s.scene;
        set = frame_set_for_scale(
            [&] {
              return frame::run_frame_set(j, frame::run_field_index(s, o.frames.field), gps,
                                          layout.views);
            },
            o.frames);
        std::fprintf(stderr, "femxdem: histories from %s\n", steps.c_str());
      }
    } catch (const InputError& e) {  // another run's, or damaged: the checkpoint alone
      std::fprintf(stderr, "femxdem: note: %s not used: %s\n", steps.c_str(), e.what());
    }
  }

  std::error_code ec;
  fs::create_directories(out / "frames", ec);
  if (ec) throw OutputError("--out " + out.string() + ": cannot create frames/: " + ec.message());
  char name[64];
  std::snprintf(name, sizeof name, "render_step%06lld.png", static_cast<long long>(s.step));
  const std::string path = (out / "frames" / name).string();
  std::string err;
  if (!offscreen::render_frame_png(set, layout.width, layout.height, path, &err))
    throw OutputError("render: cannot write " + path + ": " + err);
  std::fprintf(stderr, "femxdem: step %lld, e11 = %.3f %%, %s\n", static_cast<long long>(s.step),
               s.eps11, frame::gauss_point_label(gps.empty() ? 0 : gps[0]).c_str());
  std::printf("frame: %s\n", path.c_str());
  return 0;
#endif
}

Command add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "fem-biaxial: write one PNG frame of the explorer's views for a checkpoint's state, or "
      "of the VEs of chosen Gauss points at any step of a run folder, replayed "
      "(OUT/frames/render_stepNNNNNN.png)");
  cmd->add_option("checkpoint", o->checkpoint,
                  "Checkpoint file (run --checkpoint-every), or a DEM run's output folder "
                  "(its steps.bin and ve_paths.bin: the frame of --step, the VEs replayed, "
                  "docs/replay.md)")
      ->required();
  cmd->add_option("--step", o->step,
                  "Run folder only: the committed step (macro.csv's step column; default the "
                  "last recorded)")
      // An int's range (NonNegativeNumber's is a double's: a 309-digit bound in the message).
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  cmd->add_option("--steps", o->steps,
                  "Run folder only: A:B, a frame of every committed load step from A to B as "
                  "OUT/frames/frame-00001.png, ...");
  cmd->add_option("--video", o->video,
                  "With --steps: the frames as an MP4 video too (H.264, 10 frames/s; needs ffmpeg "
                  "on the PATH; never over a file)");
  cmd->add_option("--out", o->out, "Output folder (default: the checkpoint's folder, or DIR)");
  cmd->add_option("--scene", o->scene,
                  "The run's scene file or embedded name (default: the checkpoint's scene, "
                  "embedded or the scene.json beside the checkpoint)");
  cmd->add_option("--set", o->sets, "The run's scene overrides: key=value (repeatable)");
  cmd->add_option("--preset", o->preset, "The run's --preset");
  add_frame_options(*cmd, o->frames, FrameCount::One);
  return {cmd, [o] { return render_command(*o); }};
}

}  // namespace femxdem::cli
