// The replay files' record layouts (run/ve_paths.hpp).
#include "femxdem/run/ve_paths.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "femxdem/dem/state_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/io/record_journal.hpp"

namespace femxdem {
namespace {

namespace fs = std::filesystem;

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string file_in(const std::string& dir, const char* name) {
  return (fs::path(dir) / name).string();
}

// The journal at `path`, of this kind and scene; InputError otherwise.
JournalContents read_scene_journal(const std::string& path, const char* kind,
                                   std::uint64_t fingerprint) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path + ": " + (fs::exists(path, ec) ? "not a file" : "missing") +
                     " (written by femxdem run for DEM macro scenes; docs/replay.md)");
  JournalContents j = read_journal(path, kind);
  if (j.fingerprint != fingerprint)
    throw InputError(path + ": written for another scene (fingerprint " + hex(j.fingerprint) +
                     ", this scene's is " + hex(fingerprint) +
                     "); give the run's scene file and its --set overrides");
  return j;
}

VePathsHeader decode_header(const std::string& bytes, const std::string& where) {
  CheckpointReader r(bytes.data(), bytes.size(), where);
  r.section("VPHD");
  const std::uint32_t layout = r.u32();
  if (!kVePathsLayouts.reads(layout)) r.fail(format_version_problem(kVePathsLayouts, layout));
  VePathsHeader h;
  h.scene = r.str();
  r.pod_vector(h.weak);
  h.start_hash = r.u64();
  if (!r.at_end()) r.fail("corrupt header record (trailing bytes)");
  return h;
}

void decode_step(const std::string& bytes, std::size_t points, int expected_nominal,
                 const std::string& where, std::vector<VePathsSubstep>& out) {
  CheckpointReader r(bytes.data(), bytes.size(), where);
  r.section("VPST");
  const std::uint32_t nominal = r.u32();
  if (nominal != static_cast<std::uint32_t>(expected_nominal))
    r.fail("corrupt record: nominal step " + std::to_string(nominal) + " where step " +
           std::to_string(expected_nominal) + " was expected");
  const std::uint32_t count = r.u32();
  for (std::uint32_t k = 0; k < count; ++k) {
    VePathsSubstep s;
    const std::int64_t step = r.i64();
    const int previous = out.empty() ? 0 : out.back().step;
    if (step != previous + 1)
      r.fail("corrupt record: committed step " + std::to_string(step) + " after step " +
             std::to_string(previous));
    s.nominal = expected_nominal;
    s.step = static_cast<int>(step);
    s.eps11 = r.f64();
    s.begin.reserve(points + 1);
    s.begin.push_back(0);
    for (std::size_t p = 0; p < points; ++p) {
      const std::uint32_t m = r.u32();
      // 0: the commit was answered by the elastic operator (material.elastic_skip):
      // the committed VE did not change, the point's next DEM call applies it.
      if (m > r.remaining() / (4 * sizeof(double)))
        r.fail("corrupt record: " + std::to_string(m) + " increments for point " +
               std::to_string(p) + " of step " + std::to_string(step));
      for (std::uint32_t i = 0; i < m; ++i) {
        Mat2 dF;
        r.matrix(dF);
        s.increments.push_back(dF);
      }
      s.begin.push_back(static_cast<std::uint32_t>(s.increments.size()));
    }
    out.push_back(std::move(s));
  }
  if (!r.at_end()) r.fail("corrupt record (trailing bytes)");
}

}  // namespace

std::string ve_paths_header_record(const VePathsHeader& h) {
  CheckpointWriter w;
  w.section("VPHD");
  w.u32(kVePathsLayout);
  w.str(h.scene);
  w.pod_vector(h.weak);
  w.u64(h.start_hash);
  return w.bytes();
}

