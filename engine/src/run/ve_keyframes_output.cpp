// The run's own keyframes (run/ve_keyframes_output.hpp).
#include "femxdem/run/ve_keyframes_output.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "femxdem/coupling/dem_run_view.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/io/record_journal.hpp"
#include "femxdem/run/ve_keyframes.hpp"
#include "femxdem/run/ve_paths.hpp"

namespace femxdem {
namespace {

namespace fs = std::filesystem;

// The records of the file `path` worth keeping for a run resumed at
// committed step `step`: its header (if it is the one this run writes) and
// its keyframes up to that step. Anything else (no file, another scene's,
// another layout, point or prepared VE, a torn tail) is dropped: the run
// then writes its keyframes from here on, and the older steps have none.
std::vector<std::string> kept_records(const std::string& path, std::uint64_t fingerprint,
                                      const std::string& header, int step) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return {};
  try {
    const JournalContents j = read_journal(path, kVeKeyframesKind);
    if (j.fingerprint != fingerprint || j.records.empty() || j.records[0] != header) return {};
    std::vector<std::string> out{header};
    for (std::size_t n = 1; n < j.records.size(); ++n)
      if (ve_keyframe_record_step(j.records[n], path) <= step) out.push_back(j.records[n]);
    return out;
  } catch (const InputError&) {
    return {};
  }
}

}  // namespace

VeKeyframeRecorder::VeKeyframeRecorder(int every, const DemRunView* dem, std::vector<int> points,
                                       std::string out_dir, std::uint64_t fingerprint)
    : every_(every),
      dem_(every > 0 ? dem : nullptr),
      points_(std::move(points)),
      dir_(std::move(out_dir)),
      fingerprint_(fingerprint) {
  if (!dem_) return;
  if (points_.empty())
    for (int p = 0; p < dem_->point_count(); ++p) points_.push_back(p);
  // A symlink or FIFO where a keyframe file goes is refused before the run.
  for (int p : points_) refuse_non_regular_output(ve_keyframes_file(dir_, p));
}

VeKeyframeRecorder::~VeKeyframeRecorder() = default;

void VeKeyframeRecorder::resume(const std::string& from_dir, std::uint64_t parent_fingerprint) {
  resumed_ = true;
  from_dir_ = from_dir;
  parent_fingerprint_ = parent_fingerprint;
}

void VeKeyframeRecorder::start(const fem::BiaxialRun& run) {
  if (!dem_) return;
  const std::uint64_t start_hash = ve_start_hash(dem_->prepared());
  hash_.assign(points_.size(), ve_path_hash_start());
  if (resumed_) {
    // The paths up to the checkpoint, as the output folder's ve_paths.bin
    // holds them now (VePathsRecorder::start cut or copied it).
    const VePathsLog log = read_ve_paths(dir_, fingerprint_);
    for (std::size_t i = 0; i < points_.size(); ++i)
      hash_[i] = ve_path_hash(log, static_cast<std::size_t>(points_[i]), log.substeps.size());
  }
  std::error_code ec;
  fs::create_directories(fs::path(dir_) / kVeKeyframesDir, ec);
  if (ec)
    throw OutputError((fs::path(dir_) / kVeKeyframesDir).string() + ": cannot create (" +
                      ec.message() + ")");
  const std::uint64_t old_fingerprint = parent_fingerprint_ ? parent_fingerprint_ : fingerprint_;
  files_.clear();
  for (int p : points_) {
    const std::string header = ve_keyframes_header_record(p, start_hash, every_);
    std::vector<std::string> keep;
    if (resumed_)
      keep = kept_records(ve_keyframes_file(from_dir_, p), old_fingerprint, header, run.fem.step);
    if (keep.empty()) keep.push_back(header);
    // Written whole beside the file, then renamed over it: a kill or a full
    // disk while the kept keyframes are rewritten leaves the old file, never
    // a truncated one (they cost a replay to make again).
    const std::string path = ve_keyframes_file(dir_, p);
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    {
      JournalWriter w(tmp, kVeKeyframesKind, fingerprint_);
      for (const std::string& r : keep) w.append(r);
    }
    fs::rename(tmp, path, ec);
    if (ec) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw OutputError(path + ": cannot replace (" + ec.message() + ")");
    }
    files_.push_back(
        std::make_unique<JournalWriter>(path, kVeKeyframesKind, fingerprint_, keep.size()));
    files_.back()->close();
  }
}

void VeKeyframeRecorder::after_step(const fem::BiaxialRun& run,
                                    const std::vector<std::vector<VePath>>& paths) {
  if (!dem_ || files_.empty()) return;
  for (const std::vector<VePath>& substep : paths) {
    if (substep.size() != static_cast<std::size_t>(dem_->point_count()))
      throw std::logic_error("VE keyframes: a sub-step's paths are not one per point");
    for (std::size_t i = 0; i < points_.size(); ++i)
      hash_[i] = ve_path_hash_step(hash_[i], substep[static_cast<std::size_t>(points_[i])]);
  }
  if (run.nominal_steps_done % every_ != 0) return;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const std::string r =
        ve_keyframe_record(run.fem.step, hash_[i], dem_->ves().committed(points_[i]));
    files_[i]->append(r);
    files_[i]->close();
    bytes_ += r.size();
  }
}

}  // namespace femxdem
