#pragma once
// The output folder of `femxdem run` and what it holds at every moment
// (docs/reliability.md):
//
//  * bad input (exit 2) is found before the folder is touched: nothing is
//    created, removed or written;
//  * a run owns the files it writes (run_file_names below): a fresh run
//    removes an earlier run's ones first, so no stale vtk/ step, snapshot
//    or checkpoint.bin survives into the new result; other files are left;
//  * while the run writes, DIR/INCOMPLETE exists, and is locked (flock) so a
//    second run into the same folder is refused; a killed run leaves it, so
//    `femxdem report` can tell an unfinished folder from a result;
//  * a run that fails (exit 3) moves every file it wrote into DIR/failed/,
//    beside DIR/failed/FAILED saying why: DIR then holds no result.
#include <filesystem>
#include <functional>
#include <string>

namespace femxdem::cli {

// Checks, writing nothing, that `dir` can become an output folder: not an
// existing file, and the folder or its nearest existing parent writable.
// InputError naming `option` otherwise.
void check_output_folder(const std::filesystem::path& dir, const std::string& option = "--out");
// The same for an output file (its folder must exist; the path must be absent
// or a regular file: not a folder, FIFO, device, socket or symlink).
void check_output_file(const std::filesystem::path& file, const std::string& option);
// For `femxdem run`: every file of `dir` that the run would write (its names
// below, INCOMPLETE, their temporaries) and its subfolders vtk/, ve/, ... must
// be absent or of their kind (a regular file, a real folder): a FIFO, a device
// or a symlink in their place would be replaced by the atomic writers or
// written through. InputError naming the first one otherwise.
void check_run_outputs(const std::filesystem::path& dir, const std::string& option = "--out");
// Whether `file` is (or would be) one of the files a run writes in `dir`:
// a name of run_files() in its folder, INCOMPLETE, or anything in failed/.
bool is_run_file(const std::filesystem::path& dir, const std::filesystem::path& file);
// For `femxdem render`: OUT/frames/ absent or a folder, and no
// render_stepNNNNNN.png there that is not a regular file.
void check_render_outputs(const std::filesystem::path& out);

// DIR/INCOMPLETE while a run writes DIR; DIR/failed/FAILED after it failed.
inline constexpr const char* kIncompleteMarker = "INCOMPLETE";
inline constexpr const char* kFailedFolder = "failed";
inline constexpr const char* kFailedMarker = "FAILED";

class RunFolder {
 public:
  enum class Start {
    Fresh,            // a new run: an earlier run's files are removed
    ResumeHere,       // continuing in the checkpoint's folder: its files are kept
    ResumeElsewhere,  // continuing in another folder: cleared as Fresh, but failed/
                      // (maybe the checkpoint's folder) is kept until the run succeeds
  };
  // Creates and locks the folder, clears it as `start` says, writes
  // INCOMPLETE. InputError (nothing removed) if it cannot be created or
  // another run holds it.
  RunFolder(std::filesystem::path dir, Start start, const std::string& scene_name);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // Runs `body`; on success removes INCOMPLETE and an older failed/. If it
  // throws, the run's files go to failed/ (FAILED holds the message) and the
  // exception goes on.
  int run(const std::function<int()>& body);
  const std::filesystem::path& dir() const { return dir_; }

 private:
  void fail(const std::string& why) noexcept;
  std::filesystem::path dir_;
  std::string scene_;
  bool keep_failed_ = false;  // ResumeElsewhere: failed/ may hold the checkpoint resumed from
  int lock_fd_ = -1;
};

// The files of `dir` that a run writes (paths relative to `dir`, existing
// ones only): the CSV, JSON, PVD and checkpoint files, vtk/ steps, ve/ and
// snapshots/ VE files, frames/ of --frames, temporaries of the atomic writers.
std::vector<std::filesystem::path> run_files(const std::filesystem::path& dir);

}  // namespace femxdem::cli
