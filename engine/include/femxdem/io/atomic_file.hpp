#pragma once
// Output that appears whole or not at all: written under a temporary name
// in the same folder and renamed on commit(). If the writer is destroyed
// without commit() (an error was thrown), the temporary file is removed.
#include <fstream>
#include <string>

namespace femxdem {

// Refuses (InputError naming `path`) an output path that exists and is not
// a regular file: a FIFO, a device, a socket, a folder or a symlink. The
// writers replace their file by renaming a temporary over it, which would
// turn a FIFO or /dev/null into a regular file and replace a symlink
// instead of writing its target (docs/reliability.md, output paths).
// `what` prefixes the message ("--out", "--newton-log"); empty: the path alone.
void refuse_non_regular_output(const std::string& path, const std::string& what = "");
// What `path` is, for messages: "a FIFO", "a symlink", ...; "" if it is absent
// or a regular file.
std::string non_regular_kind(const std::string& path);

class AtomicFile {
 public:
  // InputError if `path` exists and is not a regular file (above).
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  void commit();  // throws OutputError if the file could not be written or renamed

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace femxdem
