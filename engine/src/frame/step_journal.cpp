#include "femxdem/frame/step_journal.hpp"

#include <filesystem>

#include "femxdem/error.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "femxdem/io/checkpoint_values.hpp"
#include "femxdem/io/format_version.hpp"
#include "femxdem/io/record_journal.hpp"

namespace femxdem::frame {
namespace {

namespace fs = std::filesystem;
// Layout 2 (since 114122b) adds each attempt's reason; layout 1 journals (the
// committed docs/runs/cgm2 one among them) still open, their reasons empty,
// and a run resumed from one goes on writing layout 1, so that its records
// all read alike. Layout 3 adds each step's restart_force_ratio
// (newton.restart_check); older records read it as NaN.
constexpr FormatVersions kLayouts{"steps.bin record layout", 1, 3};
constexpr std::uint32_t kLayout = kLayouts.newest;

std::string path_in(const std::string& dir) {
  return (fs::path(dir) / kStepsFile).string();
}

void write_vec2s(CheckpointWriter& w, const std::vector<Vec2>& v) {
  w.matrices(v);
}
void write_strings(CheckpointWriter& w, const std::vector<std::string>& v) {
  w.u64(v.size());
  for (const auto& s : v) w.str(s);
}
// The fewest bytes a record of each kind takes (its counts are checked
// against the bytes left with them before anything is allocated).
constexpr std::size_t kMinString = 8;                            // its length
constexpr std::size_t kMinElement = 8 * 4;                       // 8 node indices
constexpr std::size_t kMinField = kMinString + 2 + 8;            // name, location, map, values
constexpr std::size_t kMinAttempt = 8 + kMinString + 8 + 8 + 8;  // without layout 2's reason

// The MacroRecord fields (fem/biaxial.hpp's table) a step record keeps of
// each history row, in record order: what the explorer's response curves
// draw. Their types come from the table; a field added here changes the
// record layout (raise kLayout with it, and read the older layout).
#define FEMXDEM_JOURNAL_HISTORY_FIELDS(X) X(eps11) X(q_over_sigma3) X(eps_v) X(converged)
#define FEMXDEM_JOURNAL_FIELD_BYTES(name) +value_bytes<decltype(fem::MacroRecord::name)>()
constexpr std::size_t kHistoryRow = 0 FEMXDEM_JOURNAL_HISTORY_FIELDS(FEMXDEM_JOURNAL_FIELD_BYTES);
#undef FEMXDEM_JOURNAL_FIELD_BYTES

std::vector<std::string> read_strings(CheckpointReader& r) {
  std::vector<std::string> v(r.count(kMinString));
  for (auto& s : v) s = r.str();
  return v;
}
void write_doubles(CheckpointWriter& w, const std::vector<double>& v) {
  w.pod_vector(v);
}
std::vector<double> read_doubles(CheckpointReader& r) {
  std::vector<double> v;
  r.pod_vector(v);
  return v;
}

std::string header_record(const RunSnapshot& s, const RunRecorder::StepZero& z) {
  CheckpointWriter w;
  w.section("STPH");
  w.u32(kLayout);
  w.str(s.scene);
  w.u64(s.elements.size());
  for (const auto& e : s.elements)
    for (std::int32_t n : e) w.i32(n);
  write_strings(w, s.field_keys);
  w.f64(s.sigma3);
  w.f64(s.tol_force);
  w.f64(s.tol_disp);
  w.i64(s.steps_total);
  w.boolean(s.has_ves());
  write_doubles(w, z.bonds);
  w.pod_vector(z.ve_step);
  std::vector<double> roses;
  if (z.normals)
    for (const ContactRose& r : *z.normals) roses.insert(roses.end(), r.begin(), r.end());
  write_doubles(w, roses);
  return w.bytes();
}

struct Header {
  RunRecorder::StepZero zero;
  bool has_ves = false;
  std::uint32_t layout = kLayout;
};

// Reads record 0 into s (what a snapshot holds of it) and returns the rest.
Header read_header(const std::string& bytes, const std::string& path, RunSnapshot& s) {
  CheckpointReader r(bytes.data(), bytes.size(), path);
  r.section("STPH");
  const std::uint32_t layout = r.u32();
  if (!kLayouts.reads(layout)) r.fail(format_version_problem(kLayouts, layout));
  s.scene = r.str();
  s.elements.resize(r.count(kMinElement));
  for (auto& e : s.elements)
    for (std::int32_t& n : e) n = r.i32();
  s.field_keys = read_strings(r);
  s.sigma3 = r.f64();
  s.tol_force = r.f64();
  s.tol_disp = r.f64();
  s.steps_total = r.i64();
  Header h;
  h.layout = layout;
  h.has_ves = r.boolean();
  h.zero.bonds = read_doubles(r);
  r.pod_vector(h.zero.ve_step);
  const std::vector<double> roses = read_doubles(r);
  if (h.has_ves) {
    auto rs = std::make_shared<std::vector<ContactRose>>(roses.size() / 36);
    for (std::size_t p = 0; p < rs->size(); ++p)
      std::copy(roses.begin() + static_cast<long>(36 * p),
                roses.begin() + static_cast<long>(36 * p + 36), (*rs)[p].begin());
    h.zero.normals = std::move(rs);
  }
  return h;
}

// The step's record: its StepRecord and the history rows since `rows`.
std::string step_record(const RunSnapshot& s, const std::vector<fem::MacroRecord>& history,
                        std::size_t rows, std::uint32_t layout) {
  const StepRecord& r = *s.history.back();
  CheckpointWriter w;
  w.section("STEP");
  w.i32(r.step);
  w.f64(r.eps11);
  write_doubles(w, r.values);
  write_vec2s(w, r.nodes);
  write_vec2s(w, r.gauss_points);
  w.u64(r.fields.size());
  for (const MacroField& f : r.fields) {
    w.str(f.name);
    w.u8(static_cast<std::uint8_t>(f.location));
    w.u8(static_cast<std::uint8_t>(f.map));
    write_doubles(w, f.values);
  }
  w.u64(r.history_rows);
  const StepSolver& v = r.solver;
  w.i32(v.substeps);
  w.i32(v.iterations);
  w.i32(v.cuts);
  w.boolean(v.converged);
  w.str(v.op);
  w.f64(v.wall_s);
  w.i64(v.ve_calls);
  if (layout >= 3) w.f64(v.restart_force_ratio);
  w.u64(v.attempts.size());
  for (const SolverAttempt& a : v.attempts) {
    w.f64(a.fraction);
    w.str(a.outcome);
    write_doubles(w, a.force_ratio);
    write_doubles(w, a.disp_ratio);
    write_strings(w, a.op);
    if (layout >= 2) w.str(a.reason);
  }
  // The history rows this step added (sub-steps included), as BiaxialRun keeps them.
  const std::size_t end = std::min(r.history_rows, history.size());
  w.u64(end - std::min(rows, end));
  for (std::size_t k = rows; k < end; ++k) {
#define FEMXDEM_PUT_HISTORY_FIELD(name) put_value(w, history[k].name);
    FEMXDEM_JOURNAL_HISTORY_FIELDS(FEMXDEM_PUT_HISTORY_FIELD)
#undef FEMXDEM_PUT_HISTORY_FIELD
  }
  return w.bytes();
}

// What a step record must be to be drawn: its arrays sized as the mesh of
// the header says, its node indices in range, its enums known. A journal with
// a valid checksum can still hold other values (forged, or written by a
// broken build): they are refused here, with the file named, rather than
// indexed out of range by whoever draws them (the explorer, render).
void check_step_record(const RunSnapshot& s, const StepRecord& rec, const StepRecord* first,
                       const CheckpointReader& r) {
  const std::string at = "step record " + std::to_string(rec.step) + ": ";
  const std::size_t nn = rec.nodes.size(), ngp = rec.gauss_points.size();
  if (first && (nn != first->nodes.size() || ngp != first->gauss_points.size()))
    r.fail(at + std::to_string(nn) + " nodes and " + std::to_string(ngp) +
           " Gauss points, the first step has " + std::to_string(first->nodes.size()) + " and " +
           std::to_string(first->gauss_points.size()));
  if (s.elements.empty() || ngp == 0 || ngp % s.elements.size() != 0)
    r.fail(at + std::to_string(ngp) + " Gauss points for " + std::to_string(s.elements.size()) +
           " elements (a positive multiple expected)");
  for (std::size_t e = 0; e < s.elements.size(); ++e)
    for (std::int32_t id : s.elements[e])
      if (id < 0 || static_cast<std::size_t>(id) >= nn)
        r.fail(at + "element " + std::to_string(e) + " refers to node " + std::to_string(id) +
               ", allowed 0.." + std::to_string(static_cast<std::int64_t>(nn) - 1));
  if (rec.values.size() != ngp * kPointColumns)
    r.fail(at + std::to_string(rec.values.size()) + " point values, expected " +
           std::to_string(ngp * kPointColumns) + " (" + std::to_string(kPointColumns) +
           " per Gauss point)");
  for (const MacroField& f : rec.fields) {
    if (f.location != FieldLocation::Node && f.location != FieldLocation::Gauss)
      r.fail(at + "field '" + f.name + "' has location " +
             std::to_string(static_cast<int>(f.location)) + ", allowed 0 (node) or 1 (Gauss)");
    if (static_cast<int>(f.map) > static_cast<int>(ColorMap::Grey))
      r.fail(at + "field '" + f.name + "' has colour map " +
             std::to_string(static_cast<int>(f.map)) + ", allowed 0..2");
    const std::size_t want = f.location == FieldLocation::Node ? nn : ngp;
    if (!f.values.empty() && f.values.size() != want)
      r.fail(at + "field '" + f.name + "' has " + std::to_string(f.values.size()) +
             " values, expected " + std::to_string(want) +
             (f.location == FieldLocation::Node ? " (one per node)" : " (one per Gauss point)"));
  }
}

}  // namespace

StepJournalWriter::StepJournalWriter(std::string dir, std::uint64_t fingerprint)
    : dir_(std::move(dir)), fingerprint_(fingerprint), layout_(kLayout) {}

StepJournalWriter::~StepJournalWriter() = default;

RunRecorder::StepZero StepJournalWriter::resume(const std::string& from_dir,
                                                std::uint64_t from_fingerprint, int steps) {
  resumed_ = true;
  const std::string path = path_in(from_dir);
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    note_ = path + " is missing (a run of an earlier femxdem): this run writes no steps.bin, " +
            "femxdem-explorer --open cannot show it";
    off_ = true;
    return {};
  }
  JournalContents j = read_journal(path, kStepsKind);
  if (j.fingerprint != from_fingerprint)
    throw InputError("--resume: " + path + " is a steps journal of another scene");
  const auto keep = static_cast<std::size_t>(steps) + 2;  // the header, steps 0 … steps
  if (j.records.size() < keep)
    throw InputError("--resume: " + path + " holds " + std::to_string(j.records.size()) +
                     " records, the checkpoint needs " + std::to_string(keep));
  j.records.resize(keep);
  kept_ = std::move(j.records);
  RunSnapshot unused;
  const Header h = read_header(kept_[0], path, unused);
  layout_ = h.layout;
  return h.zero;
}

