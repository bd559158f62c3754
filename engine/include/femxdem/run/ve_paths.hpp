#pragma once
// The files a DEM macro run writes so that the VE of any Gauss point at any
// committed step can be rebuilt by replaying that one point (run/ve_replay.hpp,
// docs/replay.md). Both are record journals (io/record_journal.hpp) whose
// fingerprint is the scene's:
//
//   DIR/ve_paths.bin  kind "ve_paths". Record 0 is the header; record n ≥ 1
//                     holds nominal load step n: every sub-step it committed,
//                     each with every point's committed path
//                     (coupling/ve_path.hpp). A failed run's last record may
//                     hold the sub-steps of the nominal step it failed in.
//   DIR/ve_start.bin  kind "ve_start", one record: the prepared VE every point
//                     starts from (dem::save_ve_state bytes), so a replay
//                     need not prepare it again.
//
// Record payloads (CheckpointWriter bytes, little-endian):
//
//   header  "VPHD", u32 layout version (kVePathsLayout), str scene name,
//           u64 points P, P × u8 weak (in the imperfection element),
//           u64 FNV-1a 64 of the prepared VE's bytes (ve_start.bin's record)
//   step    "VPST", u32 nominal step n, u32 sub-steps S, then S times:
//           i64 committed step (macro.csv's step), f64 eps11 (as macro.csv),
//           then P times: u32 increments m, m × 4 f64 (each ΔF column-major)
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "femxdem/coupling/ve_path.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/io/format_version.hpp"

namespace femxdem {

inline constexpr const char* kVePathsFile = "ve_paths.bin";
inline constexpr const char* kVeStartFile = "ve_start.bin";
inline constexpr const char* kVePathsKind = "ve_paths";
inline constexpr const char* kVeStartKind = "ve_start";
inline constexpr FormatVersions kVePathsLayouts{"ve_paths.bin record layout", 1, 1};
inline constexpr std::uint32_t kVePathsLayout = kVePathsLayouts.newest;
// ve_start.bin's record: layout 1 (the committed docs/runs/cgm2 one) is the
// VE's bytes alone; from layout 2 on they follow "VSHD" and a u32 layout.
inline constexpr FormatVersions kVeStartLayouts{"ve_start.bin record layout", 1, 2};

struct VePathsHeader {
  std::string scene;
  std::vector<std::uint8_t> weak;  // [points]
  std::uint64_t start_hash = 0;    // of the prepared VE (ve_start_hash)
};

// One committed sub-step: every point's path, flattened.
struct VePathsSubstep {
  int nominal = 0;   // the nominal load step (record) it belongs to
  int step = 0;      // committed steps after it (macro.csv's step)
  double eps11 = 0;  // as macro.csv
  std::vector<std::uint32_t>
      begin;  // [points + 1]: point p's increments are [begin[p], begin[p+1])
  std::vector<Mat2> increments;
  std::span<const Mat2> path(std::size_t point) const {
    return std::span<const Mat2>(increments).subspan(begin[point], begin[point + 1] - begin[point]);
  }
};

std::string ve_paths_header_record(const VePathsHeader& h);
// `substeps[k][p]`: point p's path in the k-th sub-step; `steps`/`eps11`
// the sub-steps' committed steps and strains.
std::string ve_paths_step_record(int nominal_step, const std::vector<int>& steps,
                                 const std::vector<double>& eps11,
                                 const std::vector<std::vector<VePath>>& substeps);

// FNV-1a 64 of a VE's dem::save_ve_state bytes.
std::uint64_t ve_start_hash(const dem::VeState& prepared);

struct VePathsLog {
  VePathsHeader header;
  std::vector<VePathsSubstep> substeps;  // every committed sub-step recorded, in order
  int nominal_steps = 0;                 // step records read
  bool torn_tail = false;                // the file ended in a partly written record (dropped)
  std::size_t points() const { return header.weak.size(); }
  // The committed steps a replay can reach: 0 and each sub-step's.
  std::vector<int> steps() const;
};

// The same log kept in memory (the explorer, run/ve_replay.hpp's in-memory
// constructor): built from the records a file would hold, decoded by the
// code that reads the file, so a replay from memory and one from the file
// see the same paths. ve_paths_log: the log after the header record `h`;
// append_ve_paths_record: one step record (ve_paths_step_record's bytes),
// InputError naming `where` if it does not decode or does not hold nominal
// step log.nominal_steps + 1 continuing the log's committed steps.
VePathsLog ve_paths_log(const VePathsHeader& h);
void append_ve_paths_record(VePathsLog& log, const std::string& record,
                            const std::string& where = "VE paths (in memory)");
// The log as it was after nominal step `nominal_steps` (a run going back to
// that step: the explorer's "continue from this step"); InputError if the
// log does not reach it.
void truncate_ve_paths(VePathsLog& log, int nominal_steps);

// Reads DIR/ve_paths.bin. InputError naming the file: missing, not such a
// journal, written for another scene (its fingerprint is not `fingerprint`),
// or a record that does not decode (a damaged file whose checksums pass).
VePathsLog read_ve_paths(const std::string& dir, std::uint64_t fingerprint);

// Writes DIR/ve_start.bin (atomically: a temporary, then rename).
void write_ve_start(const std::string& dir, std::uint64_t fingerprint,
                    const dem::VeState& prepared);
// Reads DIR/ve_start.bin into `prepared`; false if there is no such file.
// InputError if it is there but not the prepared VE of this scene.
bool read_ve_start(const std::string& dir, std::uint64_t fingerprint, dem::VeState& prepared);

}  // namespace femxdem
