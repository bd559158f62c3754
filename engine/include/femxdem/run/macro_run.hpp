#pragma once
// One macro run — the object every front end drives (the CLI's `run` and
// `render`, the explorer, the benchmarks, the trade study): the scene as
// loaded and as parsed, the material (for a DEM scene the VE at every Gauss
// point, prepared once), the biaxial run, and a stop flag.
//
// Opening a run is the sequence each front end used to write out: parse the
// scene, check the memory it needs, make the material, fem::biaxial_start,
// and — resuming — restore a checkpoint read for this scene. Stepping is
// fem::biaxial_advance / fem::biaxial_run on run() and material().
//
// Stopping: request_stop() may be called from any thread (the explorer's
// GUI thread when its window closes). The material checks the flag between
// VE calls, so a paper-scene step gives up within one VE call, throwing
// RunStopped out of the step. The run is then stopped for good — the step
// it gave up may have committed some of its sub-steps — and is discarded or
// reopened from a checkpoint; run() and material() stay readable.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/material.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"

namespace femxdem {

class DemMaterial;
class DemRunView;
struct CheckpointFile;

struct MacroRunStart {
  // Restore this checkpoint (read_checkpoint'd against this scene's
  // fingerprint and name) into the new run.
  const CheckpointFile* checkpoint = nullptr;
  // Filled with how the VE preparation went (DEM scenes; not on restore).
  dem::PreparationReport* preparation = nullptr;
  // The VE every Gauss point starts from, prepared before (a benchmark that
  // opens several runs of one scene); null = prepare it (DEM scenes).
  const dem::VeState* prepared = nullptr;
  // A stop flag shared with the caller (e.g. a front end that reopens runs:
  // one flag stops whichever run is current); null = the run's own.
  std::shared_ptr<std::atomic<bool>> stop;
};

class MacroRun {
 public:
  // InputError for a bad or non-macro scene, a checkpoint of another run, or
  // a run that would not fit in memory (run/memory_budget.hpp) — all before
  // anything large is allocated.
  explicit MacroRun(const LoadedScene& loaded, const MacroRunStart& start = {});
  // The same with the scene already parsed (a front end that checks options
  // against it first).
  MacroRun(const LoadedScene& loaded, MacroScene parsed, const MacroRunStart& start = {});
  MacroRun(const MacroRun&) = delete;
  MacroRun& operator=(const MacroRun&) = delete;

  const MacroScene& scene() const { return scene_; }
  const std::string& name() const { return scene_.name; }
  // The scene as loaded (its resolved JSON, presets and --set applied:
  // another process opening the same run, MPI ranks) and its fingerprint
  // (scene/fingerprint.hpp: checkpoints and journals of this run carry it).
  const LoadedScene& loaded() const { return loaded_; }
  std::uint64_t fingerprint() const { return fingerprint_; }

  fem::BiaxialRun& run() { return run_; }
  const fem::BiaxialRun& run() const { return run_; }
  fem::Material& material() { return *material_; }
  const fem::Material& material() const { return *material_; }
  // What a front end reads of the DEM material (its counters, the prepared
  // VE, the committed VEs, the paths queue: coupling/dem_run_view.hpp), or
  // null for a closed-form material.
  DemRunView* dem_view();
  const DemRunView* dem_view() const;
  // The whole DEM material (or null): for the code that spreads it over
  // processes (headless/parallel) and the benchmarks of the material itself
  // (bench floor); a front end uses dem_view().
  DemMaterial* dem_material() { return dem_; }
  const DemMaterial* dem_material() const { return dem_; }

  bool finished() const { return fem::biaxial_finished(run_); }
  // One nominal load step (fem::biaxial_advance). SimulationError if it
  // cannot converge; RunStopped if a stop was requested.
  void advance();

  // The checkpoint of the current state: payload (throws now if the
  // material cannot be checkpointed) and the file (written atomically).
  std::string checkpoint_payload() const;
  void write_checkpoint(const std::string& path) const;

  // Thread-safe. The step in progress ends with RunStopped at the next VE
  // call; so does the next advance().
  void request_stop() { stop_->store(true, std::memory_order_relaxed); }
  bool stop_requested() const { return stop_->load(std::memory_order_relaxed); }

 private:
  LoadedScene loaded_;
  MacroScene scene_;
  std::uint64_t fingerprint_ = 0;
  std::shared_ptr<std::atomic<bool>> stop_;
  std::unique_ptr<fem::Material> material_;
  DemMaterial* dem_ = nullptr;  // material_ when it is the DEM coupling
  fem::BiaxialRun run_;
};

}  // namespace femxdem
