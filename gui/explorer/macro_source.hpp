#pragma once
// The explorer's simulation source: a macro scene ("kind": "fem-biaxial")
// stepped one nominal load step at a time with fem::biaxial_advance. Runs on
// the simulation thread (sim_thread.hpp); snapshots carry the current mesh,
// the Gauss-point fields, the per-point history recorded at each step and
// the committed VEs (shared, immutable) of the points selected so far: only
// those are watched (frame::RunRecorder), so a step copies a few VEs, not
// all of them; a point clicked again shows at once. Every committed VE path
// of every point is kept in memory (run/ve_paths_output.hpp: a few KB per
// load step for femxdem-tiny, tens of KB for cgm2's 200 points), so the VE
// of a point at a past step it was not watched at is rebuilt on request,
// bit for bit, by replaying that point alone (run/ve_replay.hpp).
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/run/ve_paths.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "kept_states.hpp"
#include "sim_source.hpp"

namespace femxdem::explorer {

class MacroSource final : public SimulationSource {
 public:
  // Parses the scene (cheap; throws InputError on a bad or non-macro scene).
  // The material is made by start() / reset(), on the simulation thread.
  explicit MacroSource(const LoadedScene& scene);
  static std::unique_ptr<MacroSource> from_name(const std::string& name_or_path);

  std::string name() const override { return scene_.name; }
  void start() override { reset(); }
  void reset() override;
  void set_preset(const std::string& name) override;  // checked now, used by the next reset()
  bool step() override;
  // Selects gp and watches it (its VE is copied now if the run is between
  // steps, which it is when the driver applies requests). Points selected
  // before start() are watched from step 0; an earlier selection stays watched.
  void select(std::int32_t gp) override;
  void snapshot(SimSnapshot& out) const override;
  // Replays gp to committed nominal step `step` (≤ the run's) from the
  // paths kept in memory, unless that VE is already in the snapshots; the
  // last kReplayedKept replayed VEs stay there. A stop request (the window
  // closing) ends it between two VE calls. A replay that cannot be done
  // says why in RunSnapshot::replay.error; the run itself is not affected.
  void replay(std::int32_t gp, int step, const std::function<void()>& progress) override;
  static constexpr std::size_t kReplayedKept = 32;
  // Goes back to committed nominal step `step` — the kept state at or before
  // it (kept_states.hpp), then the steps in between recomputed with the
  // run's own settings — and goes on from there with `set` applied: a new
  // branch, whose settings a later Reset keeps. The run left behind is an
  // overlay on the global plot (the last kMaxOverlays). InputError, before
  // anything changes, for a step out of range or a refused setting.
  void branch(int step, const std::vector<std::string>& set) override;
  static constexpr std::size_t kMaxOverlays = 6;
  // The states "continue from this step" goes back to (tests, memory).
  const KeptStates& kept_states() const { return kept_; }
  void set_kept_budget(std::uint64_t bytes) { kept_.set_budget(bytes); }

  // Thread-safe: the step in progress gives up at its next VE call (the
  // window closes within a VE call, not a load step).
  void request_stop() override {
    stop_->store(true);
    cancel_.store(true);
  }
  void cancel_replay() override { cancel_.store(true); }

  const fem::BiaxialRun* run() const { return macro_ ? &macro_->run() : nullptr; }
  const fem::Material* material() const { return macro_ ? &macro_->material() : nullptr; }
  const MacroRun* macro_run() const { return macro_.get(); }
  int gauss_count() const { return 4 * scene_.config.nx * scene_.config.ny; }

 private:
  // The paths the material committed since the last call, as nominal step
  // n's record: after every step (`always`), after a failed one only if it
  // committed sub-steps, as VePathsRecorder writes the file.
  void drain_paths(int nominal_step, bool always);
  // Keeps the run's state now, if the kept states want this step.
  void keep_state();
  // Opens the run from a checkpoint payload of this scene with `scene`,
  // `parsed` (the same VEs, prepared once) as the current run.
  void reopen(const std::string& payload, int step, const LoadedScene& scene, MacroScene parsed);
  LoadedScene loaded_;   // the scene as loaded, before any preset of the selector
  std::string preset_;   // the selector's preset, "" = none
  LoadedScene current_;  // loaded_ with the preset of the current run
  // The scene with preset_, until the next reset().
  std::optional<std::pair<LoadedScene, MacroScene>> pending_;
  MacroScene scene_;
  std::shared_ptr<std::atomic<bool>> stop_ = std::make_shared<std::atomic<bool>>(false);
  std::atomic<bool> cancel_{false};  // the replay in progress gives up (Cancel, or closing)
  std::unique_ptr<MacroRun> macro_;
  frame::RunRecorder recorder_;
  std::int32_t selected_ = -1;
  std::vector<std::int32_t> watched_;  // every point selected so far, watched again after a reset
  VePathsLog paths_;                   // every committed path of this run (reset() starts it again)
  std::string paths_error_;            // why paths_ stopped growing (a record refused), if it did
  std::vector<frame::ReplayedVe> replayed_;  // oldest first
  KeptStates kept_;                          // for branch()
  std::vector<frame::PlotSeries> overlays_;  // the runs branched from, oldest first
  int branches_ = 0;                         // since the last Reset
  std::string branch_note_;                  // what the current branch changed
  frame::ReplayProgress replay_;             // the replay running, or the last one's error
  double last_ms_ = 0;
  int last_iterations_ = 0;
  std::string message_;
  bool failed_ = false;
};

// For the explorer's shells (desktop, browser): the scene opened and the
// pre-selected point checked before any window, so a bad scene is a plain
// message; on failure it says why on stderr and returns null.
std::unique_ptr<MacroSource> open_for_shell(const std::string& scene, int select,
                                            const char* select_option);

}  // namespace femxdem::explorer
