// The explorer's simulation side without a window: MacroSource snapshots on
// femxdem-tiny are consistent (fields sized to the Gauss points, a VE for the
// selected point), and both drivers apply queued requests between steps with
// the same meaning (SimDriver): SimThread (desktop) and SimStepper (browser,
// pumped by the GUI loop; here by the test).
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "analysis_overlay.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/frame/analysis_views.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/io/checkpoint_format.hpp"
#include "macro_source.hpp"
#include "open_source.hpp"
#include "sim_stepper.hpp"
#include "sim_thread.hpp"

using namespace femxdem;
using namespace femxdem::explorer;

namespace {

// Waits (≤ 20 s) for a snapshot satisfying `ok`; `tick` lets time pass
// (sleeps for the thread, pumps the stepper).
template <class Tick, class F>
SimSnapshot wait_for(SimControl& t, Tick tick, F ok) {
  SimSnapshot s;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20)) {
    t.latest(s);
    if (ok(s)) return s;
    tick();
  }
  FAIL("timed out; last snapshot step " << s.step << " message '" << s.message << "'");
  return s;
}

// The same requests, the same outcome, whoever drives the source.
template <class Tick>
void check_requests(SimControl& t, Tick tick) {
  SimSnapshot s;
  t.latest(s);
  CHECK(s.scene == "femxdem-tiny");  // the placeholder, before the source has started
  s = wait_for(t, tick, [](const SimSnapshot& x) { return !x.gauss_points.empty(); });
  CHECK(s.step == 0);
  t.post({Request::Kind::Select, 5});
  t.post({Request::Kind::StepOnce});
  t.post({Request::Kind::StepOnce});
  s = wait_for(t, tick, [](const SimSnapshot& x) { return x.step == 2; });
  CHECK(s.selected_gp == 5);
  CHECK_FALSE(t.playing());
  t.post({Request::Kind::Reset});
  s = wait_for(t, tick, [](const SimSnapshot& x) { return x.step == 0 && x.history.size() == 1; });
  t.post({Request::Kind::RunTo, -1, 0.1});
  s = wait_for(t, tick, [&](const SimSnapshot& x) { return x.step == 2 && !t.playing(); });
  for (int k = 0; k < 3; ++k) tick();
  t.latest(s);
  CHECK(s.step == 2);  // stopped at e11 = 0.1 %
  t.post({Request::Kind::Play});
  s = wait_for(t, tick, [&](const SimSnapshot& x) { return x.finished && !t.playing(); });
  CHECK(s.step == 3);
}

// Every field of a VE (dem::save_ve_state's bytes): equal bytes, equal bits.
std::string ve_bytes(const dem::VeState& ve) {
  CheckpointWriter w;
  dem::save_ve_state(w, ve);
  return w.bytes();
}

// The VE of point 20 at step 1 from a run that watched it from step 0.
const dem::VeState& watched_20_at_1() {
  static const dem::VeState ve = [] {
    auto src = MacroSource::from_name("femxdem-tiny");
    src->select(20);  // before start(): watched from step 0
    src->start();
    for (int k = 0; k < 3; ++k) REQUIRE(src->step());
    SimSnapshot s;
    src->snapshot(s);
    const SimSnapshot at1 = frame::snapshot_at_step(s, 1);
    REQUIRE(at1.step == 1);
    REQUIRE(at1.has_ve(20));
    return at1.ve_of(20);
  }();
  return ve;
}

