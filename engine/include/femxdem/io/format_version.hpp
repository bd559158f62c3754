#pragma once
// The version check every file femxdem reads back makes (checkpoints, the
// record journals and the layouts of their records): a format names the
// versions this build keeps a reader for, so that a committed run written by
// an older build is read as it is (migrated when read, not rerun), and a
// file from a newer build, or one older than any reader kept, is refused
// with the file, the version and what to do named (docs/architecture.md,
// "Files a run writes and their versions").
#include <cstdint>
#include <string>

namespace femxdem {

// The versions of one byte format this build reads: each of oldest..newest
// has a reader; newest is the one it writes.
struct FormatVersions {
  const char* what;  // the format in messages: "steps.bin record layout"
  std::uint32_t oldest;
  std::uint32_t newest;
  bool reads(std::uint32_t v) const { return v >= oldest && v <= newest; }
};

// Why `version` cannot be read ("" if it can): newer than this build reads
// (written by a newer femxdem) or older than any reader kept.
std::string format_version_problem(const FormatVersions& f, std::uint32_t version);
// InputError "<path>: <the problem>" unless f reads `version`.
void check_format_version(const std::string& path, const FormatVersions& f, std::uint32_t version);

}  // namespace femxdem
