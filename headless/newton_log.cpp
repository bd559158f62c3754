#include "newton_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"

namespace femxdem::cli {

namespace {
// reason: fem::failure_kind_name of an attempt that did not converge, on its last row.
constexpr const char* kHeader =
    "step,attempt,fraction,iteration,operator,force_ratio,disp_ratio,disp_error,outcome,reason,"
    "ve_calls,dem_steps,wall_s";

// A file with something in it (a header at least), which an append continues.
bool has_rows(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0;
}
// A resume continues the log of the run it resumes: the rows of sub-steps
// after `substeps` (the checkpoint's) were written by the run that went on
// past the checkpoint before it was killed, and are computed again now, so
// they go; the attempts go on being numbered from the last one kept.
// Rewritten whole (AtomicFile): a kill meanwhile leaves the old log.
int keep_rows_up_to(const std::string& path, int substeps) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header (check_append has read it)
  AtomicFile kept(path);
  kept.stream() << line << '\n';
  int attempt = 0;
  while (std::getline(in, line)) {
    // step,attempt,...: a row that does not parse (a torn last line) is dropped.
    int step = 0, a = 0;
    if (std::sscanf(line.c_str(), "%d,%d,", &step, &a) != 2 || step > substeps) continue;
    kept.stream() << line << '\n';
    attempt = std::max(attempt, a);
  }
  kept.commit();
  return attempt;
}
}  // namespace

void NewtonLog::check_append(const std::string& path) {
  if (!has_rows(path)) return;
  // Rows of another layout after these would make the file unreadable.
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  if (first != kHeader)
    throw OutputError("--newton-log " + path +
                      ": its columns are those of another femxdem version (header \"" + first +
                      "\"); name a new file to resume into");
}

NewtonLog::NewtonLog(const std::string& path, bool append, int substeps) {
  if (path.empty()) return;
  const bool header = !append || !has_rows(path);
  if (!header) {
    check_append(path);
    attempt_ = keep_rows_up_to(path, substeps);
  }
  file_.reset(std::fopen(path.c_str(), append ? "a" : "w"));
  if (!file_)
    throw OutputError("--newton-log " + path + ": cannot open (" + std::strerror(errno) + ")");
  if (header) std::fprintf(file_.get(), "%s\n", kHeader);
}

void NewtonLog::attach(fem::BiaxialRun& run) {
  if (!file_) return;
  std::FILE* f = file_.get();
  const fem::BiaxialRun* r = &run;
  run.on_attempt = [this, f, r](const fem::StepReport& rep, double fraction,
                                fem::AttemptOutcome o) {
    const char* outcome = fem::attempt_outcome_name(o, rep.converged);
    const char* reason = fem::failure_kind_name(rep.failure_kind);
    ++attempt_;
    // The attempt belongs to the sub-step after the committed ones so far.
    const int step = r->fem.step + 1;
    for (std::size_t k = 0; k < rep.history.size(); ++k) {
      const fem::IterationNorms& it = rep.history[k];
      const bool last = k + 1 == rep.history.size();
      std::fprintf(f, "%d,%d,%.6g,%zu,%s,%.6g,%.6g,%.6g,%s,%s,%lld,%lld,%.6g\n", step, attempt_,
                   fraction, k + 1,
                   it.restart     ? "restart"
                   : it.refreshed ? "cto_refresh"
                                  : fem::operator_name(it.op),
                   it.force_ratio, it.disp_ratio, it.disp_error,
                   it.returned ? "taken_back"
                   : last      ? outcome
                               : "",
                   it.returned && it.material_failed ? "material_error"
                   : last && !it.returned            ? reason
                                                     : "",
                   static_cast<long long>(it.ve_calls), static_cast<long long>(it.dem_steps),
                   it.wall_s);
    }
    // An attempt whose last iterate was taken back (or that has none) ends
    // on a row of its own: no norms, the outcome.
    if (rep.history.empty() || rep.history.back().returned)
      std::fprintf(f, "%d,%d,%.6g,%zu,,,,,%s,%s,,,\n", step, attempt_, fraction, rep.history.size(),
                   outcome, reason);
    std::fflush(f);
  };
}

}  // namespace femxdem::cli