// femxdem-tiny run 3 steps with point 9 watched; then point 20, never
// watched, is replayed to step 1 through the driver: the snapshot of step 1
// then has its VE, bit for bit the VE a run watching it kept.
template <class Tick>
void check_replay_request(SimControl& t, Tick tick) {
  wait_for(t, tick, [](const SimSnapshot& x) { return !x.gauss_points.empty(); });
  t.post({Request::Kind::Select, 9});
  for (int k = 0; k < 3; ++k) t.post({Request::Kind::StepOnce});
  SimSnapshot s = wait_for(t, tick, [](const SimSnapshot& x) { return x.step == 3; });
  CHECK(frame::snapshot_at_step(s, 1).has_ve(9));
  CHECK_FALSE(frame::snapshot_at_step(s, 1).has_ve(20));  // never watched
  CHECK(s.replayed.empty());
  Request r{Request::Kind::Replay, 20};
  r.step = 1;
  t.post(r);
  s = wait_for(t, tick, [](const SimSnapshot& x) { return !x.replayed.empty(); });
  CHECK(s.replay.gp == -1);  // done, no error
  CHECK(s.replay.error.empty());
  REQUIRE(s.replayed.size() == 1);
  CHECK(s.replayed[0].gp == 20);
  CHECK(s.replayed[0].step == 1);
  const SimSnapshot at1 = frame::snapshot_at_step(s, 1);
  REQUIRE(at1.has_ve(20));
  CHECK(at1.has_ve(9));                                   // the kept VE is still there
  CHECK_FALSE(frame::snapshot_at_step(s, 2).has_ve(20));  // step 2 was not replayed
  CHECK_FALSE(s.has_ve(20));                              // nor the live step
  const dem::VeState& want = watched_20_at_1();
  const dem::VeState& got = at1.ve_of(20);
  CHECK(got.step == want.step);
  CHECK(got.discs.sx == want.discs.sx);
  CHECK(got.discs.sy == want.discs.sy);
  CHECK(got.contacts.i == want.contacts.i);
  CHECK(got.contacts.ft == want.contacts.ft);
  CHECK(got.bonds.broken == want.bonds.broken);
  CHECK(ve_bytes(got) == ve_bytes(want));
  // Not the step-0 or step-3 VE: the replay stopped at step 1.
  CHECK(got.step > 0);
  // Asked again: served from the snapshot, nothing replayed twice.
  t.post(r);
  t.post({Request::Kind::Select, 9});  // something to publish after it
  for (int k = 0; k < 3; ++k) tick();
  t.latest(s);
  CHECK(s.replayed.size() == 1);
  // A step not computed yet says so; the run is unaffected.
  r.step = 7;
  t.post(r);
  s = wait_for(t, tick, [](const SimSnapshot& x) { return !x.replay.error.empty(); });
  CHECK(s.replay.gp == 20);
  CHECK(s.replay.step == 7);
  CHECK_THAT(s.replay.error, Catch::Contains("not computed yet"));
  CHECK(s.step == 3);
  CHECK(s.message.empty());
  // A reset forgets the replayed VEs (another run).
  t.post({Request::Kind::Reset});
  s = wait_for(t, tick, [](const SimSnapshot& x) { return x.history.size() == 1; });
  CHECK(s.replayed.empty());
}

}  // namespace

TEST_CASE("explorer: MacroSource snapshots of femxdem-tiny are consistent", "[explorer][slow]") {
  auto src = MacroSource::from_name("femxdem-tiny");
  REQUIRE(src->name() == "femxdem-tiny");
  REQUIRE(src->gauss_count() == 32);
  SimSnapshot before;
  src->snapshot(before);
  CHECK(before.gauss_points.empty());  // nothing made before start()
  CHECK_FALSE(before.message.empty());
  src->start();
  src->select(9);
  for (int k = 0; k <= 3; ++k) {
    SimSnapshot s;
    src->snapshot(s);
    CAPTURE(k);
    CHECK(s.step == k);
    CHECK(s.eps11 == Approx(0.05 * k));
    CHECK(s.gauss_count() == 32);
    for (const auto& f : s.fields)
      CHECK(f.values.size() == (f.location == frame::FieldLocation::Node ? s.nodes.size() : 32));
    CHECK(s.selected_gp == 9);
    REQUIRE(s.has_ve(9));
    CHECK(s.ve_of(9).discs.size() == 60);
    CHECK(s.history.size() == static_cast<std::size_t>(k + 1));
    CHECK(s.finished == (k == 3));
    if (k > 0) CHECK(s.iterations > 0);
    if (k < 3) CHECK(src->step());
  }
  CHECK_FALSE(src->step());  // finished: nothing done
  src->reset();
  SimSnapshot r;
  src->snapshot(r);
  CHECK(r.step == 0);
  CHECK(r.history.size() == 1);
}

TEST_CASE("explorer: a non-macro or missing scene is refused up front", "[explorer]") {
  CHECK_THROWS_WITH(MacroSource::from_name("cgm2-ve-small"), Catch::Contains("fem-biaxial"));
  CHECK_THROWS(MacroSource::from_name("no-such-scene"));
}

