#pragma once
// Output that appears whole or not at all: written under a temporary name
// in the same folder and renamed on commit(). If the writer is destroyed
// without commit() (an error was thrown), the temporary file is removed.
#include <fstream>
#include <string>

namespace femxdem {

class AtomicFile {
 public:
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
