// The explorer's view of a real macro run (frame/run_view.hpp) on the tiny
// FEM×DEM scene and on the elastic one: snapshot sizes, VEs, histories and the
// frame set the headless frames draw. No GL.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/dem/measures.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/non_coaxiality.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;
using namespace femxdem::frame;

namespace {

struct TinyRun {
  MacroScene scene;
  std::unique_ptr<fem::Material> material;
  fem::BiaxialRun run;
  RunRecorder rec;
  // `watched`: the points whose VEs the recorder copies from step 0.
  explicit TinyRun(const char* name, const std::vector<std::int32_t>& watched = {})
      : scene(parse_macro_scene(load_scene(name))),
        material(make_macro_material(scene)),
        run(fem::biaxial_start(scene.config, *material)) {
    rec.watch(watched);
    rec.record(run, *material);
  }
  const DemMaterial& dem() const { return dynamic_cast<const DemMaterial&>(*material); }
  void step() {
    fem::biaxial_advance(run, *material);
    rec.record(run, *material);
  }
  RunSnapshot snapshot() const {
    RunSnapshot s;
    rec.fill(run, s);
    s.scene = scene.name;
    return s;
  }
};

}  // namespace

TEST_CASE("frame: run snapshot of femxdem-tiny is consistent with the run", "[frame][slow]") {
  TinyRun t("femxdem-tiny", {0, 4, 9, 31});
  RunSnapshot s0 = t.snapshot();
  const std::size_t np = 32;  // 2 × 4 elements, 4 Gauss points each
  REQUIRE(s0.gauss_count() == np);
  REQUIRE(s0.elements.size() == 8);
  CHECK(s0.nodes.size() == t.run.fem.x.size());
  CHECK(s0.step == 0);
  CHECK(s0.history.size() == 1);
  REQUIRE(s0.field_keys.size() == s0.fields.size());
  CHECK(s0.field_keys == std::vector<std::string>{"eps_invariant", "void_ratio", "broken_fraction",
                                                  "s22", "s11", "s12", "beta_deg", "deps_invariant",
                                                  "broken_last_step", "out_of_balance"});
  for (const auto& f : s0.fields) {
    CAPTURE(f.name);
    const bool nodal = &f == &s0.fields.back();  // the out-of-balance force
    CHECK(f.values.size() == (nodal ? s0.nodes.size() : np));
    CHECK(f.location == (nodal ? FieldLocation::Node : FieldLocation::Gauss));
  }
  REQUIRE(s0.has_ves());
  REQUIRE(s0.ve->size() == np);
  for (std::int32_t p : {0, 4, 9, 31}) {
    REQUIRE(s0.has_ve(p));
    CHECK(s0.ve_of(p).discs.size() == 60);
  }
  CHECK(s0.ve_start_step.size() == np);

  t.step();
  t.step();
  const RunSnapshot s = t.snapshot();
  CHECK(s.step == 2);
  CHECK(s.eps11 == Approx(0.1));
  REQUIRE(s.history.size() == 3);
  CHECK(s.history.back()->eps11 == Approx(0.1));
  // The earlier snapshot still holds its own (shared, immutable) VEs.
  CHECK(s0.ve != s.ve);
  // Fields are the committed state: s22 is the axial stress of each point [kPa].
  const int s22 = run_field_index(s, "s22");
  REQUIRE(s22 >= 0);
  for (std::size_t p = 0; p < np; ++p)
    CHECK(s.fields[static_cast<std::size_t>(s22)].values[p] ==
          Approx(1e-3 * t.run.fem.sigma[p](1, 1)));
  const int bf = run_field_index(s, "broken_fraction");
  for (double v : s.fields[static_cast<std::size_t>(bf)].values) CHECK((v >= 0 && v <= 1));
  // beta: the committed stress against the last step's strain increment sym(ΔF).
  const int beta = run_field_index(s, "beta_deg");
  REQUIRE(beta >= 0);
  for (std::size_t p = 0; p < np; ++p) {
    const Mat2 dF = t.run.fem.dF_last[p];
    const Mat2 sig = 0.5 * (t.run.fem.sigma[p] + t.run.fem.sigma[p].transpose());
    CHECK(s.fields[static_cast<std::size_t>(beta)].values[p] ==
          Approx(non_coaxiality_deg(sig, 0.5 * (dF + dF.transpose()))).margin(1e-6));
  }
  // The VE in the snapshot is the material's committed VE of that point.
  const auto* dem = dynamic_cast<const DemMaterial*>(t.material.get());
  REQUIRE(dem);
  for (std::int32_t p : {0, 9, 31}) {
    REQUIRE(s.has_ve(p));
    CHECK(s.ve_of(p).step == dem->committed(p).step);
    CHECK(s.ve_of(p).stress == dem->committed(p).stress);
  }
  // Global plot: every history row, current step marked last.
  REQUIRE(s.global.series.size() == 2);
  CHECK(s.global.series[0].x.size() == t.run.history.size());
  CHECK(s.global.series[0].current == static_cast<int>(t.run.history.size()) - 1);

  SECTION("views of a selected point") {
    const VeFrame vf = run_ve_frame(s, 9);
    CHECK(vf.title == "VE at element 3, gp 2");
    int wrapped = 0;
    for (const auto& d : vf.discs) wrapped += d.image ? 0 : 1;
    CHECK(wrapped == 60);
    const auto pp = run_point_plots(s, 9);
    REQUIRE(pp.size() == 3);  // stress, void ratio, contacts
    for (const auto& p : pp)
      for (const auto& se : p.series) {
        CHECK(se.x.size() == 3);
        CHECK(se.current == 2);
        CHECK(se.y[0] == se.y[0]);  // not NaN
      }
    CHECK(pp[0].series[1].y[2] == Approx(t.run.fem.sigma[9](1, 1) / s.sigma3));
    const FrameSet fs = run_frame_set(s, 0, {9, 4});
    REQUIRE(fs.macro);
    CHECK(fs.macro->gauss.back().color == colors::gauss_selected);
    CHECK(fs.ve.size() == 2);
    CHECK(fs.plots.size() == 4);
    CHECK(fs.plot_rows == 2);
    const MacroInput in = run_macro_input(s, 99, 9);  // out-of-range field: the first
    CHECK(in.field.name == "strain invariant [%]");
    CHECK(in.selected_gp == 9);
    CHECK_THROWS(run_ve_frame(s, 32));
    CHECK(run_point_plots(s, -1).empty());
  }
}