TEST_CASE("explorer: the simulation thread applies queued requests between steps",
          "[explorer][slow]") {
  SimThread t(MacroSource::from_name("femxdem-tiny"));
  check_requests(t, [] { std::this_thread::sleep_for(std::chrono::milliseconds(100)); });
}

TEST_CASE("explorer: the cooperative stepper applies queued requests between steps",
          "[explorer][slow]") {
  SimStepper t(MacroSource::from_name("femxdem-tiny"));
  check_requests(t, [&] { t.pump(10); });
}

TEST_CASE(
    "explorer: the stepper starts the source on its first pump, and steps no further than asked",
    "[explorer][slow]") {
  SimStepper t(MacroSource::from_name("femxdem-tiny"));
  SimSnapshot s;
  t.latest(s);
  CHECK(s.gauss_points.empty());  // nothing prepared before the first frame's pump
  CHECK(t.pump(10));
  t.latest(s);
  CHECK(s.gauss_count() == 32);
  CHECK(s.step == 0);
  t.post({Request::Kind::StepOnce});
  CHECK(t.pump(1e9));  // a huge budget, but one step asked for
  t.latest(s);
  CHECK(s.step == 1);
  CHECK_FALSE(t.pump(1e9));  // nothing to do: no new snapshot
}

TEST_CASE("explorer: a point selected late is watched at once and keeps its initial fabric",
          "[explorer][slow]") {
  auto src = MacroSource::from_name("femxdem-tiny");
  src->start();
  const DemMaterial& dem = *src->macro_run()->dem_material();
  const frame::ContactRose r0 = frame::contact_rose(dem.committed(20));  // at step 0
  CHECK(src->step());
  CHECK(src->step());
  SimSnapshot s;
  src->snapshot(s);
  CHECK_FALSE(s.has_ve(20));  // never selected: no VE copied
  CHECK_FALSE(s.has_ve(9));
  src->select(20);  // between steps, as the driver applies it
  src->snapshot(s);
  CHECK(s.step == 2);
  REQUIRE(s.has_ve(20));
  CHECK(s.ve_of(20).step == dem.committed(20).step);
  CHECK(s.ve_of(20).contacts.ft == dem.committed(20).contacts.ft);
  // The polar plot: "initial" is the point's step-0 fabric, "now" its current one.
  AnalysisOverlay overlay;
  const auto polar = overlay.polar(s, 20);
  REQUIRE(polar);
  const frame::PlotSeries want = frame::rose_series(r0, "initial", {150, 150, 150, 255});
  const frame::PlotSeries now =
      frame::rose_series(frame::contact_rose(dem.committed(20)), "now", frame::colors::strong_bond);
  int initial_found = 0, now_found = 0;
  for (const auto& se : polar->series) {
    if (se.label == "initial") initial_found += se.x == want.x && se.y == want.y;
    if (se.label == "now") now_found += se.x == now.x && se.y == now.y;
  }
  CHECK(initial_found == 1);
  CHECK(now_found == 1);
  CHECK_FALSE(overlay.polar(s, 9));  // no VE, no "now": nothing yet
  // An earlier selection stays watched; after a reset both are watched from step 0.
  src->select(9);
  CHECK(src->step());
  src->snapshot(s);
  CHECK(s.has_ve(20));
  CHECK(s.has_ve(9));
  CHECK(s.selected_gp == 9);
  src->reset();
  src->snapshot(s);
  CHECK(s.step == 0);
  CHECK(s.has_ve(20));
  CHECK(s.has_ve(9));
  CHECK_FALSE(s.has_ve(21));
}

TEST_CASE("explorer: the stepper shows a selection before it computes the next step",
          "[explorer][slow]") {
  SimStepper t(MacroSource::from_name("femxdem-tiny"));
  CHECK(t.pump(10));  // starts the source
  SimSnapshot s;
  t.post({Request::Kind::Select, 7});
  t.post({Request::Kind::StepOnce});
  CHECK(t.pump(1e9));
  t.latest(s);
  CHECK(s.step == 0);  // served first ...
  CHECK(s.has_ve(7));
  CHECK(t.pump(1e9));  // ... then the step
  t.latest(s);
  CHECK(s.step == 1);
  CHECK(s.has_ve(7));
}

