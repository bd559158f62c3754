#pragma once
// Rebuilds the committed VE of one Gauss point at any recorded committed step
// of a finished (or running, or failed) DEM macro run from its folder (or
// from the paths a running one keeps in memory), by
// replaying that point alone (docs/replay.md): the point's start VE (the
// prepared VE of DIR/ve_start.bin — or, if that file is missing, prepared
// again from the scene — with the imperfection element's p* scaling), then
// every committed path DIR/ve_paths.bin recorded for it, in order, with the
// point's model (the weak friction model in the imperfection element) and
// the scene's driver. DemMaterial's own code makes the start state and the
// VE calls (DemMaterial::start_state, model_for, coupling/ve_path.hpp), so
// the replayed VE is bit-identical to the run's.
//
// Cost: only the committed chain of the point, not the CTO's perturbed
// trials nor the other points: about (Newton iterations + restarts) VE calls
// per committed step — from the point's nearest keyframe at or before the
// step asked for (DIR/ve_keyframes/, run/ve_keyframes.hpp) when the folder
// has one, else from step 0. Both give the same bits.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/run/ve_paths.hpp"

namespace femxdem {

class DemMaterial;
struct MacroScene;

class VeReplay {
 public:
  // Progress of a replay: sub-steps done, of `total`. Called after each.
  using Progress = std::function<void(int done, int total)>;
  // Called with the VE at step 0 (or at the keyframe the replay starts
  // from) and after each replayed sub-step.
  using AtStep = std::function<void(int step, const dem::VeState& ve)>;
  // Where a replay started: committed step 0, or a keyframe's step; `note`
  // says why a keyframe file that is there was not used.
  struct From {
    int step = 0;
    bool keyframe = false;
    std::string note;
  };

  // The run in `dir` of `scene` (parsed; `fingerprint` that of its resolved
  // JSON, run/checkpoint.hpp: scene_fingerprint). InputError naming the file
  // for a missing or foreign ve_paths.bin, a ve_start.bin of another scene,
  // a start VE that is not the one the paths were recorded from, a scene
  // whose mesh or material does not match.
  VeReplay(const MacroScene& scene, std::uint64_t fingerprint, const std::string& dir);
  // A run kept in memory (the explorer replays a point of the run it is
  // stepping): `log` built with ve_paths_log / append_ve_paths_step from
  // the run's DemMaterial, `prepared` that material's prepared VE. The same
  // checks as for a folder, errors naming "VE paths (in memory)".
  VeReplay(const MacroScene& scene, VePathsLog log, dem::VeState prepared);
  ~VeReplay();
  VeReplay(const VeReplay&) = delete;
  VeReplay& operator=(const VeReplay&) = delete;

  const VePathsLog& log() const { return log_; }
  std::size_t points() const { return log_.points(); }
  // The committed steps a replay reaches (0 first), as macro.csv numbers them.
  std::vector<int> steps() const { return log_.steps(); }
  int last_step() const { return log_.substeps.empty() ? 0 : log_.substeps.back().step; }
  // True if ve_start.bin was missing and the VE was prepared again.
  bool prepared_again() const { return prepared_again_; }

  // The committed VE of `point` (global index 4·element + gp) at committed
  // step `step`. InputError if either is not recorded. RunStopped, between
  // two VE calls, once `stop` is raised.
  dem::VeState replay(int point, int step, const Progress& progress = {},
                      const std::atomic<bool>* stop = nullptr) const;
  // The same, calling at_step at the start (step 0 or the keyframe's) and
  // at every recorded step up to `step`; `from` (if given) says where it
  // started. `keyframes` false: from step 0 even where the folder has a
  // keyframe (what `femxdem keyframes` replays; the tests' reference).
  dem::VeState replay(int point, int step, const AtStep& at_step, const Progress& progress = {},
                      const std::atomic<bool>* stop = nullptr, From* from = nullptr,
                      bool keyframes = true) const;
  // A VE of the point this replay gave before: its committed VE at
  // committed step `step` (the explorer keeps those it has shown).
  struct Known {
    int step = 0;
    const dem::VeState* ve = nullptr;
  };
  // The same, starting from `known` where it is later than the keyframe
  // (and not after `step`): the same bits, fewer sub-steps.
  dem::VeState replay_from(int point, int step, const Known& known, const AtStep& at_step,
                           const Progress& progress, const std::atomic<bool>* stop,
                           From* from = nullptr) const;
  // The VE `point` starts the run from (step 0).
  dem::VeState start_state(int point) const;
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  VePathsLog log_;
  std::unique_ptr<DemMaterial> material_;  // the scene's models, driver, prepared VE; no points
  bool prepared_again_ = false;
  std::string dir_;  // the run folder ("" in memory: no keyframes)
  std::uint64_t fingerprint_ = 0;
  std::string where_;  // DIR/ve_paths.bin, or "VE paths (in memory)", for errors
  // What both constructors check: a DEM scene with the log's points; then
  // the prepared VE the log was recorded from (`start` names where it came
  // from, for the error), and the material.
  void check_scene(const MacroScene& scene) const;
  dem::VeState run(int point, int step, const Known& known, bool keyframes, const AtStep& at_step,
                   const Progress& progress, const std::atomic<bool>* stop, From* from) const;
  void make_material(const MacroScene& scene, dem::VeState prepared, const std::string& start);
};

}  // namespace femxdem
