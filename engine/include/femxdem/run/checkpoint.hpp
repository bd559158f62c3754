#pragma once
// Checkpoint and restart of a macro run (docs/checkpoint.md; the file format
// is io/checkpoint_format.hpp).
//
// A checkpoint holds everything that changes during a biaxial run: the
// BiaxialRun (FemState with coordinates and displacements, TangentState with
// every point's AEO and the peak flags, the history rows, the counters, and
// the record of what the output files hold) and the material's committed
// state (Material::save). What is derived from the scene (mesh, DOF map,
// initial geometry, the prepared VE's model) is rebuilt from the scene on
// resume; the scene fingerprint makes sure it is the same scene.
#include <cstdint>
#include <string>

#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem {

namespace fem {
class Material;
struct BiaxialRun;
}  // namespace fem

// What a checkpoint file holds once its header and checksum are verified.
struct CheckpointFile {
  std::string path;
  std::uint64_t fingerprint = 0;
  std::string payload;
  std::string scene_name;  // first field of the payload (for messages)
  int step = 0;            // committed macro steps at the checkpoint
};

// Serialises the run and the material's committed state (payload only).
std::string checkpoint_payload(const std::string& scene_name, const fem::BiaxialRun& run,
                               const fem::Material& material);

// Writes `path` atomically: header + payload + checksum.
void write_checkpoint(const std::string& path, std::uint64_t fingerprint,
                      const std::string& scene_name, const fem::BiaxialRun& run,
                      const fem::Material& material);

// Reads and verifies `path` (magic, version, size, checksum, then the
// fingerprint against `expected_fingerprint` and its scene). InputError on
// any mismatch, naming the file and the reason.
CheckpointFile read_checkpoint(const std::string& path, std::uint64_t expected_fingerprint,
                               const std::string& expected_scene_name);

// Restores a verified checkpoint into a run made by biaxial_start from the
// same scene with the same (freshly allocated) material.
void restore_checkpoint(const CheckpointFile& file, fem::BiaxialRun& run, fem::Material& material);

}  // namespace femxdem