TEST_CASE("explorer: the simulation thread replays a point not watched at a past step",
          "[explorer][slow]") {
  SimThread t(MacroSource::from_name("femxdem-tiny"));
  check_replay_request(t, [] { std::this_thread::sleep_for(std::chrono::milliseconds(50)); });
}

TEST_CASE("explorer: the cooperative stepper replays a point not watched at a past step",
          "[explorer][slow]") {
  SimStepper t(MacroSource::from_name("femxdem-tiny"));
  check_replay_request(t, [&] { t.pump(10); });
}

TEST_CASE("explorer: a replay reports its progress, and a stop request ends it",
          "[explorer][slow]") {
  auto src = MacroSource::from_name("femxdem-tiny");
  src->start();
  for (int k = 0; k < 3; ++k) REQUIRE(src->step());
  // The progress callback may snapshot the source: it says which replay runs.
  int calls = 0;
  src->replay(21, 3, [&] {
    SimSnapshot s;
    src->snapshot(s);
    CHECK(s.replay.gp == 21);
    CHECK(s.replay.step == 3);
    CHECK(s.replay.error.empty());
    CHECK(s.replay.total == 3);  // femxdem-tiny's sub-steps to step 3, known from the start
    CHECK(s.replay.done <= s.replay.total);
    ++calls;
  });
  CHECK(calls >= 1);  // at least "started"
  SimSnapshot s;
  src->snapshot(s);
  REQUIRE(s.replayed.size() == 1);
  // The live step's VE, replayed: equal to the material's committed one.
  CHECK(ve_bytes(*s.replayed[0].ve) == ve_bytes(src->macro_run()->dem_material()->committed(21)));
  // Closing the window stops a replay: no VE, no error, the source says "stopped".
  src->request_stop();
  src->replay(22, 2, {});
  src->snapshot(s);
  CHECK(s.replayed.size() == 1);
  CHECK(s.replay.gp == -1);
  CHECK(s.message == "stopped");
}

TEST_CASE("explorer: Cancel ends a replay, which can be asked for again", "[explorer][slow]") {
  auto src = MacroSource::from_name("femxdem-tiny");
  src->start();
  for (int k = 0; k < 3; ++k) REQUIRE(src->step());
  // The GUI thread's Cancel, here from the "started" progress call: the
  // replay ends before its first VE call, says "cancelled", keeps no VE.
  src->replay(21, 3, [&] { src->cancel_replay(); });
  SimSnapshot s;
  src->snapshot(s);
  CHECK(s.replayed.empty());
  CHECK(s.replay.gp == 21);
  CHECK(s.replay.error == "cancelled");
  CHECK(s.message != "stopped");  // not closing: the run goes on
  // A Cancel pressed between replays is not carried into the next one.
  src->cancel_replay();
  src->replay(21, 3, {});
  src->snapshot(s);
  REQUIRE(s.replayed.size() == 1);
  CHECK(s.replay.error.empty());
  CHECK(ve_bytes(*s.replayed[0].ve) == ve_bytes(src->macro_run()->dem_material()->committed(21)));
}

namespace {

// The rows of a run's history that bear on the physics (not the wall time), as text to compare.
std::vector<std::string> physics_rows(const fem::BiaxialRun& run) {
  std::vector<std::string> out;
  char line[256];
  for (const fem::MacroRecord& r : run.history) {
    std::snprintf(line, sizeof line, "%d %a %a %a %d %s %d %a %a %a %d %a", r.step, r.eps11,
                  r.q_over_sigma3, r.eps_v, r.newton_iterations, r.op.c_str(), r.converged,
                  r.load_step, r.force_ratio, r.disp_ratio, r.cuts, r.axial_force);
    out.push_back(line);
  }
  return out;
}

}  // namespace

