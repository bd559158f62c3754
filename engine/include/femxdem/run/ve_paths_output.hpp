#pragma once
// Writes a DEM macro run's replay files into its output folder (the layout:
// run/ve_paths.hpp; docs/replay.md): DIR/ve_start.bin when the run starts,
// the header record of DIR/ve_paths.bin at step 0, and one record after each
// committed nominal step with the paths DemMaterial committed in it (drained
// from the material at each step, so nothing accumulates in memory).
//
// Resuming: the journal is cut to the checkpoint's step (in the checkpoint's
// folder), or copied from the checkpoint's folder and cut (in another
// folder), so that it equals the uninterrupted run's. A run that fails
// appends the sub-steps it committed in the step it failed in, so the
// journal covers every row of its macro.csv.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/run/ve_paths.hpp"

namespace femxdem {

class DemRunView;
class JournalWriter;

// The records of a run's journal, for the file (VePathsRecorder) and for a
// log kept in memory (the explorer) alike. The header of `dem`'s run of
// scene `scene_name` with `points` Gauss points (after allocate()):
VePathsHeader ve_paths_header(const DemRunView& dem, const std::string& scene_name,
                              std::size_t points);
// The record of nominal step `nominal_step` of `run` holding `paths`, the
// sub-steps `dem.committed_paths().take()` handed out after it: each commit
// added one history row (fem::biaxial_advance), so the sub-steps' committed
// steps and strains are the last rows of run.history.
std::string ve_paths_run_record(const fem::BiaxialRun& run, int nominal_step,
                                const std::vector<std::vector<VePath>>& paths);
// Appends that record to `log` (append_ve_paths_record): a log in memory
// decoded from the bytes the file would hold. Decoded, a committed sub-step
// takes about what its record does (docs/replay.md, Disk cost: 16 bytes +
// 4 per point + 32 per VE increment): 3 KB per step for femxdem-tiny's 32
// points, tens of KB for cgm2's 200.
void append_ve_paths_step(VePathsLog& log, const fem::BiaxialRun& run, int nominal_step,
                          const std::vector<std::vector<VePath>>& paths);

class VePathsRecorder {
 public:
  // Records `dem`'s paths (turning its recording on); does nothing if `dem`
  // is null (a closed-form material) or `on` is false (macro.output.ve_paths).
  VePathsRecorder(bool on, DemRunView* dem, std::string out_dir, std::string scene_name,
                  std::uint64_t fingerprint);
  ~VePathsRecorder();
  VePathsRecorder(const VePathsRecorder&) = delete;
  VePathsRecorder& operator=(const VePathsRecorder&) = delete;

  // A run resumed from a checkpoint written in `from_dir`: checks that its
  // ve_paths.bin holds the records up to the run's step, for this scene and
  // this prepared VE (InputError naming the file otherwise). Writes nothing.
  // If from_dir has no ve_paths.bin (a run of a femxdem before it, or with
  // it turned off), the resumed run records none: note() says so.
  void resume(const fem::BiaxialRun& run, const std::string& from_dir);
  // A branch (scene/branch.hpp), before resume(): the checkpoint's folder was
  // written with another scene (its Newton settings differ), whose
  // fingerprint its journal carries. start() then writes a new journal of
  // this scene holding the parent's records up to the checkpoint.
  void set_parent_fingerprint(std::uint64_t fingerprint) { parent_fingerprint_ = fingerprint; }
  // Once the output folder is ready (RunFolder): writes ve_start.bin and
  // opens ve_paths.bin — new with its header record, or (resumed) copied
  // from the checkpoint's folder if it is another one and cut to the
  // checkpoint's step. OutputError if it cannot.
  void start(const fem::BiaxialRun& run);
  // After each committed nominal step (biaxial_run's after_step). Returns
  // the sub-steps' paths it recorded (empty when not recording), for the
  // run's keyframes (run/ve_keyframes_output.hpp).
  std::vector<std::vector<VePath>> after_step(const fem::BiaxialRun& run);
  // After a step failed: the sub-steps it committed before failing, if any.
  void after_failure(const fem::BiaxialRun& run);

  bool recording() const { return dem_ != nullptr; }
  // Why a resumed run records nothing; empty otherwise.
  const std::string& note() const { return note_; }

 private:
  DemRunView* dem_;
  std::string dir_, scene_;
  std::uint64_t fingerprint_;
  std::uint64_t parent_fingerprint_ = 0;  // 0: the checkpoint's scene is this one
  std::string from_dir_;                  // resume(): the checkpoint's folder
  bool resumed_ = false;
  std::string note_;
  std::unique_ptr<JournalWriter> journal_;
};

}  // namespace femxdem