TEST_CASE("frame: a regularised run shows the second gradient's fields", "[frame]") {
  // Their values are second_gradient_point_fields' (closed-form test in
  // fem_second_gradient_test.cpp); here: listed after the classical ones,
  // finite, and only for a regularised run.
  MacroScene scene = parse_macro_scene(load_scene("elastic-biaxial"));
  scene.config.regularisation = fem::Regularisation::SecondGradient;
  scene.config.second_gradient.modulus = 1.0;
  const std::unique_ptr<fem::Material> material = make_macro_material(scene);
  fem::BiaxialRun run = fem::biaxial_start(scene.config, *material);
  RunRecorder rec;
  rec.record(run, *material);
  fem::biaxial_advance(run, *material);
  rec.record(run, *material);
  RunSnapshot s;
  rec.fill(run, s);
  CHECK(s.field_keys == std::vector<std::string>{"eps_invariant", "s22", "s11", "s12", "beta_deg",
                                                 "deps_invariant", "out_of_balance",
                                                 "double_stress", "gradient_gap"});
  // Every key is one macro_field_keys() lists (what --frame-field accepts), in its order.
  std::size_t at = 0;
  for (const std::string& key : s.field_keys) {
    while (at < macro_field_keys().size() && macro_field_keys()[at] != key) ++at;
    CHECK(at < macro_field_keys().size());
  }
  for (const char* key : {"double_stress", "gradient_gap"}) {
    const int f = run_field_index(s, key);
    REQUIRE(f >= 0);
    for (double x : s.fields[static_cast<std::size_t>(f)].values)
      CHECK((std::isfinite(x) && x >= 0));
  }
}

TEST_CASE("frame: run snapshot of an elastic scene has no VE and fewer fields", "[frame]") {
  TinyRun t("elastic-biaxial");
  t.step();
  const RunSnapshot s = t.snapshot();
  CHECK_FALSE(s.ve);
  CHECK_FALSE(s.has_ves());
  CHECK_FALSE(s.has_ve(0));
  CHECK_FALSE(s.normals_initial);
  CHECK(s.field_keys == std::vector<std::string>{"eps_invariant", "s22", "s11", "s12", "beta_deg",
                                                 "deps_invariant", "out_of_balance"});
  const auto pp = run_point_plots(s, 0);
  CHECK(pp.size() == 1);
  const FrameSet fs = run_frame_set(s, 0, {0});
  CHECK(fs.ve.empty());
  CHECK(fs.plots.size() == 2);
}

