#include "run_dir_source.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "femxdem/error.hpp"
#include "femxdem/frame/step_journal.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/ve_paths.hpp"
#include "femxdem/scene/fingerprint.hpp"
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
  const std::lock_guard<std::mutex> lock(replay_mutex_);
  replays_.clear();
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
  // The VEs replayed so far stay right: the journal only grew.
  return true;
}

void RunDirSource::replay(std::int32_t gp, int step, const std::function<void()>& progress) {
  replay_points({gp}, step, progress);
}

void RunDirSource::replay_points(const std::vector<std::int32_t>& gps, int step,
                                 const std::function<void()>& progress) {
  if (step < 0 || step >= static_cast<int>(live_.history.size())) return;
  const int committed = static_cast<int>(live_.history[static_cast<std::size_t>(step)]->step);
  std::vector<std::int32_t> todo;
  for (std::int32_t gp : gps) {
    if (gp < 0 || gp >= gauss_count()) continue;
    const auto it = ves_.find(gp);
    if (it != ves_.end() && it->second.count(committed)) continue;  // in the snapshots already
    if (std::find(todo.begin(), todo.end(), gp) == todo.end()) todo.push_back(gp);
  }
  if (todo.empty()) return;
  {
    const std::lock_guard<std::mutex> lock(replay_mutex_);
    std::erase_if(replays_, [&](const frame::ReplayProgress& r) {
      return std::find(todo.begin(), todo.end(), r.gp) != todo.end();
    });
    for (std::int32_t gp : todo) {
      frame::ReplayProgress r{gp, committed, 0, 0, ""};
      if (!replay_)
        r.error = message_.empty() ? "the folder has no VE paths (ve_paths.bin)" : message_;
      replays_.push_back(r);
    }
  }
  if (!replay_) return;
  cancel_.store(stop_.load());
  // The history's committed steps: the VEs worth keeping on the way.
  std::vector<int> kept;
  for (const auto& h : live_.history) kept.push_back(static_cast<int>(h->step));
  using Ves = std::map<int, std::shared_ptr<const dem::VeState>>;
  std::vector<Ves> got(todo.size());
  std::atomic<int> running{static_cast<int>(todo.size())};
  const auto work = [&](std::size_t i) {
    const std::int32_t gp = todo[i];
    const auto set = [&](const std::function<void(frame::ReplayProgress&)>& f) {
      const std::lock_guard<std::mutex> lock(replay_mutex_);
      for (auto& r : replays_)
        if (r.gp == gp) f(r);
    };
    try {
      // From the latest VE of the point already replayed at or before the step, if any.
      VeReplay::Known known;
      const auto it = ves_.find(gp);
      if (it != ves_.end()) {
        const auto at = it->second.upper_bound(committed);
        if (at != it->second.begin()) known = {std::prev(at)->first, std::prev(at)->second.get()};
      }
      VeReplay::From from;
      replay_->replay_from(
          gp, committed, known,
          [&](int s, const dem::VeState& ve) {
            if (std::binary_search(kept.begin(), kept.end(), s))
              got[i][s] = std::make_shared<const dem::VeState>(ve);
          },
          [&](int done, int total) {
            set([&](frame::ReplayProgress& r) { r.done = done, r.total = total; });
          },
          &cancel_, &from);
      const std::lock_guard<std::mutex> lock(replay_mutex_);
      std::erase_if(replays_, [&](const frame::ReplayProgress& r) { return r.gp == gp; });
    } catch (const RunStopped&) {
      set([&](frame::ReplayProgress& r) { r.error = stop_.load() ? "stopped" : "cancelled"; });
    } catch (const std::exception& e) {
      set([&](frame::ReplayProgress& r) { r.error = e.what(); });
    }
    --running;
  };
  // One thread per point (two at most: the selected and the compared one);
  // this thread publishes their progress a few times a second.
#ifdef __EMSCRIPTEN__
  // The browser build has no threads: one after the other, in this call
  // (no second thread to call progress while it runs).
  (void)progress;
  for (std::size_t i = 0; i < todo.size(); ++i) work(i);
#else
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < todo.size(); ++i) threads.emplace_back(work, i);
  while (running.load() > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (progress && running.load() > 0) progress();
  }
  for (auto& t : threads) t.join();
#endif
  for (std::size_t i = 0; i < todo.size(); ++i)
    for (auto& [s, ve] : got[i]) ves_[todo[i]][s] = std::move(ve);
}

void RunDirSource::snapshot(SimSnapshot& out) const {
  out = live_;
  if (out.scene.empty()) out.scene = name_;
  out.message = message_;
  out.selected_gp = selected_;
  {
    const std::lock_guard<std::mutex> lock(replay_mutex_);
    out.replays = replays_;
  }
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
