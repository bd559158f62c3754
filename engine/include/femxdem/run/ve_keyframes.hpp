#pragma once
// Keyframes of a DEM run's VEs: the committed VE of a Gauss point, bit-exact,
// every K nominal load steps, so that a replay (run/ve_replay.hpp) starts from
// the nearest keyframe at or before the step asked for instead of step 0 and
// its work is bounded by K load steps (docs/replay.md, "Keyframes").
//
// One record journal (io/record_journal.hpp) per point, so that a replay
// reads only its point's file (a cgm2 VE is about 130 kB; all points at
// every step would be 26 MB per step):
//
//   DIR/ve_keyframes/gpNNNNN.bin   kind "ve_keyframes", the scene's fingerprint
//     record 0  "VKHD", u32 layout (kVeKeyframesLayout), u64 point,
//               u64 start hash (ve_paths.bin's header: the prepared VE), u32 K
//     record k  "VKFR", i64 committed step (macro.csv's), u64 path hash, the
//               VE (dem::save_ve_state bytes, as checkpoints)
//
// The path hash (ve_path_hash) is FNV-1a 64 of every increment the point's
// chain applied up to that step, as ve_paths.bin holds them: a keyframe is
// used only where the journal beside it holds the very paths that led to it
// (a run folder whose ve_paths.bin was replaced or rewritten, a branch, is
// replayed from step 0 rather than from a VE of another history).
#include <atomic>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/run/ve_paths.hpp"

namespace femxdem {

inline constexpr const char* kVeKeyframesDir = "ve_keyframes";
inline constexpr const char* kVeKeyframesKind = "ve_keyframes";
inline constexpr FormatVersions kVeKeyframesLayouts{"keyframe record layout", 1, 1};
inline constexpr std::uint32_t kVeKeyframesLayout = kVeKeyframesLayouts.newest;

// DIR/ve_keyframes/gpNNNNN.bin of `point` (global index 4·element + gp).
std::string ve_keyframes_file(const std::string& dir, std::size_t point);

// Path hash of `point` after the first `substeps` sub-steps of `log`: per
// sub-step the u32 increment count, then each increment's 4 doubles.
std::uint64_t ve_path_hash(const VePathsLog& log, std::size_t point, std::size_t substeps);
// The hash `h` continued by one sub-step's `path` of a point (what
// ve_path_hash does per sub-step; the run's own keyframes keep it per point).
std::uint64_t ve_path_hash_step(std::uint64_t h, std::span<const Mat2> path);
// The hash of no path at all (step 0).
std::uint64_t ve_path_hash_start();

// The records of a keyframe file, for the writer after the run
// (VeKeyframeWriter) and the run's own (run/ve_keyframes_output.hpp) alike.
std::string ve_keyframes_header_record(std::size_t point, std::uint64_t start_hash, int every);
std::string ve_keyframe_record(int step, std::uint64_t path_hash, const dem::VeState& ve);
// The committed step of a keyframe record (InputError if it is not one).
std::int64_t ve_keyframe_record_step(const std::string& record, const std::string& where);

// Indices into log.substeps after which keyframes are taken every `every`
// nominal load steps: the last sub-step of nominal steps every, 2·every, …
// in the log.
std::vector<std::size_t> ve_keyframe_substeps(const VePathsLog& log, int every);

// Writes one point's keyframe file: to a temporary, renamed over the file
// by commit() (a killed writer leaves the old file or none, never half).
class VeKeyframeWriter {
 public:
  VeKeyframeWriter(const std::string& dir, std::uint64_t fingerprint, std::size_t point,
                   std::uint64_t start_hash, int every);
  ~VeKeyframeWriter();  // removes the temporary if commit() was not reached
  VeKeyframeWriter(const VeKeyframeWriter&) = delete;
  VeKeyframeWriter& operator=(const VeKeyframeWriter&) = delete;
  void add(int step, std::uint64_t path_hash, const dem::VeState& ve);
  void commit();
  std::uint64_t bytes() const { return bytes_; }

 private:
  std::string path_, tmp_;
  std::uint64_t fingerprint_;
  std::string header_;
  std::vector<std::string> records_;
  std::uint64_t bytes_ = 0;
  bool done_ = false;
};

struct VeKeyframe {
  std::size_t substeps = 0;  // sub-steps of the log it stands for (replay from the next)
  int step = 0;              // its committed step
  dem::VeState ve;
};

// The keyframe of `point` in DIR with the largest committed step ≤ `step`
// whose path hash matches `log`; none if there is no file or no such
// keyframe. A file that is there but unusable (damaged, another scene's,
// another layout, recorded from another prepared VE) is no keyframe either:
// `why` (if given) says why, and the replay goes the long way.
std::optional<VeKeyframe> find_ve_keyframe(const std::string& dir, std::uint64_t fingerprint,
                                           const VePathsLog& log, std::size_t point, int step,
                                           std::string* why = nullptr);

}  // namespace femxdem

namespace femxdem {

class VeReplay;

// Writes DIR/ve_keyframes/ file of `point` for the run `replay` opened:
// replays the point once from step 0 (whatever keyframes DIR has) and keeps
// its VE after each of ve_keyframe_substeps(log, every). Returns the bytes
// of its records. InputError if the log holds no such step; RunStopped once
// `stop` is raised (no file written then).
std::uint64_t write_ve_keyframes(const VeReplay& replay, const std::string& dir, std::size_t point,
                                 int every, const std::atomic<bool>* stop = nullptr);

}  // namespace femxdem
