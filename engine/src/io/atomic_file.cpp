#include "femxdem/io/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "femxdem/error.hpp"

namespace femxdem {

std::string non_regular_kind(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // symlink_status: a symlink is one, whatever it points to.
  switch (fs::symlink_status(path, ec).type()) {
    case fs::file_type::not_found:
    case fs::file_type::none:
    case fs::file_type::regular:
      return "";
    case fs::file_type::symlink:
      return "a symlink";
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "of an unknown kind";
  }
}

void refuse_non_regular_output(const std::string& path, const std::string& what) {
  const std::string kind = non_regular_kind(path);
  if (kind.empty()) return;
  throw InputError((what.empty() ? "" : what + " ") + path + ": exists and is " + kind +
                   ", not a regular file; femxdem writes an output whole and renames it into "
                   "place, which would replace it: give a path that is absent or a regular file");
}

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp" + std::to_string(::getpid())) {
  refuse_non_regular_output(path_);
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError("cannot write " + path_ + " (is the folder writable?)");
  out_.precision(17);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_)
    throw OutputError("failed while writing " + path_ + " (disk full or file-size limit?)");
  out_.close();
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw OutputError("cannot rename " + tmp_ + " to " + path_ + ": " + ec.message());
  committed_ = true;
}

}  // namespace femxdem