void StepJournalWriter::start(const RunSnapshot& s, const RunRecorder& recorder,
                              const std::vector<fem::MacroRecord>& history) {
  if (off_) return;
  journal_ = std::make_unique<JournalWriter>(path_in(dir_), kStepsKind, fingerprint_);
  if (!resumed_) {
    journal_->append(header_record(s, recorder.step_zero()));
    journal_->append(step_record(s, history, 0, layout_));
  } else {
    for (const std::string& rec : kept_) journal_->append(rec);
    kept_.clear();
  }
  rows_ = s.history.back()->history_rows;
}

void StepJournalWriter::append(const RunSnapshot& s, const std::vector<fem::MacroRecord>& history) {
  if (!journal_) return;
  journal_->append(step_record(s, history, rows_, layout_));
  rows_ = s.history.back()->history_rows;
}

RunSnapshot read_step_journal(const std::string& dir, std::uint64_t fingerprint) {
  const std::string path = path_in(dir);
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(path + " is missing: the folder holds no run written by femxdem run " +
                     "(or one of an earlier femxdem, which did not write it)");
  const bool may_be_torn = journal_may_be_torn(dir);  // before reading (record_journal.hpp)
  const JournalContents j = read_journal(path, kStepsKind);
  refuse_damaged_journal(j, path, may_be_torn);
  if (fingerprint && j.fingerprint != fingerprint)
    throw InputError(path + ": a steps journal of another scene");
  if (j.records.size() < 2) throw InputError(path + ": holds no committed step yet");
  RunSnapshot s;
  const Header h = read_header(j.records[0], path, s);
  s.ve_start_step = h.zero.ve_step;
  s.normals_initial = h.zero.normals;
  std::vector<fem::MacroRecord> rows;
  for (std::size_t k = 1; k < j.records.size(); ++k) {
    CheckpointReader r(j.records[k].data(), j.records[k].size(), path);
    r.section("STEP");
    auto rec = std::make_shared<StepRecord>();
    rec->step = r.i32();
    rec->eps11 = r.f64();
    rec->values = read_doubles(r);
    r.matrices(rec->nodes);
    r.matrices(rec->gauss_points);
    rec->fields.resize(r.count(kMinField));
    for (MacroField& f : rec->fields) {
      f.name = r.str();
      f.location = static_cast<FieldLocation>(r.u8());
      f.map = static_cast<ColorMap>(r.u8());
      f.values = read_doubles(r);
    }
    rec->history_rows = r.u64();
    StepSolver& v = rec->solver;
    v.substeps = r.i32();
    v.iterations = r.i32();
    v.cuts = r.i32();
    v.converged = r.boolean();
    v.op = r.str();
    v.wall_s = r.f64();
    v.ve_calls = r.i64();
    if (h.layout >= 3) v.restart_force_ratio = r.f64();
    v.attempts.resize(r.count(kMinAttempt));
    for (SolverAttempt& a : v.attempts) {
      a.fraction = r.f64();
      a.outcome = r.str();
      a.force_ratio = read_doubles(r);
      a.disp_ratio = read_doubles(r);
      a.op = read_strings(r);
      if (h.layout >= 2) a.reason = r.str();
    }
    const std::uint64_t n = r.count(kHistoryRow);
    for (std::uint64_t i = 0; i < n; ++i) {
      fem::MacroRecord m;
#define FEMXDEM_GET_HISTORY_FIELD(name) get_value(r, m.name);
      FEMXDEM_JOURNAL_HISTORY_FIELDS(FEMXDEM_GET_HISTORY_FIELD)
#undef FEMXDEM_GET_HISTORY_FIELD
      rows.push_back(m);
    }
    if (rec->fields.size() != s.field_keys.size()) r.fail("a step with another field list");
    // Bytes left over: a record of another layout than the header's.
    if (!r.at_end()) r.fail("a step record longer than its layout's");
    check_step_record(s, *rec, s.history.empty() ? nullptr : s.history.front().get(), r);
    s.history.push_back(std::move(rec));
  }
  show_step_record(s, *s.history.back());
  s.global = global_response(rows);
  // One record per nominal step (a cut step's sub-steps are in one record).
  s.finished = static_cast<std::int64_t>(s.history.size()) - 1 >= s.steps_total;
  s.ve_history.assign(s.history.size(), nullptr);
  if (h.has_ves) s.ve = std::make_shared<const VeSet>(s.gauss_points.size());
  return s;
}

}  // namespace femxdem::frame
