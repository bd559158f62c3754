#include "macro_source.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "femxdem/coupling/dem_run_view.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/ve_paths_output.hpp"
#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/branch.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/reader.hpp"

namespace femxdem::explorer {

MacroSource::MacroSource(const LoadedScene& scene)
    : loaded_(scene), current_(scene), scene_(parse_macro_scene(scene)) {}

void MacroSource::set_preset(const std::string& name) {
  LoadedScene s = loaded_;
  if (!name.empty()) apply_preset(s.json, name);
  MacroScene parsed = parse_macro_scene(s);  // a bad combination is refused here, not at reset
  preset_ = name;
  pending_.emplace(std::move(s), std::move(parsed));
  message_ =
      "preset " + (name.empty() ? std::string("(scene's own)") : name) + ": applies on Reset";
}

std::unique_ptr<MacroSource> MacroSource::from_name(const std::string& name_or_path) {
  const LoadedScene loaded = load_scene(name_or_path);
  const SceneKind kind = scene_kind(loaded.json, loaded.where);
  if (kind != SceneKind::FemBiaxial)
    throw InputError(loaded.where +
                     ": the explorer shows macro scenes (\"kind\": \"fem-biaxial\"), "
                     "this one is \"" +
                     scene_kind_name(kind) + "\"");
  return std::make_unique<MacroSource>(loaded);
}

void MacroSource::reset() {
  if (pending_) {
    current_ = std::move(pending_->first);
    scene_ = std::move(pending_->second);
    pending_.reset();
  }
  // A preset may change the mesh: points beyond it are no longer watched.
  std::erase_if(watched_, [&](std::int32_t gp) { return gp >= gauss_count(); });
  recorder_ = frame::RunRecorder();
  recorder_.watch(watched_);
  macro_.reset();
  MacroRunStart start;
  start.stop = stop_;
  macro_ = std::make_unique<MacroRun>(current_, scene_, start);
  recorder_.attach(macro_->run());  // the Newton attempts, for the solver view
  recorder_.record(macro_->run(), macro_->material());
  paths_ = VePathsLog();
  paths_error_.clear();
  replayed_.clear();
  replay_ = frame::ReplayProgress();
  if (DemRunView* dem = macro_->dem_view()) {
    // From step 0 on, drained after each step (drain_paths): any point can be replayed.
    dem->committed_paths().record(true);
    paths_ = ve_paths_log(
        ve_paths_header(*dem, macro_->name(), static_cast<std::size_t>(gauss_count())));
  }
  last_ms_ = 0;
  last_iterations_ = 0;
  message_.clear();
  failed_ = false;
  kept_.clear();
  overlays_.clear();
  branches_ = 0;
  branch_note_.clear();
  keep_state();
}

void MacroSource::keep_state() {
  if (!macro_ || failed_) return;
  const int n = macro_->run().nominal_steps_done;
  if (!kept_.wants(n)) return;
  kept_.keep(n, macro_->checkpoint_payload(), recorder_);
}

void MacroSource::reopen(const std::string& payload, int step, const LoadedScene& scene,
                         MacroScene parsed) {
  // The VE every point started from, prepared once for the run (not again).
  std::optional<dem::VeState> prepared;
  if (const DemRunView* dem = macro_->dem_view()) prepared = dem->prepared();
  CheckpointFile file;
  file.path = "(kept in memory at step " + std::to_string(step) + ")";
  file.payload = payload;
  file.scene_name = parsed.name;
  file.step = step;
  MacroRunStart start;
  start.checkpoint = &file;
  start.stop = stop_;
  start.prepared = prepared ? &*prepared : nullptr;
  auto next = std::make_unique<MacroRun>(scene, std::move(parsed), start);
  macro_ = std::move(next);
  current_ = scene;
  scene_ = macro_->scene();
  recorder_.attach(macro_->run());
  recorder_.rebase_ve_calls(macro_->material());
  if (DemRunView* dem = macro_->dem_view()) dem->committed_paths().record(true);
  if (paths_.nominal_steps >= step) {  // else it stopped growing earlier (paths_error_ says why)
    truncate_ve_paths(paths_, step);
    paths_error_.clear();
  }
  failed_ = false;
}

void MacroSource::branch(int step, const std::vector<std::string>& set) {
  if (!macro_) throw InputError("the run is not set up yet");
  const int live = macro_->run().nominal_steps_done;
  if (step < 0 || step > live)
    throw InputError("step " + std::to_string(step) + " is not computed (the run is at step " +
                     std::to_string(live) + ")");
  // Everything is checked before the run changes: the settings, and a
  // state to go back to. A failed step may have committed sub-steps of
  // its nominal step, so only a run that did not fail is its own state.
  LoadedScene next = current_;
  for (const std::string& a : set) apply_override(next.json, a);
  const std::vector<BranchChange> changes = branch_changes(current_.json, next.json);
  MacroScene parsed = parse_macro_scene(next);
  const bool from_live = step == live && !failed_;
  const KeptState* kept = from_live ? nullptr : kept_.at_or_before(step);
  if (!from_live && !kept)
    throw InputError("no state is kept at or before step " + std::to_string(step));

  overlays_.push_back(frame::global_overlay(
      macro_->run().history, branches_ == 0 ? "first run" : "branch " + std::to_string(branches_),
      branches_));
  if (overlays_.size() > kMaxOverlays) overlays_.erase(overlays_.begin());
  std::string payload;
  if (from_live) {
    payload = macro_->checkpoint_payload();
  } else {
    // Back to the kept state, then on to `step` with the run's own
    // settings: deterministic, so the state the run had there.
    const frame::RunRecorder recorder = kept->recorder;
    const int from = kept->step;
    reopen(kept->payload, from, current_, scene_);
    recorder_ = recorder;  // reopen attached it to the run already
    recorder_.rebase_ve_calls(macro_->material());
    while (macro_->run().nominal_steps_done < step) {
      macro_->advance();
      drain_paths(macro_->run().nominal_steps_done, true);
      recorder_.record(macro_->run(), macro_->material());
    }
    payload = macro_->checkpoint_payload();
  }
  reopen(payload, step, next, std::move(parsed));
  // The kept recorder watches the points selected before it was kept; the
  // ones selected since would have no VE until the next step (a paused
  // branch showed "shown after the current step" for ever): watched now.
  for (std::int32_t gp : watched_) recorder_.watch(gp, macro_->run(), macro_->material());
  kept_.drop_after(step);  // the future of the run left behind
  std::erase_if(replayed_, [&](const frame::ReplayedVe& r) { return r.step > step; });
  replay_ = frame::ReplayProgress();
  ++branches_;
  branch_note_ = "branch " + std::to_string(branches_) + " from step " + std::to_string(step);
  if (changes.empty()) branch_note_ += " (settings unchanged)";
  for (std::size_t k = 0; k < changes.size(); ++k)
    branch_note_ += (k == 0 ? ": " : ", ") + changes[k].key + " = " + changes[k].branch.dump() +
                    " (was " + changes[k].parent.dump() + ")";
  message_.clear();  // the branch note shows instead (snapshot)
  last_ms_ = 0;
  last_iterations_ = 0;
}

void MacroSource::select(std::int32_t gp) {
  selected_ = gp;
  if (gp < 0 || gp >= gauss_count()) return;
  if (std::find(watched_.begin(), watched_.end(), gp) == watched_.end()) watched_.push_back(gp);
  if (macro_)
    recorder_.watch(gp, macro_->run(), macro_->material());  // else reset() watches it from step 0
}

bool MacroSource::step() {
  if (!macro_ || failed_ || macro_->finished() || macro_->stop_requested()) return false;
  const fem::BiaxialRun& run = macro_->run();
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t rows = run.history.size();
  try {
    macro_->advance();
  } catch (const SimulationError& e) {
    failed_ = true;
    message_ = std::string("step failed: ") + e.what();
    drain_paths(run.nominal_steps_done + 1, false);  // as the file keeps them (docs/replay.md)
    return true;  // the state changed (it says so); nothing more to do
  } catch (const RunStopped&) {
    message_ = "stopped";  // closing: the run is left mid-step, never shown again
    return false;
  }
  drain_paths(run.nominal_steps_done, true);
  recorder_.record(run, macro_->material());
  keep_state();
  last_iterations_ = 0;
  for (std::size_t k = rows; k < run.history.size(); ++k)
    last_iterations_ += run.history[k].newton_iterations;
  last_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

void MacroSource::drain_paths(int nominal_step, bool always) {
  DemRunView* dem = macro_->dem_view();
  if (!dem) return;
  std::vector<std::vector<VePath>> paths = dem->committed_paths().take();
  if (!paths_error_.empty() || (paths.empty() && !always)) return;
  try {
    append_ve_paths_step(paths_, macro_->run(), nominal_step, paths);
  } catch (const std::exception& e) {
    // Later records would not continue it: replays stop at the last good step.
    paths_error_ = std::string("VE paths not kept from step ") + std::to_string(nominal_step) +
                   " on: " + e.what();
  }
}

void MacroSource::replay(std::int32_t gp, int step, const std::function<void()>& progress) {
  if (!macro_ || !macro_->dem_view() || gp < 0 || gp >= gauss_count() || step < 0) return;
  for (const frame::ReplayedVe& r : replayed_)
    if (r.gp == gp && r.step == step) return;  // in the snapshots already
  replay_ = frame::ReplayProgress();
  replay_.gp = gp;
  replay_.step = step;
  // The committed (sub-)step macro.csv numbers the end of nominal step `step` with.
  int committed = 0;
  bool reached = step == 0;
  for (const VePathsSubstep& s : paths_.substeps) {
    if (s.nominal > step) break;
    committed = s.step;
    reached = reached || s.nominal == step;
    ++replay_.total;  // so that the first progress says "0/n"
  }
  try {
    if (step > macro_->run().nominal_steps_done)
      throw InputError("step " + std::to_string(step) + " is not computed yet");
    if (!reached) {
      throw InputError(paths_error_.empty() ? "no VE paths kept for step " + std::to_string(step)
                                            : paths_error_);
    }
    const VeReplay replayer(macro_->scene(), paths_, macro_->dem_view()->prepared());
    cancel_.store(stop_->load());  // a Cancel before this replay began was for another
    using clock = std::chrono::steady_clock;
    auto shown = clock::now();
    if (progress) progress();  // "0/n": the replay has started
    dem::VeState ve = replayer.replay(
        gp, committed,
        [&](int done, int total) {
          replay_.done = done;
          replay_.total = total;
          // A snapshot is a copy of the whole view state: a few a second suffice.
          if (progress && clock::now() - shown >= std::chrono::milliseconds(100)) {
            progress();
            shown = clock::now();
          }
        },
        &cancel_);
    replayed_.push_back({step, gp, std::make_shared<const dem::VeState>(std::move(ve))});
    if (replayed_.size() > kReplayedKept) replayed_.erase(replayed_.begin());
    replay_ = frame::ReplayProgress();
  } catch (const RunStopped&) {
    if (!stop_->load()) {  // cancelled: the panel says so and offers to replay again
      replay_.error = "cancelled";
      return;
    }
    replay_ = frame::ReplayProgress();
    message_ = "stopped";  // closing
  } catch (const std::exception& e) {
    replay_.error = e.what();
  }
}

void MacroSource::snapshot(SimSnapshot& out) const {
  out.scene = scene_.name;
  if (!macro_) {
    out.message = "preparing " + scene_.name + "...";
    return;
  }
  recorder_.fill(macro_->run(), out);
  out.finished = out.finished || failed_;
  out.message = message_.empty() ? branch_note_ : message_;
  out.selected_gp = selected_;
  out.step_ms = last_ms_;
  out.iterations = last_iterations_;
  out.replayed = replayed_;
  out.replay = replay_;
  out.overlays = overlays_;
  out.live = true;
}

std::unique_ptr<MacroSource> open_for_shell(const std::string& scene, int select,
                                            const char* select_option) {
  std::unique_ptr<MacroSource> source;
  try {
    source = MacroSource::from_name(scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "femxdem-explorer: %s\n", e.what());
    return nullptr;
  }
  if (select >= source->gauss_count()) {
    std::fprintf(stderr, "femxdem-explorer: %s: the scene has %d elements\n", select_option,
                 source->gauss_count() / 4);
    return nullptr;
  }
  source->select(select);  // watched from step 0: its VE is there in the first snapshot
  return source;
}

}  // namespace femxdem::explorer
