// Checkpoint files of a macro run: the BiaxialRun payload and the material state.
#include "femxdem/run/checkpoint.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "femxdem/dem/state.hpp"
#include "femxdem/dem/ve_source.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/io/checkpoint_values.hpp"
#include "femxdem/io/format_version.hpp"
#include "run/checkpoint_checks.hpp"

namespace femxdem {

namespace {

constexpr std::size_t kHeaderSize = 8 + 4 + 8 + 8;
constexpr std::size_t kTrailerSize = 8;

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

// ---------------------------------------------------------------- the run

namespace {

void save_record(CheckpointWriter& w, const fem::MacroRecord& m) {
#define FEMXDEM_SAVE_FIELD(type, name, column, init, unit, doc) put_value(w, m.name);
  FEMXDEM_MACRO_RECORD_FIELDS(FEMXDEM_SAVE_FIELD)
#undef FEMXDEM_SAVE_FIELD
}

fem::MacroRecord load_record(CheckpointReader& r) {
  fem::MacroRecord m;
#define FEMXDEM_LOAD_FIELD(type, name, column, init, unit, doc) get_value(r, m.name);
  FEMXDEM_MACRO_RECORD_FIELDS(FEMXDEM_LOAD_FIELD)
#undef FEMXDEM_LOAD_FIELD
  return m;
}

void save_series(CheckpointWriter& w, const std::vector<std::pair<double, std::string>>& s) {
  w.u64(s.size());
  for (const auto& [eps, file] : s) {
    w.f64(eps);
    w.str(file);
  }
}

void load_series(CheckpointReader& r, std::vector<std::pair<double, std::string>>& s) {
  const std::uint64_t n = r.u64();
  if (n > r.remaining() / 16) r.fail("corrupt payload (output series too long)");
  s.clear();
  for (std::uint64_t k = 0; k < n; ++k) {
    const double eps = r.f64();
    s.emplace_back(eps, r.str());
  }
}

}  // namespace

std::string checkpoint_payload(const std::string& scene_name, const fem::BiaxialRun& run,
                               const fem::Material& material) {
  CheckpointWriter w;
  w.section("META");
  w.str(scene_name);
  w.i32(run.fem.step);
  w.str(material.name());

  w.section("RUN_");
  w.i32(run.nominal_steps_done);
  w.i32(run.nominal_steps_total);
  w.i32(run.peak_step);
  w.f64(run.area0);

  const fem::FemState& f = run.fem;
  w.section("FEMS");
  w.i32(f.step);
  w.matrices(f.x);
  w.vector(f.u);
  w.vector(f.du_last);
  w.matrices(f.sigma);
  w.matrices(f.dF_last);
  w.matrices(f.dsigma_last);
  w.vector(f.residual);
  w.matrices(f.geometry.dNdX);
  w.pod_vector(f.geometry.dV);
  w.matrices(f.geometry.x);
  // macro.regularisation "second_gradient": the committed [v | λ]. Only when
  // there is a second gradient, so a classical run writes the same bytes
  // (and checkpoints without the section still load).
  if (f.sg.size() > 0) {
    w.section("SGRD");
    w.vector(f.sg);
  }

  const fem::TangentState& t = run.tangent;
  w.section("TANG");
  w.boolean(t.frozen);
  w.matrices(t.aeo);
  w.matrices(t.hardening_sum);
  w.i64(t.hardening_count);
  w.matrices(t.attempt_sum);
  w.i64(t.attempt_count);
  w.f64(t.q_max);
  w.i64(t.steps_below);
  w.matrices(t.pending_sum);
  w.i64(t.pending_count);
  w.f64(t.frozen_level);

  w.section("HIST");
  w.u64(run.history.size());
  for (const fem::MacroRecord& m : run.history) save_record(w, m);

  w.section("OUTP");
  w.str(run.output.gauss_rows);
  save_series(w, run.output.mesh_series);
  save_series(w, run.output.gauss_series);
  w.i32(run.output.last_output);
  // macro.output.bifurcation: what acoustic_det is normalised by. Only when
  // there is one, so a run without the indicator writes the same bytes.
  if (!run.output.acoustic_reference.empty()) {
    w.section("ACOU");
    w.pod_vector(run.output.acoustic_reference);
  }

  w.section("MATL");
  material.save(w);
  w.section("END_");
  return w.bytes();
}

void write_checkpoint(const std::string& path, std::uint64_t fingerprint,
                      const std::string& scene_name, const fem::BiaxialRun& run,
                      const fem::Material& material) {
  const std::string payload = checkpoint_payload(scene_name, run, material);
  CheckpointWriter w;
  w.raw(kCheckpointMagic, 8);
  w.u32(kCheckpointVersion);
  w.u64(fingerprint);
  w.u64(payload.size());
  w.raw(payload.data(), payload.size());
  const std::uint64_t sum = fnv1a64(w.bytes().data(), w.bytes().size());
  w.u64(sum);
  AtomicFile file(path);
  file.stream().write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
  file.commit();
}

// No reader of versions 1 and 2 is kept: a checkpoint resumes a run, it is
// not the run's record (io/checkpoint_format.hpp says what each added).
constexpr FormatVersions kCheckpointFormat{"checkpoint format", kCheckpointVersion,
                                           kCheckpointVersion};

CheckpointFile read_checkpoint(const std::string& path, std::uint64_t expected_fingerprint,
                               const std::string& expected_scene_name) {
  const std::string where = "checkpoint " + path;
  auto refuse = [&](const std::string& why) -> InputError {
    return InputError(where + ": " + why);
  };
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw refuse(std::string("is ") +
                 (std::filesystem::is_directory(status) ? "a folder" : "not a regular file") +
                 ", not a checkpoint file (give OUT/checkpoint.bin)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw refuse("cannot open the file (no such file, or not readable)");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw refuse("read error");
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kCheckpointMagic, 8) != 0)
    throw refuse("not a femxdem checkpoint (bad magic)");
  if (bytes.size() < kHeaderSize + kTrailerSize)
    throw refuse("truncated (" + std::to_string(bytes.size()) + " bytes, shorter than the header)");
  CheckpointReader head(bytes.data() + 8, kHeaderSize - 8, where);
  const std::uint32_t version = head.u32();
  const std::uint64_t fingerprint = head.u64();
  const std::uint64_t payload_size = head.u64();
  if (!kCheckpointFormat.reads(version))
    throw refuse(format_version_problem(kCheckpointFormat, version));
  // Compared without adding to payload_size: a forged 2^64 − 16 would wrap.
  const std::uint64_t room = bytes.size() - kHeaderSize - kTrailerSize;
  if (payload_size != room) {
    const std::string says =
        payload_size > room ? "a payload of " + std::to_string(payload_size) + " bytes"
                            : std::to_string(kHeaderSize + payload_size + kTrailerSize) + " bytes";
    throw refuse((payload_size > room ? "truncated (" : "trailing bytes (") +
                 std::to_string(bytes.size()) + " bytes, the header says " + says + ")");
  }
  std::uint64_t stored_sum;
  std::memcpy(&stored_sum, bytes.data() + kHeaderSize + payload_size, 8);
  const std::uint64_t sum = fnv1a64(bytes.data(), kHeaderSize + payload_size);
  if (sum != stored_sum)
    throw refuse("checksum mismatch (stored " + hex(stored_sum) + ", computed " + hex(sum) +
                 "): the file is corrupt");
  CheckpointFile out;
  out.path = path;
  out.fingerprint = fingerprint;
  out.payload.assign(bytes, kHeaderSize, payload_size);
  CheckpointReader r(out.payload.data(), out.payload.size(), where);
  r.section("META");
  out.scene_name = r.str();
  out.step = r.i32();
  if (fingerprint != expected_fingerprint)
    throw refuse("written for another scene ('" + out.scene_name + "', fingerprint " +
                 hex(fingerprint) + "), not for this one ('" + expected_scene_name +
                 "', fingerprint " + hex(expected_fingerprint) +
                 "); resume with the same scene file and the same --set overrides");
  return out;
}

void restore_checkpoint(const CheckpointFile& file, fem::BiaxialRun& run, fem::Material& material) {
  CheckpointReader r(file.payload.data(), file.payload.size(), "checkpoint " + file.path);
  r.section("META");
  r.str();
  r.i32();
  const std::string mat = r.str();
  if (mat != material.name())
    r.fail("holds material '" + mat + "', the scene has '" + material.name() + "'");

  r.section("RUN_");
  const int done = r.i32(), total = r.i32(), peak = r.i32();
  const double area0 = r.f64();
  if (total != run.nominal_steps_total || std::memcmp(&area0, &run.area0, sizeof area0) != 0)
    r.fail("does not match the scene's problem (steps or mesh differ)");
  if (done < 0 || done > total) r.fail("corrupt payload (nominal steps done out of range)");

  fem::FemState f;
  r.section("FEMS");
  f.step = r.i32();
  r.matrices(f.x);
  r.vector(f.u);
  r.vector(f.du_last);
  r.matrices(f.sigma);
  r.matrices(f.dF_last);
  r.matrices(f.dsigma_last);
  r.vector(f.residual);
  r.matrices(f.geometry.dNdX);
  r.pod_vector(f.geometry.dV);
  r.matrices(f.geometry.x);
  const std::size_t nodes = run.fem.x.size(), points = run.fem.sigma.size();
  const Eigen::Index dofs = run.fem.u.size();
  if (f.x.size() != nodes || f.u.size() != dofs || f.du_last.size() != dofs ||
      f.residual.size() != dofs || f.sigma.size() != points || f.dF_last.size() != points ||
      f.dsigma_last.size() != points || f.geometry.dNdX.size() != points ||
      f.geometry.dV.size() != points || f.geometry.x.size() != points)
    r.fail("does not match the scene's mesh (array sizes differ)");
  if (r.optional_section("SGRD")) r.vector(f.sg);
  if (f.sg.size() != run.fem.sg.size())
    r.fail(run.fem.sg.size() > 0
               ? "has no second-gradient state, the scene sets macro.regularisation "
                 "\"second_gradient\" (or its mesh differs)"
               : "holds a second-gradient state, the scene's macro.regularisation is \"none\"");

  fem::TangentState t;
  r.section("TANG");
  t.frozen = r.boolean();
  r.matrices(t.aeo);
  r.matrices(t.hardening_sum);
  t.hardening_count = r.i64();
  r.matrices(t.attempt_sum);
  t.attempt_count = r.i64();
  t.q_max = r.f64();
  t.steps_below = static_cast<int>(r.i64());
  r.matrices(t.pending_sum);
  t.pending_count = r.i64();
  t.frozen_level = r.f64();
  if (t.hardening_sum.size() != run.tangent.hardening_sum.size() ||
      t.attempt_sum.size() != run.tangent.attempt_sum.size() ||
      t.pending_sum.size() != run.tangent.pending_sum.size() ||
      (t.frozen && t.aeo.size() != points))
    r.fail("does not match the scene's mesh (tangent state sizes differ)");

  r.section("HIST");
  const std::uint64_t rows = r.u64();
  if (rows > r.remaining()) r.fail("corrupt payload (history too long)");
  std::vector<fem::MacroRecord> history;
  for (std::uint64_t k = 0; k < rows; ++k) history.push_back(load_record(r));

  fem::BiaxialOutputLog log;
  r.section("OUTP");
  log.gauss_rows = r.str();
  load_series(r, log.mesh_series);
  load_series(r, log.gauss_series);
  log.last_output = r.i32();
  if (r.optional_section("ACOU")) {
    r.pod_vector(log.acoustic_reference);
    if (log.acoustic_reference.size() != static_cast<std::size_t>(run.problem.mesh.gauss_count()))
      r.fail("does not match the scene's mesh (acoustic_det references for " +
             std::to_string(log.acoustic_reference.size()) + " points)");
  }

  r.section("MATL");
  material.load(r);
  // load_ve_state is bit-exact whatever the values; a run needs sane ones.
  if (const dem::VeSource* dem = material.ve_source())
    for (int p = 0; p < run.problem.mesh.gauss_count(); ++p) check_ve_state(dem->committed(p), r);
  r.section("END_");
  if (!r.at_end()) r.fail("corrupt payload (bytes after the end section)");

  run.nominal_steps_done = done;
  run.peak_step = peak;
  run.fem = std::move(f);
  run.tangent = std::move(t);
  run.history = std::move(history);
  run.output = std::move(log);
  check_restored_run(run, r);  // values, counters, file names (checkpoint_checks.hpp)
}

}  // namespace femxdem
