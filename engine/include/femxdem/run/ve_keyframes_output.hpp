#pragma once
// Keyframes written by the run itself (macro.output.keyframes_every: K):
// after every K-th committed load step, each recorded point's committed VE
// is appended to DIR/ve_keyframes/gpNNNNN.bin — the files `femxdem keyframes
// DIR --every K` writes after the run (run/ve_keyframes.hpp), record for
// record, so a replay (render DIR --step N, the explorer) starts near N
// without the replays `femxdem keyframes` costs for a whole run (about 15 min
// for docs/runs/cgm2, docs/replay.md).
//
// The path hash of each keyframe (ve_path_hash) is kept per point as the run
// goes, from the same increments the run appends to ve_paths.bin, so it is
// the hash a reader computes from that journal. Each file is a record
// journal appended to at every keyframe (a killed run tears at most the last
// record, which a reader drops). Resuming from a checkpoint: the files are
// continued from the checkpoint's folder with the keyframes up to the
// checkpoint's step, and the path hashes are rebuilt from the (already cut)
// ve_paths.bin of the output folder.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/fem/biaxial.hpp"

namespace femxdem {

class DemRunView;
class JournalWriter;

class VeKeyframeRecorder {
 public:
  // `every` = 0 or a null `dem` (a closed-form material): records nothing.
  // `points`: the global indices recorded (empty = every point).
  VeKeyframeRecorder(int every, const DemRunView* dem, std::vector<int> points, std::string out_dir,
                     std::uint64_t fingerprint);
  ~VeKeyframeRecorder();
  VeKeyframeRecorder(const VeKeyframeRecorder&) = delete;
  VeKeyframeRecorder& operator=(const VeKeyframeRecorder&) = delete;

  // A resumed run: the checkpoint's folder (whose keyframe files, if any,
  // are continued up to the checkpoint) and, for a branch, the fingerprint
  // those files were written with. Before start().
  void resume(const std::string& from_dir, std::uint64_t parent_fingerprint);
  // After ve_paths.bin is opened (VePathsRecorder::start): opens the files.
  void start(const fem::BiaxialRun& run);
  // After each committed nominal step, with the paths of its sub-steps as
  // ve_paths.bin records them (VePathsRecorder::after_step's).
  void after_step(const fem::BiaxialRun& run, const std::vector<std::vector<VePath>>& paths);

  bool recording() const { return every_ > 0 && dem_ != nullptr; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  int every_;
  const DemRunView* dem_;
  std::vector<int> points_;
  std::string dir_;
  std::uint64_t fingerprint_;
  std::string from_dir_;
  std::uint64_t parent_fingerprint_ = 0;
  bool resumed_ = false;
  std::vector<std::uint64_t> hash_;  // per recorded point: the path hash so far
  std::vector<std::unique_ptr<JournalWriter>> files_;
  std::uint64_t bytes_ = 0;
};

}  // namespace femxdem
