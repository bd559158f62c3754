#include "femxdem/io/format_version.hpp"

#include "femxdem/error.hpp"

namespace femxdem {

std::string format_version_problem(const FormatVersions& f, std::uint32_t version) {
  if (f.reads(version)) return {};
  const std::string range = f.oldest == f.newest ? "version " + std::to_string(f.newest)
                                                 : "versions " + std::to_string(f.oldest) + " to " +
                                                       std::to_string(f.newest);
  const std::string head = std::string(f.what) + " version " + std::to_string(version);
  if (version > f.newest)
    return head + " is newer than this femxdem reads (" + range +
           "): the file was written by a newer femxdem; open it with that one";
  return head + " is older than this femxdem reads (" + range +
         "): no reader of it is kept; rerun the scene to write it again";
}

void check_format_version(const std::string& path, const FormatVersions& f, std::uint32_t version) {
  const std::string problem = format_version_problem(f, version);
  if (!problem.empty()) throw InputError(path + ": " + problem);
}

}  // namespace femxdem
