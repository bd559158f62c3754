#include "run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <regex>

#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"

namespace femxdem::cli {

namespace fs = std::filesystem;

namespace {

// Names a run writes, by folder ("" = the output folder itself). A
// temporary of the atomic writers is NAME.tmpPID.
struct OwnedNames {
  const char* folder;
  const char* pattern;
};
const OwnedNames kOwned[] = {
    {"",
     R"((macro|gauss|fabric)\.csv|ve\.csv|scene\.json|checkpoint\.bin|(mesh|gauss_points)\.pvd|)"
     R"(ve_(paths|start)\.bin|steps\.bin|branch\.json)"},
    {"vtk", R"((mesh|gauss)_[0-9]+\.vtu)"},
    {"ve", R"(index\.csv|ve_eps[0-9.]+_e[0-9]+_gp[0-9]\.txt)"},
    {"snapshots", R"(ve_eps[0-9.]+\.txt)"},
    {"frames", R"(frame_eps[0-9.]+\.png)"},
    // macro.output.keyframes_every, or `femxdem keyframes` after an earlier
    // run into the folder (whose keyframes a fresh run's paths would not match)
    {"ve_keyframes", R"(gp[0-9]+\.bin)"},
};

bool writable_folder(const fs::path& p) {
  return ::access(p.c_str(), W_OK | X_OK) == 0;
}

// Removes `dir` if it is an empty folder.
void remove_if_empty(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec) && fs::is_empty(dir, ec)) fs::remove(dir, ec);
}

std::string exception_message(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "unknown error";
  }
}

}  // namespace

std::vector<fs::path> run_files(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const OwnedNames& o : kOwned) {
    const std::regex name(std::string("(") + o.pattern + R"()(\.tmp[0-9]+)?)");
    const fs::path sub = dir / o.folder;
    std::error_code ec;
    for (fs::directory_iterator it(sub, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code type;
      if (!it->is_regular_file(type)) continue;
      const std::string n = it->path().filename().string();
      if (std::regex_match(n, name)) out.push_back(fs::path(o.folder) / n);
    }
  }
  return out;
}

void check_output_folder(const fs::path& dir, const std::string& option) {
  const std::string head = option + " " + dir.string() + ": ";
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(head + "exists and is not a folder");
    if (!writable_folder(dir)) throw InputError(head + "the folder is not writable");
    return;
  }
  // The nearest existing parent must be a folder we may create in.
  fs::path parent = fs::absolute(dir, ec).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec) && parent != parent.root_path())
    parent = parent.parent_path();
  if (!fs::is_directory(parent, ec))
    throw InputError(head + "cannot be created: " + parent.string() + " is not a folder");
  if (!writable_folder(parent))
    throw InputError(head + "cannot be created: " + parent.string() + " is not writable");
}

void check_output_file(const fs::path& file, const std::string& option) {
  const std::string head = option + " " + file.string() + ": ";
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(head + "is a folder, not a file");
  fs::path parent = file.parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw InputError(head + "its folder " + parent.string() + " does not exist");
  if (!writable_folder(parent))
    throw InputError(head + "its folder " + parent.string() + " is not writable");
  refuse_non_regular_output(file.string(), option);
  if (fs::exists(file, ec) && ::access(file.c_str(), W_OK) != 0)
    throw InputError(head + "exists and is not writable");
}

void check_run_outputs(const fs::path& dir, const std::string& option) {
  refuse_non_regular_output((dir / kIncompleteMarker).string(), option);
  for (const OwnedNames& o : kOwned) {
    const fs::path sub = dir / o.folder;
    if (*o.folder) {
      const std::string kind = non_regular_kind(sub.string());
      if (!kind.empty() && kind != "a folder")
        throw InputError(option + " " + dir.string() + ": " + sub.string() + " is " + kind +
                         ", not a folder; a run writes its " + o.folder +
                         "/ files there: remove it or choose another --out");
    }
    // The same names run_files() takes, of any kind: run_files() lists the
    // regular ones only, so a FIFO or symlink would be neither cleared nor refused.
    const std::regex name(std::string("(") + o.pattern + R"()(\.tmp[0-9]+)?)");
    std::error_code ec;
    for (fs::directory_iterator it(sub, ec), end; !ec && it != end; it.increment(ec))
      if (std::regex_match(it->path().filename().string(), name))
        refuse_non_regular_output(it->path().string(), option);
  }
}

bool is_run_file(const fs::path& dir, const fs::path& file) {
  std::error_code ec;
  fs::path parent = file.parent_path();
  if (parent.empty()) parent = ".";
  const auto same = [&](const fs::path& a, const fs::path& b) {
    return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
  };
  const std::string n = file.filename().string();
  if (same(parent, dir) && n == kIncompleteMarker) return true;
  // failed/ and anything below it (a failed run's files, FAILED).
  for (fs::path p = parent; !p.empty(); p = p.parent_path()) {
    if (same(p, dir / kFailedFolder)) return true;
    if (p == p.parent_path()) break;
  }
  for (const OwnedNames& o : kOwned) {
    const std::regex name(std::string("(") + o.pattern + R"()(\.tmp[0-9]+)?)");
    if (same(parent, dir / o.folder) && std::regex_match(n, name)) return true;
  }
  return false;
}

