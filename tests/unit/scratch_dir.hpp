#pragma once
// A fresh, empty folder for a test's files: TMP/<prefix>_<pid>/<name>,
// emptied first (the process id keeps concurrent test processes apart).
#include <unistd.h>

#include <filesystem>
#include <string>

namespace femxdem_test {

inline std::string scratch_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

}  // namespace femxdem_test