std::string ve_paths_step_record(int nominal_step, const std::vector<int>& steps,
                                 const std::vector<double>& eps11,
                                 const std::vector<std::vector<VePath>>& substeps) {
  CheckpointWriter w;
  w.section("VPST");
  w.u32(static_cast<std::uint32_t>(nominal_step));
  w.u32(static_cast<std::uint32_t>(substeps.size()));
  for (std::size_t k = 0; k < substeps.size(); ++k) {
    w.i64(steps[k]);
    w.f64(eps11[k]);
    for (const VePath& path : substeps[k]) {
      w.u32(static_cast<std::uint32_t>(path.size()));
      for (const Mat2& dF : path) w.matrix(dF);
    }
  }
  return w.bytes();
}

std::uint64_t ve_start_hash(const dem::VeState& prepared) {
  CheckpointWriter w;
  dem::save_ve_state(w, prepared);
  return fnv1a64(w.bytes().data(), w.bytes().size());
}

std::vector<int> VePathsLog::steps() const {
  std::vector<int> out{0};
  for (const VePathsSubstep& s : substeps) out.push_back(s.step);
  return out;
}

VePathsLog ve_paths_log(const VePathsHeader& h) {
  VePathsLog log;
  log.header = decode_header(ve_paths_header_record(h), "VE paths header (in memory)");
  return log;
}

void append_ve_paths_record(VePathsLog& log, const std::string& record, const std::string& where) {
  decode_step(record, log.points(), log.nominal_steps + 1, where, log.substeps);
  ++log.nominal_steps;
}

void truncate_ve_paths(VePathsLog& log, int nominal_steps) {
  if (nominal_steps < 0 || nominal_steps > log.nominal_steps)
    throw InputError("VE paths: cannot go back to step " + std::to_string(nominal_steps) +
                     ", the log holds steps 0 to " + std::to_string(log.nominal_steps));
  std::erase_if(log.substeps, [&](const VePathsSubstep& s) { return s.nominal > nominal_steps; });
  log.nominal_steps = nominal_steps;
}

VePathsLog read_ve_paths(const std::string& dir, std::uint64_t fingerprint) {
  const std::string path = file_in(dir, kVePathsFile);
  const bool may_be_torn = journal_may_be_torn(dir);  // before reading (record_journal.hpp)
  const JournalContents j = read_scene_journal(path, kVePathsKind, fingerprint);
  refuse_damaged_journal(j, path, may_be_torn);
  if (j.records.empty())
    throw InputError(path + ": no header record (the run was killed as it started)");
  VePathsLog log;
  log.header = decode_header(j.records[0], path + " (header)");
  for (std::size_t n = 1; n < j.records.size(); ++n)
    append_ve_paths_record(log, j.records[n], path + " (record " + std::to_string(n) + ")");
  log.torn_tail = j.torn_tail;
  return log;
}

void write_ve_start(const std::string& dir, std::uint64_t fingerprint,
                    const dem::VeState& prepared) {
  const std::string path = file_in(dir, kVeStartFile);
  refuse_non_regular_output(path);  // the rename below would replace it
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::error_code ec;
  try {
    CheckpointWriter w;
    w.section("VSHD");
    w.u32(kVeStartLayouts.newest);
    dem::save_ve_state(w, prepared);
    JournalWriter out(tmp, kVeStartKind, fingerprint);
    out.append(w.bytes());
  } catch (...) {  // a disk full: no temporary left behind
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw OutputError(path + ": cannot write (" + ec.message() + ")");
  }
}

bool read_ve_start(const std::string& dir, std::uint64_t fingerprint, dem::VeState& prepared) {
  const std::string path = file_in(dir, kVeStartFile);
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  const JournalContents j = read_scene_journal(path, kVeStartKind, fingerprint);
  if (j.records.size() != 1)
    throw InputError(path + ": holds " + std::to_string(j.records.size()) +
                     " whole records, not the one prepared VE");
  CheckpointReader r(j.records[0].data(), j.records[0].size(), path);
  // Layout 1 has no header: its record starts with the VE's own "VEST".
  const std::uint32_t layout = r.optional_section("VSHD") ? r.u32() : 1;
  if (!kVeStartLayouts.reads(layout)) r.fail(format_version_problem(kVeStartLayouts, layout));
  dem::load_ve_state(r, prepared);
  if (!r.at_end()) r.fail("trailing bytes after the prepared VE");
  return true;
}

}  // namespace femxdem