void check_render_outputs(const fs::path& out) {
  const fs::path frames = out / "frames";
  const std::string kind = non_regular_kind(frames.string());
  if (!kind.empty() && kind != "a folder")
    throw InputError("--out " + out.string() + ": " + frames.string() + " is " + kind +
                     ", not a folder; render writes its frame there");
  static const std::regex name(R"((render_step[0-9]+|frame-[0-9]+)\.png)");
  std::error_code ec;
  for (fs::directory_iterator it(frames, ec), end; !ec && it != end; it.increment(ec))
    if (std::regex_match(it->path().filename().string(), name))
      refuse_non_regular_output(it->path().string(), "--out");
}

RunFolder::RunFolder(fs::path dir, Start start, const std::string& scene_name)
    : dir_(std::move(dir)), scene_(scene_name), keep_failed_(start == Start::ResumeElsewhere) {
  const std::string head = "--out " + dir_.string() + ": ";
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(head + "cannot create the folder: " + ec.message());
  const fs::path marker = dir_ / kIncompleteMarker;
  lock_fd_ = ::open(marker.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw InputError(head + "cannot write in the folder: " + std::strerror(errno));
  // The lock dies with the process, so a killed run's marker does not block.
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError(head + "another femxdem run is writing into this folder (" + marker.string() +
                     " is locked); wait for it or choose another --out");
  }
  if (start == Start::ResumeHere) {
    // Only the temporaries of the killed process: its complete files are
    // rewritten identically as the run goes on.
    static const std::regex tmp(R"(.*\.tmp[0-9]+)");
    for (const fs::path& f : run_files(dir_))
      if (std::regex_match(f.filename().string(), tmp)) fs::remove(dir_ / f, ec);
  } else {
    for (const fs::path& f : run_files(dir_)) fs::remove(dir_ / f, ec);
    if (start == Start::Fresh) fs::remove_all(dir_ / kFailedFolder, ec);
    for (const OwnedNames& o : kOwned)
      if (*o.folder) remove_if_empty(dir_ / o.folder);
  }
  char text[256];
  std::snprintf(text, sizeof text,
                "femxdem run %s (pid %d) is writing this folder; until it ends, its files are "
                "not a result.\n",
                scene_.c_str(), static_cast<int>(::getpid()));
  if (::ftruncate(lock_fd_, 0) != 0 || ::write(lock_fd_, text, std::strlen(text)) < 0)
    throw InputError(head + "cannot write " + marker.string() + ": " + std::strerror(errno));
}

RunFolder::~RunFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

int RunFolder::run(const std::function<int()>& body) {
  int code = 0;
  try {
    code = body();
  } catch (...) {
    fail(exception_message(std::current_exception()));
    throw;
  }
  std::error_code ec;
  fs::remove_all(dir_ / kFailedFolder, ec);
  fs::remove(dir_ / kIncompleteMarker, ec);
  return code;
}

void RunFolder::fail(const std::string& why) noexcept {
  // Best effort: a failure while moving leaves the file where it is, and
  // the FAILED marker still says what happened.
  std::error_code ec;
  const fs::path failed = dir_ / kFailedFolder;
  if (!keep_failed_) fs::remove_all(failed, ec);  // else its files are replaced one by one
  fs::create_directories(failed, ec);
  // The temporaries of the atomic writers are partial writes, no output:
  // removed, which also frees the space FAILED needs after a disk full.
  static const std::regex tmp(R"(.*\.tmp[0-9]+)");
  for (const fs::path& f : run_files(dir_)) {
    if (std::regex_match(f.filename().string(), tmp)) {
      fs::remove(dir_ / f, ec);
      continue;
    }
    fs::create_directories(failed / f.parent_path(), ec);
    fs::rename(dir_ / f, failed / f, ec);
  }
  for (const OwnedNames& o : kOwned)
    if (*o.folder) remove_if_empty(dir_ / o.folder);
  // The reason first, alone: on a full disk a short first line may still fit.
  bool written = false;
  if (std::FILE* m = std::fopen((failed / kFailedMarker).c_str(), "w")) {
    written = std::fprintf(m, "femxdem run %s failed: %s\n", scene_.c_str(), why.c_str()) > 0 &&
              std::fflush(m) == 0;
    std::fprintf(m,
                 "\nThe files in this folder are what the run had written into %s before it "
                 "failed: partial outputs, not a result.\n",
                 dir_.string().c_str());
    written = std::fclose(m) == 0 && written;
  }
  if (!written)
    std::fprintf(stderr, "femxdem: warning: could not write %s: %s\n",
                 (failed / kFailedMarker).c_str(), std::strerror(errno));
  fs::remove(dir_ / kIncompleteMarker, ec);
}

}  // namespace femxdem::cli
