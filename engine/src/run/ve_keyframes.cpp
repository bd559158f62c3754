// Keyframe files of a DEM run's VEs (run/ve_keyframes.hpp).
#include "femxdem/run/ve_keyframes.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "femxdem/dem/state_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/io/record_journal.hpp"

namespace femxdem {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string ve_keyframes_header_record(std::size_t point, std::uint64_t start_hash, int every) {
  CheckpointWriter w;
  w.section("VKHD");
  w.u32(kVeKeyframesLayout);
  w.u64(point);
  w.u64(start_hash);
  w.u32(static_cast<std::uint32_t>(every));
  return w.bytes();
}

std::string ve_keyframe_record(int step, std::uint64_t path_hash, const dem::VeState& ve) {
  CheckpointWriter w;
  w.section("VKFR");
  w.i64(step);
  w.u64(path_hash);
  dem::save_ve_state(w, ve);
  return w.bytes();
}

std::int64_t ve_keyframe_record_step(const std::string& record, const std::string& where) {
  CheckpointReader r(record.data(), record.size(), where);
  r.section("VKFR");
  return r.i64();
}

std::uint64_t ve_path_hash_start() {
  return fnv1a64(nullptr, 0);
}

std::uint64_t ve_path_hash_step(std::uint64_t h, std::span<const Mat2> path) {
  const auto m = static_cast<std::uint32_t>(path.size());
  h = fnv1a64(&m, sizeof m, h);
  for (const Mat2& dF : path) h = fnv1a64(dF.data(), 4 * sizeof(double), h);
  return h;
}

std::string ve_keyframes_file(const std::string& dir, std::size_t point) {
  char name[32];
  std::snprintf(name, sizeof name, "gp%05zu.bin", point);
  return (fs::path(dir) / kVeKeyframesDir / name).string();
}

std::uint64_t ve_path_hash(const VePathsLog& log, std::size_t point, std::size_t substeps) {
  std::uint64_t h = ve_path_hash_start();
  for (std::size_t k = 0; k < substeps && k < log.substeps.size(); ++k)
    h = ve_path_hash_step(h, log.substeps[k].path(point));
  return h;
}

std::vector<std::size_t> ve_keyframe_substeps(const VePathsLog& log, int every) {
  std::vector<std::size_t> out;
  if (every <= 0) return out;
  for (std::size_t k = 0; k < log.substeps.size(); ++k) {
    const int n = log.substeps[k].nominal;
    // The last sub-step of its load step. (A failed run's last record may
    // end mid-step; its VE is still the committed one there, so a keyframe
    // at it replays exactly too.)
    const bool ends = k + 1 == log.substeps.size() || log.substeps[k + 1].nominal != n;
    if (ends && n % every == 0) out.push_back(k + 1);
  }
  return out;
}

VeKeyframeWriter::VeKeyframeWriter(const std::string& dir, std::uint64_t fingerprint,
                                   std::size_t point, std::uint64_t start_hash, int every)
    : path_(ve_keyframes_file(dir, point)),
      tmp_(path_ + ".tmp" + std::to_string(::getpid())),
      fingerprint_(fingerprint),
      header_(ve_keyframes_header_record(point, start_hash, every)) {
  refuse_non_regular_output(path_);
}

VeKeyframeWriter::~VeKeyframeWriter() {
  if (done_) return;
  std::error_code ec;
  fs::remove(tmp_, ec);
}

void VeKeyframeWriter::add(int step, std::uint64_t path_hash, const dem::VeState& ve) {
  records_.push_back(ve_keyframe_record(step, path_hash, ve));
  bytes_ += records_.back().size();
}

void VeKeyframeWriter::commit() {
  std::error_code ec;
  fs::create_directories(fs::path(path_).parent_path(), ec);
  if (ec)
    throw OutputError(fs::path(path_).parent_path().string() + ": cannot create (" + ec.message() +
                      ")");
  {
    JournalWriter out(tmp_, kVeKeyframesKind, fingerprint_);
    out.append(header_);
    for (const std::string& r : records_) out.append(r);
  }
  fs::rename(tmp_, path_, ec);
  if (ec) throw OutputError(path_ + ": cannot write (" + ec.message() + ")");
  done_ = true;
}

std::optional<VeKeyframe> find_ve_keyframe(const std::string& dir, std::uint64_t fingerprint,
                                           const VePathsLog& log, std::size_t point, int step,
                                           std::string* why) {
  const std::string path = ve_keyframes_file(dir, point);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  const auto refuse = [&](const std::string& what) {
    if (why) *why = path + ": " + what + "; replayed from step 0";
    return std::nullopt;
  };
  try {
    const JournalContents j = read_journal(path, kVeKeyframesKind);
    if (j.fingerprint != fingerprint) return refuse("written for another scene");
    if (j.records.empty()) return refuse("no header record");
    {
      CheckpointReader r(j.records[0].data(), j.records[0].size(), path + " (header)");
      r.section("VKHD");
      const std::uint32_t layout = r.u32();
      if (!kVeKeyframesLayouts.reads(layout))
        return refuse(format_version_problem(kVeKeyframesLayouts, layout));
      if (r.u64() != point) return refuse("the keyframes of another point");
      if (r.u64() != log.header.start_hash) return refuse("recorded from another prepared VE");
    }
    // The newest usable keyframe at or before `step`: records are in step
    // order, but each is checked on its own (a journal that was extended
    // keeps its older keyframes valid).
    std::size_t best = 0;
    std::size_t best_substeps = 0;
    int best_step = 0;
    for (std::size_t n = 1; n < j.records.size(); ++n) {
      CheckpointReader r(j.records[n].data(), j.records[n].size(), path);
      r.section("VKFR");
      const std::int64_t at = r.i64();
      const std::uint64_t hash = r.u64();
      if (at <= best_step || at > step) continue;
      // The log's sub-step that ends at committed step `at` (steps count up by one).
      std::size_t k = 0;
      while (k < log.substeps.size() && log.substeps[k].step < at) ++k;
      if (k == log.substeps.size() || log.substeps[k].step != at) continue;
      if (ve_path_hash(log, point, k + 1) != hash) {
        if (why)
          *why = path + ": the keyframe at step " + std::to_string(at) +
                 " follows other paths than ve_paths.bin's; not used";
        continue;
      }
      best = n, best_substeps = k + 1, best_step = static_cast<int>(at);
    }
    if (best == 0) return std::nullopt;
    CheckpointReader r(j.records[best].data(), j.records[best].size(), path);
    r.section("VKFR");
    r.i64();
    r.u64();
    VeKeyframe kf;
    kf.substeps = best_substeps;
    kf.step = best_step;
    dem::load_ve_state(r, kf.ve);
    if (!r.at_end()) return refuse("corrupt keyframe (trailing bytes)");
    return kf;
  } catch (const InputError& e) {
    return refuse(e.what());
  }
}

}  // namespace femxdem
