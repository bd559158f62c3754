// `femxdem run` for macro (FEM) scenes: the biaxial test on the mesh, with a
// closed-form material or a DEM Volume Element at every Gauss point.
// Checkpoint and restart (docs/checkpoint.md): --checkpoint-every N writes
// OUT/checkpoint.bin every N load steps; --resume FILE continues from one.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "commands.hpp"
#include "femxdem/coupling/dem_run_view.hpp"
#include "femxdem/error.hpp"
#include "femxdem/frame/step_journal.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/macro_output.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/run/memory_budget.hpp"
#include "femxdem/run/ve_keyframes_output.hpp"
#include "femxdem/run/ve_paths_output.hpp"
#include "femxdem/scene/branch.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "frames.hpp"
#include "newton_log.hpp"
#include "parallel/ranks.hpp"
#include "progress.hpp"
#include "run_folder.hpp"

namespace femxdem::cli {
namespace {

namespace fs = std::filesystem;

// The .vtu files of the steps before the checkpoint: in the output folder
// already (resumed there), or to be copied from the checkpoint's folder.
// Every one is checked before anything is written; copy = false checks only.
void earlier_vtk(const fem::BiaxialOutputLog& log, const fs::path& out, const fs::path& ckpt_dir,
                 bool copy) {
  for (const auto* series : {&log.mesh_series, &log.gauss_series}) {
    for (const auto& [eps, file] : *series) {
      const fs::path target = out / file, source = ckpt_dir / file;
      std::error_code ec;
      if (fs::is_regular_file(target, ec) && fs::equivalent(out, ckpt_dir, ec)) continue;
      if (!fs::is_regular_file(source, ec))
        throw InputError("--resume: " + source.string() +
                         " (written before the checkpoint) is missing; resume from the "
                         "checkpoint in the folder it was written in, with that folder's files");
      if (!copy) continue;
      fs::create_directories(target.parent_path(), ec);
      fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
      if (ec)
        throw OutputError("cannot copy " + source.string() + " to " + target.string() + ": " +
                          ec.message());
    }
  }
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// Whether `dir` (existing or not) lies below the existing folder `parent`.
bool inside_folder(const fs::path& dir, const fs::path& parent) {
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  const fs::path p = fs::weakly_canonical(fs::absolute(parent, ec), ec);
  if (ec) return false;
  const auto [pe, de] = std::mismatch(p.begin(), p.end(), d.begin(), d.end());
  return pe == p.end() && de != d.end();
}

// The resolved scene a run folder was written with (its scene.json).
nlohmann::json read_scene_copy(const fs::path& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("--branch: " + path.string() +
                     " is missing: a branch compares the scene with the one its checkpoint's "
                     "folder was run with");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--branch: " + path.string() + ": not JSON (" + e.what() + ")");
  }
}

// OUT/branch.json: where the branch starts and what it changed.
void write_branch_record(const fs::path& out, const std::string& checkpoint, int step,
                         const std::vector<BranchChange>& changes) {
  nlohmann::json j;
  j["parent_checkpoint"] = fs::absolute(checkpoint).lexically_normal().string();
  j["parent_step"] = step;
  j["changes"] = nlohmann::json::array();
  for (const BranchChange& c : changes)
    j["changes"].push_back({{"key", c.key}, {"parent", c.parent}, {"branch", c.branch}});
  AtomicFile f((out / "branch.json").string());
  f.stream() << j.dump(2) << '\n';
  f.commit();
}

// A resumed branch is still a branch: continuing in another folder, its
// branch.json comes along (in the checkpoint's own folder it is kept).
void copy_branch_record(const fs::path& ckpt_dir, const fs::path& out) {
  const fs::path source = ckpt_dir / "branch.json";
  std::error_code ec;
  if (!fs::is_regular_file(source, ec) || same_folder(out, ckpt_dir)) return;
  AtomicFile f((out / "branch.json").string());
  std::ifstream in(source, std::ios::binary);
  f.stream() << in.rdbuf();
  if (!in) throw OutputError("cannot read " + source.string());
  f.commit();
}

// --newton-log is written over the run (appended to on resume): it must not
// be an input of the run or one of the files a run writes, which it would
// replace or corrupt (the scene, the checkpoint, DIR/macro.csv, ...).
void check_newton_log_path(const fs::path& log, const RunOptions& o, const fs::path& out) {
  std::error_code ec;
  const std::string head = "--newton-log " + log.string() + ": ";
  const auto same_file = [&](const std::string& other) {
    return !other.empty() && fs::exists(log, ec) && fs::exists(other, ec) &&
           fs::equivalent(log, other, ec);
  };
  if (same_file(o.scene)) throw InputError(head + "is the scene file; name a new file for the log");
  if (same_file(o.resume))
    throw InputError(head + "is the checkpoint resumed from; name a new file for the log");
  if (is_run_file(out, log))
    throw InputError(head + "is one of the files the run writes in " + out.string() +
                     " (docs/reliability.md); name a file outside them for the log");
  if (!o.resume.empty()) {
    fs::path ckpt_dir = fs::path(o.resume).parent_path();
    if (ckpt_dir.empty()) ckpt_dir = ".";
    if (is_run_file(ckpt_dir, log))
      throw InputError(head + "is one of the files of the run resumed from (" + ckpt_dir.string() +
                       "); name a file outside them for the log");
  }
}

}  // namespace

int run_macro_scene(const LoadedScene& loaded, const std::string& out_dir, const RunOptions& o) {
  // Everything that can be bad input is checked before the folder is
  // touched (docs/reliability.md): the scene, the options, the checkpoint,
  // the memory the run needs, the files a resume needs.
  const MacroScene scene = parse_macro_scene(loaded);
  const auto t0 = std::chrono::steady_clock::now();
  const fem::BiaxialConfig& c = scene.config;
  const fs::path out(out_dir);
  check_output_folder(out);
  check_run_outputs(out);
  if (!o.newton_log.empty()) {
    check_output_file(o.newton_log, "--newton-log");
    check_newton_log_path(o.newton_log, o, out);
  }
  if (!o.newton_log.empty() && !o.resume.empty()) NewtonLog::check_append(o.newton_log);
  FrameWriter frames(o.frames, out_dir, scene.name);  // the options and GL, before computing
  std::optional<CheckpointFile> checkpoint;
  fs::path ckpt_dir;
  std::vector<BranchChange> branch;  // --branch: what differs from the checkpoint's scene
  if (!o.resume.empty()) {
    ckpt_dir = fs::path(o.resume).parent_path();
    if (ckpt_dir.empty()) ckpt_dir = ".";
    std::uint64_t expected = scene_fingerprint(loaded.json);
    if (o.branch) {
      if (same_folder(out, ckpt_dir))
        throw InputError("--branch: --out " + out.string() +
                         " is the checkpoint's folder; a branch goes into a new folder");
      if (inside_folder(out, ckpt_dir))
        throw InputError("--branch: --out " + out.string() + " is inside the checkpoint's folder " +
                         ckpt_dir.string() +
                         "; a branch never writes into its parent's: give a folder outside it");
      const nlohmann::json parent = read_scene_copy(ckpt_dir / "scene.json");
      branch = branch_changes(parent, loaded.json);
      expected = scene_fingerprint(parent);  // the checkpoint must be that scene's
    }
    checkpoint = read_checkpoint(o.resume, expected, scene.name);
  }
  check_macro_memory(scene);  // before the message below (MacroRun checks it again)

  std::fprintf(stderr, "femxdem: %s: %d x %d Q8 mesh, %d Gauss points, material %s\n",
               scene.name.c_str(), c.nx, c.ny, 4 * c.nx * c.ny, scene.material_type.c_str());
  dem::PreparationReport prep;
  MacroRunStart opening;
  opening.checkpoint = checkpoint ? &*checkpoint : nullptr;
  opening.preparation = &prep;
  MacroRun macro(loaded, scene, opening);
  // Under mpirun: the VEs over the ranks, rank 0 keeping a copy of each
  // committed one, so everything below reads the run as on one process.
  const std::unique_ptr<Distribution> ranks =
      distribute(macro, o.balance == "cyclic" ? Balance::Cyclic : Balance::Cost);
  fem::BiaxialRun& run = macro.run();
  fem::Material& material = macro.material();
  if (prep.capped) {
    std::fprintf(stderr,
                 "femxdem: warning: a compression of the VE preparation stopped at "
                 "ve.max_compression_steps before equilibrium\n");
  }
  MacroOutputRecorder recorder(scene.output, out_dir);  // fabric.csv, ve/ (macro_output.hpp)
  // steps.bin: every committed step as the explorer shows it (frame/step_journal.hpp)
  frame::RunRecorder steps_rec;
  frame::StepJournalWriter steps(out_dir, macro.fingerprint());
  // ve_paths.bin, ve_start.bin: any point's VE replayable (docs/replay.md)
  VePathsRecorder paths(scene.output.ve_paths, macro.dem_view(), out_dir, scene.name,
                        macro.fingerprint());
  // ve_keyframes/: the recorded points' VEs every K load steps (macro.output.keyframes_every)
  VeKeyframeRecorder keyframes(scene.output.keyframes_every, macro.dem_view(),
                               scene.output.gauss_csv, out_dir, macro.fingerprint());
  if (checkpoint) {
    earlier_vtk(run.output, out, ckpt_dir, false);
    recorder.resume(run, material, ckpt_dir.string());
    if (o.branch) paths.set_parent_fingerprint(checkpoint->fingerprint);
    paths.resume(run, ckpt_dir.string());
    keyframes.resume(ckpt_dir.string(), o.branch ? checkpoint->fingerprint : 0);
    steps_rec.seed_step_zero(
        steps.resume(ckpt_dir.string(), checkpoint->fingerprint, run.nominal_steps_done));
    if (!steps.note().empty()) std::fprintf(stderr, "femxdem: warning: %s\n", steps.note().c_str());
    if (!paths.note().empty()) std::fprintf(stderr, "femxdem: warning: %s\n", paths.note().c_str());
    frames.resume(run);
  } else if (o.checkpoint_every > 0) {
    macro.checkpoint_payload();  // fails now, not after N steps, if it cannot
  }
  frames.check(run, material);

  const RunFolder::Start start = !checkpoint                  ? RunFolder::Start::Fresh
                                 : same_folder(out, ckpt_dir) ? RunFolder::Start::ResumeHere
                                                              : RunFolder::Start::ResumeElsewhere;
  RunFolder folder(out, start, scene.name);
  if (checkpoint)
    std::fprintf(stderr, "femxdem: %s from %s at step %d (%d of %d load steps done)\n",
                 o.branch ? "branching" : "resuming", o.resume.c_str(), run.fem.step,
                 run.nominal_steps_done, run.nominal_steps_total);
  for (const BranchChange& change : branch)
    std::fprintf(stderr, "femxdem: branch: %s = %s (was %s)\n", change.key.c_str(),
                 change.branch.dump().c_str(), change.parent.dump().c_str());
  return folder.run([&] {
    if (checkpoint) {
      earlier_vtk(run.output, out, ckpt_dir, true);
      recorder.copy_earlier();
    }
    if (o.branch)
      write_branch_record(out, o.resume, run.fem.step, branch);
    else if (checkpoint)
      copy_branch_record(ckpt_dir, out);
    paths.start(run);
    // Keyframes hash the paths ve_paths.bin holds: none where it records none.
    const bool keyframing = keyframes.recording() && paths.recording();
    if (keyframes.recording() && !keyframing)
      std::fprintf(stderr,
                   "femxdem: warning: macro.output.keyframes_every: this run records no VE paths, "
                   "so it writes no keyframes\n");
    if (keyframing) keyframes.start(run);
    {
      AtomicFile scene_copy((out / "scene.json").string());
      scene_copy.stream() << loaded.json.dump(2) << '\n';
      scene_copy.commit();
    }
    NewtonLog newton_log(o.newton_log, checkpoint.has_value(), run.fem.step);
    newton_log.attach(run);
    steps_rec.attach(run);  // after the log: it calls the log's observer too
    frame::RunSnapshot snap;
    const auto record_step = [&](const fem::BiaxialRun& r, bool first) {
      steps_rec.record(r, material);
      steps_rec.fill(r, snap);
      snap.scene = scene.name;
      if (first)
        steps.start(snap, steps_rec, r.history);
      else
        steps.append(snap, r.history);
    };
    record_step(run, true);
    frames.after_step(run, material);  // step 0 (or the resumed step)
    if (!checkpoint) recorder.after_step(run, material);
    const std::string checkpoint_path = (out / "checkpoint.bin").string();
    // --stop-after-steps (testing): leave exactly as `kill -9` would, with no
    // clean-up, once that many load steps are done and checkpointed.
    auto maybe_stop = [&](const fem::BiaxialRun& r) {
      if (o.stop_after_steps > 0 && r.nominal_steps_done >= o.stop_after_steps) {
        std::fprintf(stderr, "\nfemxdem: --stop-after-steps %d: stopping abruptly\n",
                     o.stop_after_steps);
        std::fflush(stderr);
        std::_Exit(137);
      }
    };
    auto checkpoint_due = [&](const fem::BiaxialRun& r) {
      return o.checkpoint_every > 0 && r.nominal_steps_done % o.checkpoint_every == 0;
    };

    Progress progress("biaxial",
                      static_cast<double>(run.nominal_steps_done) / run.nominal_steps_total);
    auto after_step = [&](const fem::BiaxialRun& r) {
      const fem::MacroRecord& last = r.history.back();
      char detail[160];
      std::snprintf(detail, sizeof detail, "step %d eps11=%.3f%% q/s3=%.3f it=%d %s %.1fs/step",
                    last.step, 100 * last.eps11, last.q_over_sigma3, last.newton_iterations,
                    last.op.c_str(), last.wall_s);
      progress.update(static_cast<double>(r.nominal_steps_done) / r.nominal_steps_total, detail);
      frames.after_step(r, material);
      recorder.after_step(r, material);
      // Before the step's checkpoint: a resume finds its record and keyframe.
      const std::vector<std::vector<VePath>> step_paths = paths.after_step(r);
      if (keyframing) keyframes.after_step(r, step_paths);
      record_step(r, false);
      if (!checkpoint_due(r)) maybe_stop(r);
    };
    fem::BiaxialRunOptions run_options;
    run_options.gauss_csv_points = scene.output.gauss_csv;  // macro.output.gauss_points
    if (o.checkpoint_every > 0) {
      run_options.checkpoint_every = o.checkpoint_every;
      run_options.checkpoint = [&](const fem::BiaxialRun& r) {
        recorder.flush();
        macro.write_checkpoint(checkpoint_path);
        maybe_stop(r);
      };
    }
    try {
      fem::biaxial_run(run, material, out_dir, after_step, run_options);
    } catch (...) {
      recorder.flush();  // like macro.csv: the steps committed before the failure (into failed/)
      try {
        paths.after_failure(run);  // the sub-steps of macro.csv's last rows
      } catch (const std::exception& e) {
        std::fprintf(stderr, "femxdem: warning: %s\n",
                     e.what());  // the first error is the one to report
      }
      throw;
    }
    recorder.finish();
    progress.finish();
    frames.finish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("femxdem: %s done in %.1f s (%d steps)\n", scene.name.c_str(), wall, run.fem.step);
    if (const DemRunView* dem = macro.dem_view()) {
      const DemMaterialStats st = dem->stats();
      std::printf("femxdem: %lld VE calls, %lld DEM steps, %lld capped relaxations\n",
                  static_cast<long long>(st.ve_calls), static_cast<long long>(st.dem_steps),
                  static_cast<long long>(st.capped_calls));
    }
    if (ranks) std::fprintf(stderr, "femxdem: %s\n", ranks->summary().c_str());
    // A flagged step is no solution: the run says so where it ends, not only
    // in macro.csv's converged column (newton.accept_unconverged is opt-in).
    const auto flagged = std::count_if(run.history.begin() + 1, run.history.end(),
                                       [](const fem::MacroRecord& h) { return !h.converged; });
    if (flagged > 0)
      std::fprintf(stderr,
                   "femxdem: warning: %lld of %d steps were accepted unconverged "
                   "(macro.newton.accept_unconverged; converged = 0 in macro.csv): they are not "
                   "solutions of the model\n",
                   static_cast<long long>(flagged), run.fem.step);
    std::printf("output: %s\n", (out / "macro.csv").string().c_str());
    if (o.checkpoint_every > 0) std::printf("checkpoint: %s\n", checkpoint_path.c_str());
    return 0;
  });
}

}  // namespace femxdem::cli
