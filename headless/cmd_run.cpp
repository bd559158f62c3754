// `femxdem run`: runs a scene and writes its outputs atomically.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <utility>

#include "commands.hpp"
#include "femxdem/dem/packing_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "progress.hpp"
#include "run_folder.hpp"
#include "scene_input.hpp"

namespace femxdem::cli {
namespace {

std::string snapshot_name(double eps) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "ve_eps%.4f.txt", eps);
  return buf;
}

int run_ve_scene(const LoadedScene& loaded, const std::string& out_dir) {
  const VeScene scene = parse_ve_scene(loaded);
  check_output_folder(out_dir);
  check_run_outputs(out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  if (scene.packing_file.empty()) {
    std::fprintf(stderr, "femxdem: %s: preparing the VE (%d discs)\n", scene.name.c_str(),
                 scene.packing.discs);
  } else {
    std::fprintf(stderr, "femxdem: %s: loading the VE from %s\n", scene.name.c_str(),
                 scene.packing_file.c_str());
  }
  // The VE is made (a packing file read and checked) before the folder is
  // touched: a bad packing is bad input, and leaves nothing behind.
  dem::PreparationReport prep;
  dem::VeState state = make_ve_state(scene, &prep);
  const dem::VeModel model = dem::make_ve_model(scene.dem, state.discs);
  if (prep.capped) {
    std::fprintf(stderr,
                 "femxdem: warning: an isotropic compression of the preparation stopped "
                 "at ve.max_compression_steps before equilibrium\n");
  }

  RunFolder folder(out_dir, RunFolder::Start::Fresh, scene.name);
  return folder.run([&] {
    std::vector<std::string> rows;
    std::vector<std::pair<double, dem::VeState>> snapshots;
    Progress progress("biaxial");
    dem::BiaxialCallbacks cb;
    cb.row = [&](const dem::BiaxialRow& r) { rows.push_back(dem::ve_csv_row(r)); };
    cb.snapshot = [&](double eps, const dem::VeState& st) { snapshots.emplace_back(eps, st); };
    cb.progress = [&](double f, const dem::BiaxialRow& r) {
      char detail[96];
      std::snprintf(detail, sizeof detail, "eps=%.2f%% q/s3=%.3f", 100 * r.eps_axial,
                    r.q_over_sigma3);
      progress.update(f, detail);
    };
    const int capped = dem::run_ve_biaxial(model, state, scene.driver, scene.test, cb);
    progress.finish();

    // Everything is computed: only now do the outputs appear.
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(fs::path(out_dir) / "snapshots", ec);
    if (ec) throw OutputError(out_dir + "/snapshots: cannot create the folder: " + ec.message());
    for (const auto& [eps, st] : snapshots) {
      dem::save_snapshot(st, (fs::path(out_dir) / "snapshots" / snapshot_name(eps)).string());
    }
    {
      AtomicFile scene_copy((fs::path(out_dir) / "scene.json").string());
      scene_copy.stream() << loaded.json.dump(2) << '\n';
      scene_copy.commit();
    }
    AtomicFile csv((fs::path(out_dir) / "ve.csv").string());
    csv.stream() << dem::ve_csv_header() << '\n';
    for (const auto& r : rows) csv.stream() << r << '\n';
    csv.commit();

    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (capped > 0) {
      std::fprintf(stderr,
                   "femxdem: warning: %d increments reached driver.max_relax_steps before "
                   "equilibrium (flagged in the relax_capped column)\n",
                   capped);
    }
    std::printf("femxdem: %s done in %.1f s (%lld DEM steps)\n", scene.name.c_str(), wall,
                static_cast<long long>(state.step));
    std::printf("output: %s\n", (fs::path(out_dir) / "ve.csv").string().c_str());
    std::printf("snapshots: %s (%zu files)\n", (fs::path(out_dir) / "snapshots").string().c_str(),
                snapshots.size());
    return 0;
  });
}

}  // namespace

int run_command(const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const LoadedScene loaded = load_scene_with_overrides(o.scene, o.sets, o.preset);
  // A resumed run continues in the folder of its checkpoint unless told
  // otherwise; a failed run's checkpoint (DIR/failed/) continues in DIR.
  std::string out = o.out;
  if (o.branch && (o.resume.empty() || o.out.empty()))
    throw InputError(
        "--branch needs --resume CHECKPOINT and --out DIR (a new folder: a branch "
        "never writes into its parent's)");
  if (out.empty() && !o.resume.empty()) {
    std::filesystem::path dir = std::filesystem::path(o.resume).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (dir.filename() == kFailedFolder && std::filesystem::exists(dir / kFailedMarker, ec))
      dir = dir.parent_path().empty() ? std::filesystem::path(".") : dir.parent_path();
    out = dir.string();
  }
  if (out.empty()) out = "out/" + loaded.name;
  switch (scene_kind(loaded.json, loaded.where)) {
    case SceneKind::FemBiaxial:
      return run_macro_scene(loaded, out, o);
    case SceneKind::VeBiaxial:
      break;
  }
  if (o.checkpoint_every > 0 || !o.resume.empty() || o.frames.requested() ||
      !o.newton_log.empty() || o.stop_after_steps > 0)
    throw InputError(loaded.where +
                     ": --checkpoint-every, --resume, --frames, --newton-log and "
                     "--stop-after-steps are for \"fem-biaxial\" scenes; this one is "
                     "\"ve-biaxial\"");
  return run_ve_scene(loaded, out);
}

Command add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scene (default: the embedded default scene)");
  cmd->add_option("scene", o->scene, "Scene file (.json) or embedded scene name");
  cmd->add_option("--out", o->out, "Output folder (default: out/<scene name>)");
  cmd->add_option("--set", o->sets, "Override a scene key: key=value (repeatable)");
  cmd->add_option(
      "--preset", o->preset,
      "Speed-accuracy preset applied to the scene before --set (see `femxdem presets`)");
  cmd->add_option("--threads", o->threads, "OpenMP threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "fem-biaxial: write OUT/checkpoint.bin every N committed load steps")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--resume", o->resume,
                  "fem-biaxial: continue from a checkpoint file (same scene and --set; "
                  "--out defaults to the checkpoint's folder)");
  cmd->add_flag("--branch", o->branch,
                "fem-biaxial, with --resume and --out: continue the checkpoint's run with changed "
                "Newton settings (macro.newton.* via --set or --preset) into a new folder; "
                "everything else must match the checkpoint's scene.json");
  cmd->add_option("--newton-log", o->newton_log,
                  "fem-biaxial: write every Newton iteration (committed, cut or failed attempts) "
                  "as CSV to this file (appended on --resume)");
  cmd->add_option("--balance", o->balance,
                  "fem-biaxial under mpirun: Gauss points to ranks cyclic, or cyclic then "
                  "re-partitioned between steps by each point's cost (results do not depend on it)")
      ->check(CLI::IsMember({"cost", "cyclic"}))
      ->capture_default_str();
  // Testing only (hidden): exit abruptly with code 137, as `kill -9` would,
  // once N load steps are done (after that step's checkpoint, if any).
  cmd->add_option("--stop-after-steps", o->stop_after_steps, "")
      ->check(CLI::Range(1, 100000000))
      ->group("");
  cmd->add_option("--frames", o->frames.eps,
                  "fem-biaxial: write PNG frames of the explorer's views at these e11 [%] "
                  "(comma-separated) into OUT/frames/")
      ->delimiter(',');
  add_frame_options(*cmd, o->frames, FrameCount::Several);
  return {cmd, [o] { return run_command(*o); }};
}

}  // namespace femxdem::cli
