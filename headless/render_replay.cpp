// `femxdem render DIR --step N --frame-gauss E:G[,E:G]`: the frame of
// committed step N of the run in DIR, each VE rebuilt by replaying that one
// point from DIR/ve_paths.bin (run/ve_replay.hpp, docs/replay.md) — any point
// at any step, not only those with a snapshot or a checkpoint. The macro
// field and the plots come from DIR/steps.bin (frame/step_journal.hpp) as the
// run had them at that step: the frame `femxdem run --frames` drew there,
// pixel for pixel (tests/cli/render_replay.sh). A folder without steps.bin
// (a run of an earlier femxdem) gives the VE view only.

#include <Eigen/Dense>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "femxdem/error.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/frame/step_journal.hpp"
#include "femxdem/io/video.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/fingerprint.hpp"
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

// --steps A:B: the committed steps from A to B that end a load step (with
// steps.bin the only ones it holds; a cut step's sub-steps inside it are
// left out), step 0 included when A is 0.
std::vector<int> render_range_steps(const std::string& text, const VeReplay& replay, bool journal) {
  const auto colon = text.find(':');
  const auto number = [&](const std::string& t, int& v) {
    char* end = nullptr;
    errno = 0;
    const long x = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || errno == ERANGE || x < 0 || x > replay.last_step())
      return false;
    v = static_cast<int>(x);
    return true;
  };
  int a = 0, b = 0;
  if (colon == std::string::npos || !number(text.substr(0, colon), a) ||
      !number(text.substr(colon + 1), b) || a > b)
    throw InputError("--steps '" + text + "': wants A:B, committed steps with 0 <= A <= B <= " +
                     std::to_string(replay.last_step()) + " (macro.csv's step column)");
  std::vector<int> steps;
  if (a == 0) steps.push_back(0);
  const auto& subs = replay.log().substeps;
  for (std::size_t k = 0; k < subs.size(); ++k) {
    const bool ends = k + 1 == subs.size() || subs[k + 1].nominal != subs[k].nominal;
    if ((ends || !journal) && subs[k].step >= std::max(a, 1) && subs[k].step <= b &&
        (steps.empty() || steps.back() != subs[k].step))
      steps.push_back(subs[k].step);
  }
  if (steps.empty()) throw InputError("--steps '" + text + "': no load step ends in that range");
  return steps;
}

// --video FILE, checked before anything is computed: ffmpeg on the PATH,
// an .mp4 name in an existing folder, no file there. Returns ffmpeg's path.
std::string check_video_option(const std::string& video) {
  if (video.empty()) return "";
  if (fs::path(video).extension() != ".mp4")
    throw InputError("--video " + video + ": name an .mp4 file (H.264 video)");
  const fs::path parent = fs::path(video).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw InputError("--video " + video + ": its folder " + parent.string() + " does not exist");
  if (fs::exists(fs::symlink_status(video, ec)))
    throw InputError("--video " + video + ": exists; a video never replaces a file");
  const std::string ffmpeg = io::find_ffmpeg();
  if (ffmpeg.empty())
    throw InputError("--video " + video +
                     ": ffmpeg is not on the PATH (Debian: apt-get install ffmpeg; "
                     "scripts/setup.sh installs it); without --video the frames alone are written");
  return ffmpeg;
}

// The frames as the --video file; without --video a line saying how.
void make_video(const fs::path& frames, std::size_t count, const std::string& ffmpeg,
                const std::string& video) {
  const std::string pattern = (frames / "frame-%05d.png").string();
  if (video.empty()) {
    std::fprintf(stderr,
                 "femxdem: %zu frames written (a video of them: --video FILE.mp4, with ffmpeg)\n",
                 count);
    return;
  }
  const std::string error = io::encode_video(ffmpeg, pattern, video);
  if (!error.empty())
    throw OutputError("--video " + video + ": " + error +
                      " (the frames are kept; by hand: " + io::video_command(pattern, video) + ")");
  std::fprintf(stderr, "femxdem: video of %zu frames at %d frames/s\n", count, io::kVideoFps);
  std::printf("video: %s\n", video.c_str());
}

}  // namespace

