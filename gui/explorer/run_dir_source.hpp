#pragma once
// The explorer on a run folder written by `femxdem run` (finished, stopped,
// failed or still being written): `femxdem-explorer --open DIR`. Nothing is
// recomputed: every committed step comes from DIR/steps.bin
// (frame/step_journal.hpp) — the timeline, fields, plots and the solver's
// view of each step — and the VE of a point the VE panel shows is rebuilt by
// replaying that point alone from DIR/ve_paths.bin (run/ve_replay.hpp) to
// the step shown, from the nearest of: its keyframe (DIR/ve_keyframes/), a
// VE of it already replayed at an earlier step, step 0. The selected and
// the compared point are replayed at once, one thread each; Cancel stops
// both.
//
// Step / Play read the folder again and show the steps a running run has
// added since (false, "nothing new", when there are none); Reset re-reads it
// from the start. The run's scene is DIR/scene.json.
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "femxdem/run/ve_replay.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "sim_source.hpp"

namespace femxdem::explorer {

class RunDirSource final : public SimulationSource {
 public:
  // Reads DIR/scene.json and checks DIR/steps.bin is there (InputError
  // naming the file otherwise); the journal itself is read by start().
  explicit RunDirSource(std::string dir);
  std::string name() const override { return name_; }
  void start() override { reset(); }
  void reset() override;
  // Nothing new in a folder a run is still writing (INCOMPLETE, not all
  // its load steps yet): false, after a short wait, with waiting() true.
  bool step() override;
  bool waiting() const override { return waiting_; }
  void select(std::int32_t gp) override { selected_ = gp; }
  // The panels ask for a VE a step lacks: the point is replayed to that
  // step (or the snapshot says why it cannot be), its progress in the
  // snapshots' `replays`, published through `progress` as it goes.
  void replay(std::int32_t gp, int step, const std::function<void()>& progress) override;
  void replay_points(const std::vector<std::int32_t>& gps, int step,
                     const std::function<void()>& progress) override;
  void cancel_replay() override { cancel_.store(true); }
  void snapshot(SimSnapshot& out) const override;
  void request_stop() override {
    stop_.store(true);
    cancel_.store(true);
  }

  int gauss_count() const { return static_cast<int>(live_.gauss_points.size()); }

 private:
  std::string dir_, name_;
  LoadedScene loaded_;
  MacroScene scene_;
  std::uint64_t fingerprint_ = 0;
  std::unique_ptr<VeReplay> replay_;  // null: no ve_paths.bin (message_ says why)
  SimSnapshot live_;                  // as read from steps.bin
  // Replayed VEs: point → (committed step → VE).
  std::map<std::int32_t, std::map<int, std::shared_ptr<const dem::VeState>>> ves_;
  std::int32_t selected_ = -1;
  std::string message_;
  // The replays running (their progress) or failed (why), one per point;
  // written by the replay threads, read by snapshot(): under replay_mutex_.
  std::vector<frame::ReplayProgress> replays_;
  mutable std::mutex replay_mutex_;
  std::atomic<bool> stop_{false}, cancel_{false};
  bool waiting_ = false;
};

}  // namespace femxdem::explorer