namespace {

// The committed VE of a point and a copy of it agree exactly: discs, bonds,
// contacts (with their histories), cell, stress and step.
void check_same_ve(const dem::VeState& a, const dem::VeState& b) {
  CHECK(a.step == b.step);
  CHECK(a.h == b.h);
  CHECK(a.stress == b.stress);
  CHECK(a.discs.sx == b.discs.sx);
  CHECK(a.discs.sy == b.discs.sy);
  CHECK(a.discs.r == b.discs.r);
  CHECK(a.discs.theta == b.discs.theta);
  CHECK(a.bonds.broken == b.bonds.broken);
  CHECK(a.contacts.i == b.contacts.i);
  CHECK(a.contacts.j == b.contacts.j);
  CHECK(a.contacts.active == b.contacts.active);
  CHECK(a.contacts.fn == b.contacts.fn);
  CHECK(a.contacts.ft == b.contacts.ft);
}

}  // namespace

TEST_CASE("frame: only watched points keep a VE, every point keeps its scalars", "[frame][slow]") {
  TinyRun t("femxdem-tiny", {9});
  t.step();
  const RunSnapshot s = t.snapshot();
  const std::size_t np = s.gauss_count();
  REQUIRE(np == 32);
  REQUIRE(s.has_ves());  // a DEM material ...
  for (std::int32_t p = 0; p < static_cast<std::int32_t>(np); ++p)
    CHECK(s.has_ve(p) == (p == 9));  // ... but a VE for the watched point only
  check_same_ve(s.ve_of(9), t.dem().committed(9));
  // Fields, history, VE start steps and initial fabrics: every point.
  for (const auto& f : s.fields) {
    REQUIRE(f.values.size() == (f.location == FieldLocation::Node ? s.nodes.size() : np));
    for (double v : f.values) CHECK(std::isfinite(v));
  }
  REQUIRE(s.history.size() == 2);
  for (const auto& r : s.history)
    for (std::int32_t p = 0; p < static_cast<std::int32_t>(np); ++p) {
      CHECK(std::isfinite(r->at(p, kColS22)));
      CHECK(r->at(p, kColContacts) > 0);
    }
  REQUIRE(s.ve_start_step.size() == np);
  REQUIRE(s.normals_initial);
  REQUIRE(s.normals_initial->size() == np);
  // An unwatched point has its history plots but no VE view.
  CHECK(run_point_plots(s, 20).size() == 3);
  CHECK_THROWS(run_ve_frame(s, 20));
  CHECK(run_frame_set(s, 0, {20, 9}).ve.size() == 1);
}

TEST_CASE("frame: a point watched mid-run gets its committed VE at once", "[frame][slow]") {
  TinyRun t("femxdem-tiny", {9});
  // Step 0: every point's contact normals, straight from the material.
  std::vector<ContactRose> step0;
  for (int p = 0; p < 32; ++p) {
    const auto bins = dem::contact_normal_histogram(t.dem().committed(p));
    step0.emplace_back();
    for (std::size_t b = 0; b < 36; ++b) step0.back()[b] = bins[b];
  }
  t.step();
  t.step();
  const RunSnapshot before = t.snapshot();
  REQUIRE_FALSE(before.has_ve(5));
  t.rec.watch(5, t.run, *t.material);
  CHECK(t.rec.watched(5));
  const RunSnapshot after = t.snapshot();
  REQUIRE(after.has_ve(5));
  check_same_ve(after.ve_of(5), t.dem().committed(5));
  CHECK(after.ve_of(5).step > before.ve_start_step[5]);  // loaded: not the step-0 VE
  // The earlier snapshot is unchanged, and the VE already watched is shared, not copied again.
  CHECK_FALSE(before.has_ve(5));
  CHECK(before.ve != after.ve);
  CHECK((*before.ve)[9] == (*after.ve)[9]);
  // The initial fabric of the late point is its step-0 histogram.
  REQUIRE(after.normals_initial);
  for (int p = 0; p < 32; ++p)
    CHECK((*after.normals_initial)[static_cast<std::size_t>(p)] ==
          step0[static_cast<std::size_t>(p)]);
  // Watching again changes nothing; out of the mesh is refused; −1 is no point.
  t.rec.watch(5, t.run, *t.material);
  CHECK(t.snapshot().ve == after.ve);
  CHECK_THROWS_AS(t.rec.watch(32, t.run, *t.material), InputError);
  t.rec.watch(-1, t.run, *t.material);
  // From the next step on the point's VE follows the run; an unwatched one is dropped.
  t.rec.unwatch(9);
  t.step();
  const RunSnapshot next = t.snapshot();
  REQUIRE(next.has_ve(5));
  check_same_ve(next.ve_of(5), t.dem().committed(5));
  CHECK(next.ve_of(5).step > after.ve_of(5).step);
  CHECK_FALSE(next.has_ve(9));
}