TEST_CASE("explorer: continuing from a past step with the same settings repeats the run",
          "[explorer][slow]") {
  // Bit for bit: the history rows and the watched VE at the end. With every
  // step's state kept, and with only step 0's (a tiny budget), where the
  // steps before the branch point are recomputed first.
  for (const std::uint64_t budget : {std::uint64_t{256} << 20, std::uint64_t{1}}) {
    CAPTURE(budget);
    auto src = MacroSource::from_name("femxdem-tiny");
    src->set_kept_budget(budget);
    src->select(9);
    src->start();
    while (src->step()) {
    }
    const std::vector<std::string> parent = physics_rows(*src->run());
    SimSnapshot end;
    src->snapshot(end);
    REQUIRE(end.step == 3);
    REQUIRE(end.has_ve(9));
    const std::string ve_end = ve_bytes(end.ve_of(9));
    // Over the budget, every other state goes and the spacing doubles: steps
    // 0 and 2 are kept, the branch from step 1 recomputes it from step 0.
    const KeptStates& kept = src->kept_states();
    CHECK(kept.every() == (budget == 1 ? 2 : 1));
    CHECK(kept.size() == (budget == 1 ? 2u : 4u));
    CHECK(kept.at_or_before(1)->step == (budget == 1 ? 0 : 1));

    src->branch(1, {});
    SimSnapshot b;
    src->snapshot(b);
    CHECK(b.step == 1);
    CHECK(b.history.size() == 2);
    CHECK(b.message.find("branch 1 from step 1") != std::string::npos);
    REQUIRE(b.overlays.size() == 1);  // the run left behind, on the global plot
    CHECK(b.overlays[0].y.size() == parent.size());
    CHECK(frame::run_global_plot(b).series.size() == b.global.series.size() + 1);
    CHECK(src->run()->history.size() == 2);  // rows of steps 0, 1
    while (src->step()) {
    }
    CHECK(physics_rows(*src->run()) == parent);
    SimSnapshot again;
    src->snapshot(again);
    REQUIRE(again.has_ve(9));
    CHECK(ve_bytes(again.ve_of(9)) == ve_end);
    // The VE paths kept for replays were cut back to the branch point and
    // continued: a point never watched replays as a run that watched it.
    src->replay(20, 1, {});
    src->snapshot(again);
    REQUIRE(again.replayed.size() == 1);
    CHECK(ve_bytes(*again.replayed[0].ve) == ve_bytes(watched_20_at_1()));
    // The solver view of a recomputed step is the parent's too.
    CHECK(again.history[3]->solver.iterations == end.history[3]->solver.iterations);
    CHECK(again.history[3]->solver.ve_calls == end.history[3]->solver.ve_calls);
  }
}

TEST_CASE("explorer: a point selected after the step branched from has its VE there at once",
          "[explorer][slow]") {
  // Issue 35, defect 2: the state kept at step 1 predates the selection of
  // point 20 (at step 3); after the branch, paused at step 1, the snapshot
  // must carry point 20's VE of step 1 (the one a run watching it from step
  // 0 had), not wait for a next step that a paused run never computes.
  auto src = MacroSource::from_name("femxdem-tiny");
  src->select(9);
  src->start();
  while (src->step()) {
  }
  src->select(20);
  src->branch(1, {});
  SimSnapshot b;
  src->snapshot(b);
  REQUIRE(b.step == 1);
  CHECK(b.selected_gp == 20);
  REQUIRE(b.has_ve(9));
  REQUIRE(b.has_ve(20));
  CHECK(ve_bytes(b.ve_of(20)) == ve_bytes(watched_20_at_1()));
}

