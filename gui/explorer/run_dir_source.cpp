#include "run_dir_source.hpp"

#include <chrono>
#include <filesystem>
#include <thread>

#include "femxdem/error.hpp"
#include "femxdem/frame/step_journal.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/ve_paths.hpp"
#include "femxdem/scene/registry.hpp"

namespace femxdem::explorer {

namespace fs = std::filesystem;

RunDirSource::RunDirSource(std::string dir) : dir_(std::move(dir)) {
  const fs::path copy = fs::path(dir_) / "scene.json";
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) throw InputError("--open " + dir_ + ": not a folder");
  if (!fs::exists(copy, ec))
    throw InputError("--open " + dir_ + ": " + copy.string() +
                     " is missing: not a run folder written by femxdem run");
  if (!fs::exists(fs::path(dir_) / frame::kStepsFile, ec))
    throw InputError("--open " + dir_ + ": " + (fs::path(dir_) / frame::kStepsFile).string() +
                     " is missing: a run of an earlier femxdem, or not a macro run "
                     "(docs/explorer.md, \"Opening a run folder\")");
  loaded_ = load_scene(copy.string());
  scene_ = parse_macro_scene(loaded_);
  fingerprint_ = scene_fingerprint(loaded_.json);
  name_ = fs::path(dir_).filename().string();
  if (name_.empty()) name_ = fs::path(dir_).parent_path().filename().string();
  // A finished (or killed) run's journal is read now, before any window: a
  // damaged or forged one is a message and exit 2 (open_for_shell). A run
  // still writing may have no committed step yet; reset() says so in the GUI.
  try {
    live_ = frame::read_step_journal(dir_, fingerprint_);  // reset() reads it again
  } catch (const InputError&) {
    if (!fs::exists(fs::path(dir_) / "INCOMPLETE", ec)) throw;
  }
}

void RunDirSource::reset() {
  live_ = frame::read_step_journal(dir_, fingerprint_);
  message_.clear();
  replay_.reset();
  std::error_code ec;
  if (fs::exists(fs::path(dir_) / kVePathsFile, ec)) {
    try {
      replay_ = std::make_unique<VeReplay>(scene_, fingerprint_, dir_);
    } catch (const InputError& e) {
      message_ = std::string("VEs cannot be replayed: ") + e.what();
    }
  } else if (live_.has_ves()) {
    message_ = "no ve_paths.bin in " + dir_ + ": VEs cannot be shown";
  }
  ves_.clear();
  if (selected_ >= 0) replay(selected_);
}

bool RunDirSource::step() {
  const std::size_t before = live_.history.size();
  std::error_code ec;
  // Looked at before the journal is read: a run removes it after its last step.
  const bool writing = fs::exists(fs::path(dir_) / "INCOMPLETE", ec);
  frame::RunSnapshot now = frame::read_step_journal(dir_, fingerprint_);
  waiting_ = false;
  if (now.history.size() <= before) {
    if (writing && !now.finished) {
      // Play follows the run: the next step is asked for after this pause
      // (a poll, not a spin), and the message says what it waits for.
      waiting_ = true;
      message_ = "waiting for " + dir_ + ": load step " + std::to_string(before - 1) + " of " +
                 std::to_string(live_.steps_total) +
                 " so far (the run is writing; if it was killed, nothing more comes)";
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    } else {
      message_ = "nothing new in " + dir_ + (now.finished ? " (the run is finished)" : "");
    }
    return false;
  }
  live_ = std::move(now);
  message_.clear();
  if (replay_) {  // the replay log grows with the run too
    try {
      replay_ = std::make_unique<VeReplay>(scene_, fingerprint_, dir_);
    } catch (const InputError& e) {
      message_ = std::string("VEs cannot be replayed: ") + e.what();
      replay_.reset();
    }
  }
  const auto points = ves_;
  ves_.clear();
  for (const auto& [gp, unused] : points) replay(gp);
  return true;
}

void RunDirSource::replay(std::int32_t gp) {
  if (!replay_ || gp < 0 || gp >= gauss_count() || ves_.count(gp)) return;
  auto& at = ves_[gp];
  try {
    replay_->replay(
        gp, replay_->last_step(),
        [&](int step, const dem::VeState& ve) { at[step] = std::make_shared<dem::VeState>(ve); },
        {}, &stop_);
  } catch (const RunStopped&) {
    ves_.erase(gp);
  } catch (const InputError& e) {
    message_ = e.what();
  }
}

void RunDirSource::replay(std::int32_t gp, int step, const std::function<void()>& progress) {
  (void)progress;  // a whole point at once, as select() does
  replay_state_ = {};
  if (!replay_) {
    replay_state_ = {gp, step, 0, 0,
                     message_.empty() ? "the folder has no VE paths (ve_paths.bin)" : message_};
    return;
  }
  replay(gp);
  if (!ves_.count(gp)) replay_state_ = {gp, step, 0, 0, message_.empty() ? "stopped" : message_};
}

void RunDirSource::select(std::int32_t gp) {
  selected_ = gp;
  replay(gp);
}

void RunDirSource::snapshot(SimSnapshot& out) const {
  out = live_;
  if (out.scene.empty()) out.scene = name_;
  out.message = message_;
  out.selected_gp = selected_;
  out.replay = replay_state_;
  // Each history entry's VEs: those replayed at its committed step.
  if (live_.has_ves()) {
    out.ve_history.assign(live_.history.size(), nullptr);
    for (std::size_t k = 0; k < live_.history.size(); ++k) {
      auto set = std::make_shared<frame::VeSet>(live_.gauss_points.size());
      for (const auto& [gp, by_step] : ves_) {
        const auto it = by_step.find(live_.history[k]->step);
        if (it != by_step.end()) (*set)[static_cast<std::size_t>(gp)] = it->second;
      }
      out.ve_history[k] = std::move(set);
    }
    out.ve = out.ve_history.back();
  }
  if (!live_.history.empty()) {
    out.step_ms = 1000 * live_.history.back()->solver.wall_s;
    out.iterations = live_.history.back()->solver.iterations;
  }
}

}  // namespace femxdem::explorer