TEST_CASE("frame: a recorder watching nothing copies no VE", "[frame][slow]") {
  TinyRun t("femxdem-tiny");
  const RunSnapshot s = t.snapshot();
  REQUIRE(s.has_ves());
  for (const auto& v : *s.ve) CHECK(v == nullptr);
  CHECK(s.normals_initial->size() == 32);
}

TEST_CASE("frame: steps accepted unconverged are marked on the response curve", "[frame]") {
  TinyRun t("elastic-biaxial");
  t.step();
  t.step();
  {
    const RunSnapshot s = t.snapshot();
    CHECK(s.global.series.size() == 2);  // all converged: no marker series
  }
  // As newton.accept_unconverged would have committed it.
  t.run.history[1].converged = false;
  const RunSnapshot s = t.snapshot();
  REQUIRE(s.global.series.size() == 3);
  const PlotSeries& m = s.global.series[2];
  CHECK(m.label == "unconverged");
  CHECK_FALSE(m.line);
  CHECK(m.marker_px > 0);
  REQUIRE(m.x.size() == 1);
  CHECK(m.x[0] == Approx(100 * t.run.history[1].eps11));
  CHECK(m.y[0] == Approx(t.run.history[1].q_over_sigma3));
}

namespace {

// Two snapshots show the same step alike: mesh, points, fields, watched VEs.
void check_same_view(const RunSnapshot& a, const RunSnapshot& b) {
  CHECK(a.step == b.step);
  CHECK(a.eps11 == b.eps11);
  REQUIRE(a.nodes.size() == b.nodes.size());
  for (std::size_t k = 0; k < a.nodes.size(); ++k) CHECK(a.nodes[k] == b.nodes[k]);
  REQUIRE(a.gauss_points.size() == b.gauss_points.size());
  for (std::size_t k = 0; k < a.gauss_points.size(); ++k)
    CHECK(a.gauss_points[k] == b.gauss_points[k]);
  REQUIRE(a.fields.size() == b.fields.size());
  for (std::size_t f = 0; f < a.fields.size(); ++f) CHECK(a.fields[f].values == b.fields[f].values);
  REQUIRE(a.arrows.size() == b.arrows.size());
  CHECK(a.has_ves() == b.has_ves());
}

}  // namespace

TEST_CASE("frame: the timeline shows any past step as it was when it was live", "[frame][slow]") {
  TinyRun t("femxdem-tiny", {5});
  std::vector<RunSnapshot> live{t.snapshot()};
  for (int k = 0; k < 3; ++k) {
    t.step();
    live.push_back(t.snapshot());
  }
  const RunSnapshot now = t.snapshot();
  REQUIRE(now.history.size() == 4);
  REQUIRE(now.ve_history.size() == 4);
  for (int k = 0; k < 3; ++k) {
    const RunSnapshot past = snapshot_at_step(now, k);
    INFO("step " << k);
    CHECK(past.shown == k);
    CHECK(past.shown_index() == k);
    check_same_view(past, live[static_cast<std::size_t>(k)]);
    // The watched point's VE of that step, not the live one.
    REQUIRE(past.has_ve(5));
    check_same_ve(past.ve_of(5), live[static_cast<std::size_t>(k)].ve_of(5));
    CHECK_FALSE(past.ve_of(5).step == now.ve_of(5).step);
    // Plots mark the step shown; the curves keep everything computed since.
    const PlotFrame g = run_global_plot(past);
    const PlotFrame g_live = run_global_plot(live[static_cast<std::size_t>(k)]);
    CHECK(g.series.front().x.size() == now.global.series.front().x.size());
    CHECK(g.series.front().current == g_live.series.front().current);
    const auto pp = run_point_plots(past, 5);
    REQUIRE_FALSE(pp.empty());
    CHECK(pp.front().series.front().current == k);
  }
  // The last entry (or one out of range) is the live state itself.
  CHECK(snapshot_at_step(now, 3).shown == -1);
  CHECK(snapshot_at_step(now, 99).shown == -1);
  CHECK(run_point_plots(now, 5).front().series.front().current == 3);
}