int render_replay_command(const RenderOptions& o) {
  const fs::path dir(o.checkpoint);
  // Options first: nothing is loaded or computed for a typo.
  FramesOptions frames = o.frames;
  std::error_code ec;
  const bool journal = fs::is_regular_file(dir / frame::kStepsFile, ec);
  if (!journal && frames.views == FramesOptions{}.views) frames.views = "ve";
  const FrameLayout layout = check_frame_options(frames);
  if (!journal && (layout.views.macro || layout.views.plots))
    throw InputError("--frame-views: " + (dir / frame::kStepsFile).string() +
                     " is missing (a run of an earlier femxdem), so rendering this folder draws "
                     "the VE view only (replayed); render a checkpoint for the macro field and "
                     "the plots");
  if (!journal && frames.gauss.empty())
    throw InputError(
        "--frame-gauss: rendering a run folder without steps.bin needs the Gauss points whose "
        "VEs to replay, ELEMENT:GP (gauss.csv numbering)");
  const fs::path out = o.out.empty() ? dir : fs::path(o.out);
  check_output_folder(out);
  check_render_outputs(out);
  const std::string ffmpeg = check_video_option(o.video);

  const LoadedScene loaded = run_scene(dir, o);
  const MacroScene scene = parse_macro_scene(loaded);
  const VeReplay replay(scene, scene_fingerprint(loaded.json), dir.string());
  std::vector<std::int32_t> points = frame_gauss_points(frames, replay.points());
  // --step N (one frame), or --steps A:B (the committed load steps' ends
  // from A to B, one frame each).
  const bool range = !o.steps.empty();
  const std::vector<int> steps = range
                                     ? render_range_steps(o.steps, replay, journal)
                                     : std::vector<int>{o.step >= 0 ? o.step : replay.last_step()};
  const std::vector<std::int32_t> points0 = points;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const int step = steps[n];
    points = points0;
    if (step > replay.last_step())
      throw InputError("--step " + std::to_string(step) + ": " + (dir / kVePathsFile).string() +
                       " holds committed steps 0 … " + std::to_string(replay.last_step()));
    // With steps.bin: the run's state when committed step `step` ended its
    // nominal load step (the explorer's steps), as it was live then.
    frame::RunSnapshot s;
    int field = 0;
    if (journal) {
      int nominal = 0;
      for (std::size_t k = 0; k < replay.log().substeps.size(); ++k) {
        const VePathsSubstep& sub = replay.log().substeps[k];
        if (sub.step != step) continue;
        const bool ends = k + 1 == replay.log().substeps.size() ||
                          replay.log().substeps[k + 1].nominal != sub.nominal;
        if (!ends)
          throw InputError("--step " + std::to_string(step) + " is a sub-step inside load step " +
                           std::to_string(sub.nominal) +
                           " (a cut step); steps.bin holds the load steps' ends");
        nominal = sub.nominal;
      }
      const frame::RunSnapshot live =
          frame::read_step_journal(dir.string(), scene_fingerprint(loaded.json));
      if (nominal + 1 > static_cast<int>(live.history.size()))
        throw InputError("--step " + std::to_string(step) + ": " +
                         (dir / frame::kStepsFile).string() + " holds load steps 0 … " +
                         std::to_string(live.history.size() - 1));
      s = frame::snapshot_live_at(live, nominal);
      field = frame::run_field_index(s, frames.field);
      if (field < 0)
        throw InputError("--frame-field: '" + frames.field + "' is not a field of this run");
      if (points.empty() && !s.fields.empty()) {  // as --frames: the most strained point
        const auto& v = s.fields.front().values;
        points.push_back(
            static_cast<std::int32_t>(std::max_element(v.begin(), v.end()) - v.begin()));
      }
    }

#ifndef FEMXDEM_HAVE_OFFSCREEN
    (void)layout;
    throw InputError(std::string("render: ") + kNoRenderer);
#else
    if (n == 0) {
      try {  // GL is checked before anything is replayed
        const std::string gl = offscreen::Context::shared().description();
        std::fprintf(stderr, "femxdem: rendering headless (%s)\n", gl.c_str());
      } catch (const std::exception& e) {
        throw InputError(std::string("render: ") + e.what());
      }
      if (replay.prepared_again())
        std::fprintf(stderr, "femxdem: %s is missing: the VE was prepared again from the scene\n",
                     (dir / kVeStartFile).string().c_str());
    }
    if (!journal) {
      s.scene = replay.log().header.scene;
      s.step = step;
      for (const VePathsSubstep& sub : replay.log().substeps)
        if (sub.step == step) s.eps11 = 100 * sub.eps11;
      s.ve_start_step.assign(replay.points(), 0);
    }
    if (s.ve_start_step.size() != replay.points()) s.ve_start_step.assign(replay.points(), 0);
    auto ves = std::make_shared<frame::VeSet>(replay.points());
    // Without the VE view nothing is replayed (the point's histories come from steps.bin).
    for (std::size_t k = 0; k < points.size() && layout.views.ve; ++k) {
      const std::int32_t p = points[k];
      if ((*ves)[static_cast<std::size_t>(p)]) continue;  // listed twice
      Progress progress("replay " + frame::gauss_point_label(p));
      if (!journal) s.ve_start_step[static_cast<std::size_t>(p)] = replay.start_state(p).step;
      VeReplay::From from;
      const dem::VeState ve = replay.replay(
          p, step, VeReplay::AtStep{},
          [&](int done, int total) {
            progress.update(static_cast<double>(done) / total,
                            std::to_string(done) + " / " + std::to_string(total) + " steps");
          },
          nullptr, &from);
      progress.finish();
      if (!from.note.empty()) std::fprintf(stderr, "femxdem: %s\n", from.note.c_str());
      if (from.keyframe)
        std::fprintf(stderr, "femxdem: %s replayed from its keyframe at step %d\n",
                     frame::gauss_point_label(p).c_str(), from.step);
      (*ves)[static_cast<std::size_t>(p)] = std::make_shared<const dem::VeState>(ve);
    }
    s.ve = ves;
    const frame::FrameSet set = frame_set_for_scale(
        [&] { return frame::run_frame_set(s, field, points, layout.views); }, frames);

    fs::create_directories(out / "frames", ec);
    if (ec) throw OutputError("--out " + out.string() + ": cannot create frames/: " + ec.message());
    // One step: render_stepNNNNNN.png; a range: frame-00001.png, ... in step order.
    char name[64];
    if (range)
      std::snprintf(name, sizeof name, "frame-%05zu.png", n + 1);
    else
      std::snprintf(name, sizeof name, "render_step%06d.png", step);
    const std::string path = (out / "frames" / name).string();
    std::string err;
    if (!offscreen::render_frame_png(set, layout.width, layout.height, path, &err))
      throw OutputError("render: cannot write " + path + ": " + err);
    std::fprintf(stderr, "femxdem: step %d, e11 = %.3f %%, %s replayed\n", step, s.eps11,
                 frame::gauss_point_label(points[0]).c_str());
    if (range) std::fprintf(stderr, "femxdem: frame %zu/%zu written\n", n + 1, steps.size());
    std::printf("frame: %s\n", path.c_str());
  }
  if (range) make_video(out / "frames", steps.size(), ffmpeg, o.video);
  return 0;
#endif
  }

}  // namespace femxdem::cli