TEST_CASE("explorer: a branch changes the Newton settings from its step on, nothing else",
          "[explorer][slow]") {
  auto src = MacroSource::from_name("femxdem-tiny");
  src->start();
  while (src->step()) {
  }
  const std::vector<std::string> parent = physics_rows(*src->run());
  int parent_iterations = 0;
  double least = 1;  // the smallest FNORM/RNORM the run converged with
  for (const fem::MacroRecord& r : src->run()->history) {
    if (r.step >= 2) parent_iterations += r.newton_iterations;
    if (r.step >= 1) least = std::min(least, r.force_ratio);
  }
  const double tol = least / 2;  // tighter than any step met

  // Refused before anything changes: another key, a value out of range, a step not computed.
  CHECK_THROWS_WITH(src->branch(1, {"macro.load_step=0.001"}),
                    Catch::Contains("macro.load_step") && Catch::Contains("macro.newton"));
  CHECK_THROWS_WITH(src->branch(1, {"macro.newton.tol_force=2"}), Catch::Contains("tol_force"));
  CHECK_THROWS_WITH(src->branch(4, {}), Catch::Contains("not computed"));
  CHECK(physics_rows(*src->run()) == parent);
  SimSnapshot s;
  src->snapshot(s);
  CHECK(s.overlays.empty());

  char set[64];
  std::snprintf(set, sizeof set, "macro.newton.tol_force=%.17g", tol);
  src->branch(1, {set});
  CHECK(src->macro_run()->scene().config.newton.tol_force == tol);
  CHECK(src->macro_run()->loaded().json["macro"]["newton"]["tol_force"] == tol);
  src->snapshot(s);
  CHECK(s.newton.tol_force == tol);
  CHECK(s.message.find("macro.newton.tol_force") != std::string::npos);
  CHECK(physics_rows(*src->run()) == std::vector<std::string>(parent.begin(), parent.begin() + 2));
  while (src->step()) {
  }
  // Every step after the branch point met the new tolerance, at more iterations.
  int branch_iterations = 0;
  for (const fem::MacroRecord& r : src->run()->history) {
    if (r.step < 2) continue;
    branch_iterations += r.newton_iterations;
    CHECK(r.force_ratio <= tol);
  }
  CHECK(branch_iterations > parent_iterations);
  // Reset starts again with the branch's settings, and forgets the overlays.
  src->reset();
  src->snapshot(s);
  CHECK(s.overlays.empty());
  CHECK(s.newton.tol_force == tol);
}

TEST_CASE("explorer: Open replaces the source, or says why it cannot and keeps it",
          "[explorer][slow]") {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / "femxdem-explorer-open-test";
  fs::remove_all(tmp);
  fs::create_directories(tmp / "a");
  fs::create_directories(tmp / "b" / "c");
  fs::create_directories(tmp / "d" / "e" / "f");
  for (const fs::path& p : {tmp / "a", tmp / "b" / "c", tmp / "d" / "e" / "f"})
    std::ofstream(p / "steps.bin") << "not a journal";

  // The dialog lists run folders one level down, and the macro scenes only.
  std::vector<std::string> listed;
  for (const OpenChoice& c : open_choices(tmp.string())) listed.push_back(c.path);
  const auto has = [&](const std::string& p) {
    return std::find(listed.begin(), listed.end(), p) != listed.end();
  };
  CHECK(has((tmp / "a").string()));
  CHECK(has((tmp / "b" / "c").string()));
  CHECK_FALSE(has((tmp / "d" / "e" / "f").string()));
  CHECK(has("femxdem-tiny"));
  CHECK(has("cgm2-teaching"));
  CHECK_FALSE(has("cgm2-ve"));  // a single-VE scene: not for the explorer

  SimStepper t(MacroSource::from_name("femxdem-tiny"));
  const auto tick = [&] { t.pump(10); };
  SimSnapshot s = wait_for(t, tick, [](const SimSnapshot& x) { return !x.gauss_points.empty(); });
  const std::uint64_t first = s.source;
  t.post({Request::Kind::StepOnce});
  s = wait_for(t, tick, [](const SimSnapshot& x) { return x.step == 1; });

  // What cannot be opened: said, and the run there goes on.
  for (const std::string& bad : {(tmp / "nothing").string(), (tmp / "a").string()}) {
    Request r{Request::Kind::Open};
    r.path = bad;
    t.post(r);
    s = wait_for(t, tick, [&](const SimSnapshot& x) {
      return x.message.find("cannot open " + bad) != std::string::npos;
    });
    CHECK(s.source == first);
    CHECK(s.step == 1);
  }
  t.post({Request::Kind::StepOnce});
  s = wait_for(t, tick, [](const SimSnapshot& x) { return x.step == 2; });
  CHECK(s.message.empty());  // the note goes with the next request

  Request r{Request::Kind::Open};
  r.path = "femxdem-tiny";
  t.post(r);
  s = wait_for(t, tick, [&](const SimSnapshot& x) { return x.source == first + 1; });
  CHECK(s.step == 0);
  CHECK(s.scene == "femxdem-tiny");
  fs::remove_all(tmp);
}