TEST_CASE("frame: the timeline's VEs stay within their memory budget, the live one always kept",
          "[frame][slow]") {
  TinyRun t("femxdem-tiny", {0, 1});
  const std::uint64_t one_step = t.rec.ve_history_bytes();  // two VEs at step 0
  REQUIRE(one_step > 0);
  t.rec.set_ve_history_budget(2 * one_step + one_step / 2);  // room for two steps' VEs
  for (int k = 0; k < 3; ++k) t.step();
  const RunSnapshot s = t.snapshot();
  REQUIRE(s.ve_history.size() == 4);
  CHECK_FALSE(s.ve_history[0]);
  CHECK_FALSE(s.ve_history[1]);
  CHECK(s.ve_history[2]);
  CHECK(s.ve_history[3]);
  CHECK(t.rec.ve_history_bytes() <= 2 * one_step + one_step / 2);
  // A dropped step still shows its fields; its VEs are simply absent.
  const RunSnapshot past = snapshot_at_step(s, 0);
  CHECK(past.has_ves());
  CHECK_FALSE(past.has_ve(0));
  // A budget below one step keeps the live step's VEs all the same.
  TinyRun u("femxdem-tiny", {0});
  u.rec.set_ve_history_budget(1);
  u.step();
  u.step();
  const RunSnapshot s2 = u.snapshot();
  REQUIRE(s2.ve_history.size() == 3);
  CHECK_FALSE(s2.ve_history[0]);
  CHECK_FALSE(s2.ve_history[1]);
  CHECK(s2.ve_history[2]);
  CHECK(s2.has_ve(0));
}

TEST_CASE("frame: the solver's fields and view agree with what Newton measured", "[frame][slow]") {
  TinyRun t("femxdem-tiny", {9});
  t.rec.attach(t.run);
  for (int k = 0; k < 3; ++k) t.step();
  const RunSnapshot s = t.snapshot();
  // The out-of-balance field: its root sum of squares is 100·FNORM/RNORM of
  // the committed iterate, the ratio macro.csv reports for that step.
  const int oob = run_field_index(s, "out_of_balance");
  REQUIRE(oob >= 0);
  double sum2 = 0;
  for (double v : s.fields[static_cast<std::size_t>(oob)].values) sum2 += v * v;
  CHECK(std::sqrt(sum2) == Approx(100 * t.run.history.back().force_ratio).epsilon(1e-9));
  CHECK(t.run.history.back().force_ratio <= s.tol_force);
  // The strain increment invariant is the invariant of the last step's ΔF (symmetric part).
  const int dinv = run_field_index(s, "deps_invariant");
  REQUIRE(dinv >= 0);
  const auto g = fem::biaxial_gauss_records(t.run, *t.material);
  for (std::size_t p = 0; p < g.size(); ++p) {
    Mat2 de;
    de << g[p].de11, g[p].de12, g[p].de12, g[p].de22;
    // Plane strain: e33 = 0, so the deviator has −tr/3 out of plane too.
    const double t3 = de.trace() / 3;
    const Mat2 d3 = de - t3 * Mat2::Identity();
    const double inv = std::sqrt(2.0 / 3.0 * (d3.squaredNorm() + t3 * t3));
    CHECK(s.fields[static_cast<std::size_t>(dinv)].values[p] == Approx(100 * inv).margin(1e-12));
  }
  // Bonds broken in each step add up to the bonds broken by the end.
  const int blast = run_field_index(s, "broken_last_step");
  REQUIRE(blast >= 0);
  for (std::int32_t p = 0; p < 32; ++p) {
    double sum = 0;
    for (int k = 0; k <= 3; ++k)
      sum += snapshot_at_step(s, k)
                 .fields[static_cast<std::size_t>(blast)]
                 .values[static_cast<std::size_t>(p)];
    const auto broken = [&](int k) {
      return s.history[static_cast<std::size_t>(k)]->at(p, kColBrokenInter) +
             s.history[static_cast<std::size_t>(k)]->at(p, kColBrokenIntra);
    };
    CHECK(sum == broken(3) - broken(0));
  }
  // The solver record of each step: its attempts and iterations as the run's history says.
  for (int k = 1; k <= 3; ++k) {
    const StepSolver& v = s.history[static_cast<std::size_t>(k)]->solver;
    const fem::MacroRecord& h = t.run.history[static_cast<std::size_t>(k)];
    CHECK(v.substeps == 1);
    CHECK(v.iterations == h.newton_iterations);
    CHECK(v.converged);
    REQUIRE_FALSE(v.attempts.empty());
    CHECK(v.attempts.back().outcome == "converged");
    CHECK(v.attempts.back().force_ratio.back() == h.force_ratio);
    CHECK(v.ve_calls > 0);
    const PlotFrame plot = run_solver_plot(snapshot_at_step(s, k));
    CHECK(plot.series.front().y.size() == v.attempts.back().force_ratio.size());
  }
  CHECK(run_solver_summary(snapshot_at_step(s, 0)) == "step 0: initial state");
  CHECK(run_solver_summary(s).find("converged") != std::string::npos);
}
