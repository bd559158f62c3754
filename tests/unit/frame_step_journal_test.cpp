// DIR/steps.bin (frame/step_journal.hpp): what `femxdem-explorer --open`
// shows of a run folder is what the explorer showed of the live run, step
// by step, and a run resumed from a checkpoint writes the journal of the
// uninterrupted run (but for the measured wall times).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/frame/step_journal.hpp"
#include "femxdem/io/record_journal.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;
using namespace femxdem::frame;

namespace {

std::string scratch(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("femxdem_steps_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A run recorded as `femxdem run` records it: the recorder attached, a
// snapshot after each step appended to the journal.
struct Recorded {
  RunRecorder rec;
  StepJournalWriter writer;
  RunSnapshot snap;
  Recorded(const std::string& dir, MacroRun& m) : writer(dir, m.fingerprint()) {
    rec.attach(m.run());
  }
  void record(MacroRun& m, bool first) {
    rec.record(m.run(), m.material());
    rec.fill(m.run(), snap);
    snap.scene = m.name();
    if (first)
      writer.start(snap, rec, m.run().history);
    else
      writer.append(snap, m.run().history);
  }
  // The step the run is at, then every later one to the end.
  void record_to_end(MacroRun& m) {
    record(m, true);
    while (!m.finished()) {
      m.advance();
      record(m, false);
    }
  }
};

void check_same_step(const StepRecord& a, const StepRecord& b) {
  CHECK(a.step == b.step);
  CHECK(a.eps11 == b.eps11);
  CHECK(a.values.size() == b.values.size());
  for (std::size_t k = 0; k < a.values.size() && k < b.values.size(); ++k)
    if (!(std::isnan(a.values[k]) && std::isnan(b.values[k]))) CHECK(a.values[k] == b.values[k]);
  REQUIRE(a.nodes.size() == b.nodes.size());
  for (std::size_t k = 0; k < a.nodes.size(); ++k) CHECK(a.nodes[k] == b.nodes[k]);
  REQUIRE(a.gauss_points.size() == b.gauss_points.size());
  for (std::size_t k = 0; k < a.gauss_points.size(); ++k)
    CHECK(a.gauss_points[k] == b.gauss_points[k]);
  REQUIRE(a.fields.size() == b.fields.size());
  for (std::size_t f = 0; f < a.fields.size(); ++f) {
    CHECK(a.fields[f].name == b.fields[f].name);
    CHECK(a.fields[f].location == b.fields[f].location);
    CHECK(a.fields[f].values == b.fields[f].values);
  }
  CHECK(a.history_rows == b.history_rows);
  CHECK(a.solver.substeps == b.solver.substeps);
  CHECK(a.solver.iterations == b.solver.iterations);
  CHECK(a.solver.converged == b.solver.converged);
  CHECK(a.solver.op == b.solver.op);
  CHECK(a.solver.ve_calls == b.solver.ve_calls);
  REQUIRE(a.solver.attempts.size() == b.solver.attempts.size());
  for (std::size_t k = 0; k < a.solver.attempts.size(); ++k) {
    CHECK(a.solver.attempts[k].outcome == b.solver.attempts[k].outcome);
    CHECK(a.solver.attempts[k].reason == b.solver.attempts[k].reason);
    CHECK(a.solver.attempts[k].force_ratio == b.solver.attempts[k].force_ratio);
    CHECK(a.solver.attempts[k].op == b.solver.attempts[k].op);
  }
}

void check_same_run(const RunSnapshot& a, const RunSnapshot& b) {
  CHECK(a.scene == b.scene);
  CHECK(a.step == b.step);
  CHECK(a.steps_total == b.steps_total);
  CHECK(a.field_keys == b.field_keys);
  CHECK(a.elements == b.elements);
  CHECK(a.sigma3 == b.sigma3);
  CHECK(a.tol_force == b.tol_force);
  CHECK(a.ve_start_step == b.ve_start_step);
  REQUIRE(a.normals_initial);
  REQUIRE(b.normals_initial);
  CHECK(*a.normals_initial == *b.normals_initial);
  REQUIRE(a.history.size() == b.history.size());
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    INFO("history entry " << k);
    check_same_step(*a.history[k], *b.history[k]);
  }
  REQUIRE(a.global.series.size() == b.global.series.size());
  for (std::size_t k = 0; k < a.global.series.size(); ++k) {
    CHECK(a.global.series[k].x == b.global.series[k].x);
    CHECK(a.global.series[k].y == b.global.series[k].y);
  }
}

}  // namespace

TEST_CASE("step journal: a run folder reads back as the live run's snapshots", "[frame][slow]") {
  const std::string dir = scratch("a");
  MacroRun m(load_scene("femxdem-tiny"));
  Recorded r(dir, m);
  r.record_to_end(m);
  const RunSnapshot back = read_step_journal(dir, m.fingerprint());
  check_same_run(back, r.snap);
  CHECK(back.finished);
  CHECK(back.has_ves());
  CHECK_FALSE(back.has_ve(0));  // VEs come from ve_paths.bin, not from here
  // The timeline of the folder is the timeline of the live run.
  for (int k = 0; k < static_cast<int>(back.history.size()); ++k) {
    const RunSnapshot a = snapshot_at_step(back, k), b = snapshot_at_step(r.snap, k);
    CHECK(a.fields.front().values == b.fields.front().values);
    CHECK(run_solver_summary(a).substr(0, 30) == run_solver_summary(b).substr(0, 30));
  }
  CHECK_THROWS_AS(read_step_journal(dir, m.fingerprint() + 1), InputError);
  CHECK_THROWS_AS(read_step_journal(scratch("empty")), InputError);
}

TEST_CASE("step journal: a resumed run's journal is the uninterrupted run's", "[frame][slow]") {
  const LoadedScene scene = load_scene("femxdem-tiny");
  const std::string ref_dir = scratch("ref"), dir = scratch("resumed");
  RunSnapshot ref;
  {
    MacroRun m(scene);
    Recorded r(ref_dir, m);
    r.record_to_end(m);
    ref = r.snap;
  }
  // A run checkpointed after step 1 and killed after writing step 2's record.
  const std::string ckpt = dir + "/checkpoint.bin";
  {
    MacroRun m(scene);
    Recorded r(dir, m);
    r.record(m, true);
    m.advance();
    r.record(m, false);
    m.write_checkpoint(ckpt);
    m.advance();
    r.record(m, false);
  }
  MacroRun probe(scene);
  const CheckpointFile file = read_checkpoint(ckpt, probe.fingerprint(), probe.name());
  MacroRunStart start;
  start.checkpoint = &file;
  MacroRun m(scene, start);
  REQUIRE(m.run().nominal_steps_done == 1);
  Recorded r(dir, m);
  r.rec.seed_step_zero(r.writer.resume(dir, m.fingerprint(), 1));
  r.record_to_end(m);
  check_same_run(read_step_journal(dir), ref);
  // Unseeded, the broken fractions after the resume would count from step 1.
  CHECK_THROWS_AS(StepJournalWriter(dir, 1).resume(dir, 1, 1), InputError);  // another scene
}

TEST_CASE("step journal: each attempt that did not converge keeps why it ended", "[frame][slow]") {
  // One iteration allowed against a tolerance it cannot meet: every nominal
  // step is cut once, its two half steps accepted and flagged (the Newton
  // log's forced-cut run, tests/cli/newton_log.sh).
  LoadedScene scene = load_scene("femxdem-tiny");
  for (const char* kv : {"macro.newton.max_iterations=1", "macro.newton.tol_force=1e-12",
                         "macro.newton.tol_disp=1e-12", "macro.newton.max_cuts=1",
                         "macro.newton.accept_unconverged=true", "macro.newton.accept_limit=0"})
    apply_override(scene.json, kv);
  const std::string dir = scratch("reasons");
  MacroRun m(scene);
  Recorded r(dir, m);
  r.record_to_end(m);
  const RunSnapshot back = read_step_journal(dir, m.fingerprint());
  check_same_run(back, r.snap);
  REQUIRE(back.history.size() == 4);
  for (std::size_t k = 1; k < back.history.size(); ++k) {
    INFO("step " << k);
    const std::vector<SolverAttempt>& a = back.history[k]->solver.attempts;
    REQUIRE(a.size() == 3);
    CHECK(a[0].fraction == 1);
    CHECK(a[0].outcome == "cut");
    CHECK(a[0].reason == "max_iterations");
    for (std::size_t i = 1; i < 3; ++i) {
      CHECK(a[i].fraction == 0.5);
      CHECK(a[i].outcome == "flagged");
      CHECK(a[i].reason == "max_iterations");
    }
    // What the explorer's solver panel says of the step.
    const std::string said = run_solver_summary(snapshot_at_step(back, static_cast<int>(k)));
    CHECK_THAT(said, Catch::Contains("3 attempt(s): cut (max_iterations) -> 1/2 flagged "
                                     "(max_iterations) -> 1/2 flagged (max_iterations)"));
  }
}

TEST_CASE(
    "step journal: a journal of layout 1 opens, and a run resumed into it goes on in layout 1",
    "[frame][slow]") {
  // The layout-1 fixture (tests/data/steps_layout1), femxdem-tiny's journal as
  // written by the binary of 492aa25 (2026-12-17): no reasons, which read as
  // empty.
  const std::string old_dir = std::string(FEMXDEM_TEST_DATA) + "/steps_layout1";
  const RunSnapshot old = read_step_journal(old_dir);
  CHECK(old.scene == "femxdem-tiny");
  REQUIRE(old.history.size() == 4);
  CHECK(old.finished);
  for (const auto& rec : old.history)
    for (const SolverAttempt& a : rec->solver.attempts) {
      CHECK(a.outcome == "converged");
      CHECK(a.reason.empty());
      CHECK_FALSE(a.force_ratio.empty());
    }
  CHECK(run_solver_summary(old).find("converged") != std::string::npos);

  // Resumed after step 1 into a copy of it: the records kept are layout 1,
  // so the records added must be too, or the journal would not read back.
  const std::string dir = scratch("layout1");
  std::filesystem::copy_file(old_dir + "/steps.bin", dir + "/steps.bin");
  const std::uint64_t old_fingerprint = read_journal(dir + "/steps.bin", kStepsKind).fingerprint;
  const LoadedScene scene = load_scene("femxdem-tiny");
  const std::string ckpt = scratch("layout1-ckpt") + "/checkpoint.bin";
  {
    MacroRun m(scene);
    m.advance();
    m.write_checkpoint(ckpt);
  }
  MacroRun probe(scene);
  const CheckpointFile file = read_checkpoint(ckpt, probe.fingerprint(), probe.name());
  MacroRunStart start;
  start.checkpoint = &file;
  MacroRun m(scene, start);
  Recorded r(dir, m);
  r.rec.seed_step_zero(r.writer.resume(dir, old_fingerprint, 1));
  r.record_to_end(m);
  const RunSnapshot back = read_step_journal(dir);
  REQUIRE(back.history.size() == 4);
  CHECK(back.finished);
  for (std::size_t k = 0; k < back.history.size(); ++k) {
    INFO("step " << k);
    CHECK(back.history[k]->step == old.history[k]->step);
    CHECK(back.history[k]->eps11 == old.history[k]->eps11);
    CHECK(back.history[k]->fields.size() == old.history[k]->fields.size());
    for (const SolverAttempt& a : back.history[k]->solver.attempts) CHECK(a.reason.empty());
  }
  // The response curve's rows, one per sub-step, at the strains of the old run.
  REQUIRE(back.global.series.size() == old.global.series.size());
  REQUIRE_FALSE(old.global.series.empty());
  CHECK(back.global.series.front().x == old.global.series.front().x);
}
