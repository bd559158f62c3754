// The run's replay files (run/ve_paths_output.hpp).
#include "femxdem/run/ve_paths_output.hpp"

#include <filesystem>
#include <stdexcept>

#include "femxdem/coupling/dem_run_view.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/record_journal.hpp"
#include "femxdem/run/ve_paths.hpp"

namespace femxdem {
namespace {

namespace fs = std::filesystem;

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

std::size_t gauss_points(const fem::BiaxialRun& run) {
  return static_cast<std::size_t>(run.problem.mesh.gauss_count());
}

}  // namespace

VePathsHeader ve_paths_header(const DemRunView& dem, const std::string& scene_name,
                              std::size_t points) {
  VePathsHeader h;
  h.scene = scene_name;
  h.weak.resize(points);
  for (std::size_t p = 0; p < h.weak.size(); ++p) h.weak[p] = dem.weak(static_cast<int>(p));
  h.start_hash = ve_start_hash(dem.prepared());
  return h;
}

std::string ve_paths_run_record(const fem::BiaxialRun& run, int nominal_step,
                                const std::vector<std::vector<VePath>>& paths) {
  const std::size_t n = paths.size();
  if (n + 1 > run.history.size())
    throw std::logic_error("VE paths: more commits than macro.csv rows");
  std::vector<int> steps(n);
  std::vector<double> eps11(n);
  for (std::size_t k = 0; k < n; ++k) {
    const fem::MacroRecord& r = run.history[run.history.size() - n + k];
    steps[k] = r.step;
    eps11[k] = r.eps11;
  }
  if (n > 0 && steps.back() != run.fem.step)
    throw std::logic_error("VE paths: the last commit is not the run's step");
  return ve_paths_step_record(nominal_step, steps, eps11, paths);
}

void append_ve_paths_step(VePathsLog& log, const fem::BiaxialRun& run, int nominal_step,
                          const std::vector<std::vector<VePath>>& paths) {
  append_ve_paths_record(log, ve_paths_run_record(run, nominal_step, paths));
}

VePathsRecorder::VePathsRecorder(bool on, DemRunView* dem, std::string out_dir,
                                 std::string scene_name, std::uint64_t fingerprint)
    : dem_(on ? dem : nullptr),
      dir_(std::move(out_dir)),
      scene_(std::move(scene_name)),
      fingerprint_(fingerprint) {
  if (dem_) dem_->committed_paths().record(true);
}

VePathsRecorder::~VePathsRecorder() {
  if (dem_) dem_->committed_paths().record(false);
}

void VePathsRecorder::resume(const fem::BiaxialRun& run, const std::string& from_dir) {
  resumed_ = true;
  from_dir_ = from_dir;
  if (!dem_) return;
  const std::string path = (fs::path(from_dir) / kVePathsFile).string();
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    note_ = path +
            " is missing (a run of an earlier femxdem, or one killed as it started): "
            "this run records no VE paths, its VEs cannot be replayed (docs/replay.md)";
    dem_->committed_paths().record(false);
    dem_ = nullptr;
    return;
  }
  const VePathsLog log =
      read_ve_paths(from_dir, parent_fingerprint_ ? parent_fingerprint_ : fingerprint_);
  if (log.nominal_steps < run.nominal_steps_done)
    throw InputError("--resume: " + path + " holds " + std::to_string(log.nominal_steps) +
                     " load steps, the checkpoint " + std::to_string(run.nominal_steps_done) +
                     "; resume from the checkpoint in the folder it was written in, with that "
                     "folder's files");
  if (log.points() != gauss_points(run))
    throw InputError("--resume: " + path + " holds " + std::to_string(log.points()) +
                     " Gauss points, the scene has " + std::to_string(gauss_points(run)));
  if (log.header.start_hash != ve_start_hash(dem_->prepared()))
    throw InputError("--resume: " + path +
                     " was recorded from another prepared VE than the one this femxdem prepares "
                     "for the scene (another build or platform?)");
}

void VePathsRecorder::start(const fem::BiaxialRun& run) {
  if (!dem_) return;
  write_ve_start(dir_, fingerprint_, dem_->prepared());
  const std::string path = (fs::path(dir_) / kVePathsFile).string();
  if (!resumed_) {
    journal_ = std::make_unique<JournalWriter>(path, kVePathsKind, fingerprint_);
    journal_->append(ve_paths_header_record(ve_paths_header(*dem_, scene_, gauss_points(run))));
    return;
  }
  const auto keep = static_cast<std::size_t>(run.nominal_steps_done) + 1;
  if (parent_fingerprint_ && parent_fingerprint_ != fingerprint_) {
    // A branch: the parent's records up to the checkpoint, under this scene's fingerprint.
    const JournalContents parent =
        read_journal((fs::path(from_dir_) / kVePathsFile).string(), kVePathsKind);
    journal_ = std::make_unique<JournalWriter>(path, kVePathsKind, fingerprint_);
    for (std::size_t k = 0; k < keep && k < parent.records.size(); ++k)
      journal_->append(parent.records[k]);
    return;
  }
  if (!same_folder(dir_, from_dir_)) {
    std::error_code ec;
    const fs::path source = fs::path(from_dir_) / kVePathsFile;
    fs::copy_file(source, path, fs::copy_options::overwrite_existing, ec);
    if (ec)
      throw OutputError("cannot copy " + source.string() + " to " + path + ": " + ec.message());
  }
  // The header and the records of the steps up to the checkpoint; records
  // written after it (the run went on before it was killed) are cut off.
  journal_ = std::make_unique<JournalWriter>(path, kVePathsKind, fingerprint_, keep);
}

std::vector<std::vector<VePath>> VePathsRecorder::after_step(const fem::BiaxialRun& run) {
  if (!journal_) return {};
  std::vector<std::vector<VePath>> paths = dem_->committed_paths().take();
  journal_->append(ve_paths_run_record(run, run.nominal_steps_done, paths));
  return paths;
}

void VePathsRecorder::after_failure(const fem::BiaxialRun& run) {
  if (!journal_) return;
  // The step that failed was not counted in nominal_steps_done; a record
  // is written only if it committed sub-steps before failing.
  const std::vector<std::vector<VePath>> paths = dem_->committed_paths().take();
  if (!paths.empty()) journal_->append(ve_paths_run_record(run, run.nominal_steps_done + 1, paths));
}

}  // namespace femxdem
