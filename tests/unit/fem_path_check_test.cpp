// newton.restart_check (the path error of a committed step) and the
// tangent.freeze rule of cto_aeo, on closed-form toys whose answers are known:
// a path-independent material whose trials continue re-runs to exactly its
// converged residual; one whose continued iterates carry an event (a stress
// offset) that a ramp from the committed state lacks re-runs to the residual
// of that offset alone, in closed form; the check changes nothing committed;
// and a scripted law with a dip before a higher peak freezes the AEO at the
// dip (first_drop) or after the true peak (confirmed), refreshing it where q
// climbs past the level it froze at.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/linear_elastic.hpp"
#include "femxdem/frame/run_view.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

// Linear elastic in total small strain, σ = −p0·I + D:sym(F − I), whose
// trials continue (Material::continues_trials): an attempt's iterate is
// kept, and every advance after the attempt's first carries the event
// offset s0·I (a correction moved the point: in a DEM VE, a contact that
// slid or a bond that broke on the way), which the committed state then
// keeps. A ramp from the committed state has no such event: its stress is
// the iterate's less s0·I. With s0 = 0 the material is path-independent.
class EventElastic final : public Material {
 public:
  EventElastic(double E, double nu, double p0, double s0)
      : D_(linear_elastic_tangent(E, nu)), p0_(p0), s0_(s0) {}
  std::string name() const override { return "event_elastic"; }
  void allocate(const std::vector<PointInfo>& points) override {
    F_.assign(points.size(), Mat2::Identity());
    offset_.assign(points.size(), 0.0);
  }
  bool continues_trials() const override { return true; }
  void begin_attempt() override { advances_ = 0; }
  void mark_iterate() override {}
  void return_to_mark() override {}
  void trial(std::span<const TrialRequest> req, std::span<Mat2> sigma) override {
    for (std::size_t r = 0; r < req.size(); ++r)
      sigma[r] = stress(static_cast<std::size_t>(req[r].point), req[r].dF, iterate_offset());
  }
  void advance(std::span<const Mat2> dF, std::span<Mat2> sigma) override {
    ++advances_;
    for (std::size_t p = 0; p < dF.size(); ++p) sigma[p] = stress(p, dF[p], iterate_offset());
  }
  WorkCounters evaluate_from_committed(std::span<const Mat2> dF, std::span<Mat2> sigma) override {
    for (std::size_t p = 0; p < dF.size(); ++p) sigma[p] = stress(p, dF[p], 0.0);
    ++from_committed_calls;
    return {static_cast<std::int64_t>(dF.size()), 0, 0, 0};
  }
  void commit(std::span<const Mat2> dF) override {
    const double extra = iterate_offset();
    for (std::size_t p = 0; p < F_.size(); ++p) {
      F_[p] = (Mat2::Identity() + dF[p]) * F_[p];
      offset_[p] += extra;
    }
    advances_ = 0;
  }
  void committed_stress(std::span<Mat2> sigma) const override {
    for (std::size_t p = 0; p < F_.size(); ++p) sigma[p] = stress(p, Mat2::Zero(), 0.0);
  }
  bool has_elastic_operator() const override { return true; }
  void elastic_operator(std::span<Tangent4> C) const override {
    for (auto& c : C) c = D_;
  }
  int from_committed_calls = 0;

 private:
  double iterate_offset() const { return advances_ >= 2 ? s0_ : 0.0; }
  Mat2 stress(std::size_t p, const Mat2& dF, double extra) const {
    const Mat2 H = (Mat2::Identity() + dF) * F_[p] - Mat2::Identity();
    const Mat2 e = 0.5 * (H + H.transpose());
    const Eigen::Vector4d s = D_ * Eigen::Vector4d(e(0, 0), e(0, 1), e(1, 0), e(1, 1));
    Mat2 sig;
    sig << s(0) - p0_, s(1), s(2), s(3) - p0_;
    return sig + (offset_[p] + extra) * Mat2::Identity();
  }
  Tangent4 D_;
  double p0_, s0_;
  int advances_ = 0;
  std::vector<Mat2> F_;
  std::vector<double> offset_;
};

BiaxialConfig path_config(int nx, int ny, double target, double step, bool check) {
  BiaxialConfig c = fem_test::tight_config(nx, ny, target, step);
  c.tangent.operator_ = TangentStrategy::Elastic;
  c.newton.restart_check = check;
  return c;
}

}  // namespace

TEST_CASE("restart_check: a path-independent material re-runs to its converged residual",
          "[fem][path]") {
  EventElastic mat(100.0, 0.3, 1.0, 0.0);
  BiaxialRun run = biaxial_start(path_config(2, 4, 4e-3, 1e-3, true), mat);
  REQUIRE(fem_test::run_to_end(run, mat).empty());
  REQUIRE(run.history.size() == 5);
  CHECK(std::isnan(run.history[0].restart_force_ratio));  // step 0: nothing solved
  for (std::size_t k = 1; k < run.history.size(); ++k) {
    const MacroRecord& r = run.history[k];
    CAPTURE(k, r.force_ratio, r.restart_force_ratio);
    // The stress is a function of the total F alone: the ramp from the
    // committed state gives the iterate's stress, bit for bit.
    CHECK(r.restart_force_ratio == r.force_ratio);
    CHECK(r.restart_ve_calls == static_cast<std::int64_t>(run.problem.mesh.gauss_count()));
  }
  CHECK(mat.from_committed_calls == 4);
}

TEST_CASE("restart_check: the re-run's residual is the path event's, in closed form",
          "[fem][path]") {
  // One element, homogeneous: the converged iterate carries s0·I that the
  // ramp from the committed state lacks, so the re-run's residual is the
  // internal force of a uniform −s0·I on the current rectangle w × h. With
  // the Q8 edge weights 1/6, 4/6, 1/6 of an edge's length: the free DOFs
  // (the x of the six side nodes) carry ±s0·h·(1/6, 4/6, 1/6), FNORM =
  // s0·h·√(2·18/36) = s0·h; the fixed y DOFs of top and base carry the
  // re-run's axial stress the same way, RNORM = |σ_yy − s0|·w.
  const double s0 = 1e-2;
  EventElastic mat(100.0, 0.3, 1.0, s0);
  BiaxialConfig c = path_config(1, 1, 2e-3, 1e-3, true);
  c.width = 1.0;
  c.height = 2.0;
  BiaxialRun run = biaxial_start(c, mat);
  for (int step = 1; step <= 2; ++step) {
    fem::biaxial_advance(run, mat);
    const MacroRecord& r = run.history.back();
    REQUIRE(r.converged);
    const Mesh& m = run.problem.mesh;
    const double w = run.fem.x[m.top.back()].x() - run.fem.x[m.top.front()].x();
    const double h = run.fem.x[m.top.front()].y() - run.fem.x[m.base.front()].y();
    std::vector<Mat2> sigma(m.gauss_count());
    mat.committed_stress(sigma);  // the converged iterate's, offset included
    const double expected = s0 * h / (std::fabs(sigma[0](1, 1) - s0) * w);
    CAPTURE(step, r.force_ratio, r.restart_force_ratio, expected);
    CHECK(r.force_ratio <= c.newton.tol_force);
    CHECK(r.restart_force_ratio == Approx(expected).epsilon(1e-6));
    CHECK(r.restart_force_ratio > 100 * c.newton.tol_force);  // the path error is seen
  }
}

TEST_CASE("restart_check changes nothing that is committed", "[fem][path]") {
  auto history = [](bool check) {
    EventElastic mat(100.0, 0.3, 1.0, 1e-3);
    BiaxialRun run = biaxial_start(path_config(2, 4, 3e-3, 1e-3, check), mat);
    REQUIRE(fem_test::run_to_end(run, mat).empty());
    std::vector<Mat2> sigma(run.problem.mesh.gauss_count());
    mat.committed_stress(sigma);
    return std::make_pair(run.history, sigma);
  };
  const auto [on, s_on] = history(true);
  const auto [off, s_off] = history(false);
  REQUIRE(on.size() == off.size());
  for (std::size_t k = 1; k < on.size(); ++k) {
    CHECK(std::isfinite(on[k].restart_force_ratio));
    CHECK(std::isnan(off[k].restart_force_ratio));
    CHECK(on[k].eps11 == off[k].eps11);
    CHECK(on[k].q_over_sigma3 == off[k].q_over_sigma3);
    CHECK(on[k].eps_v == off[k].eps_v);
    CHECK(on[k].force_ratio == off[k].force_ratio);
    CHECK(on[k].newton_iterations == off[k].newton_iterations);
    CHECK(on[k].ve_calls == off[k].ve_calls);  // the re-run's cost is its own column
  }
  for (std::size_t p = 0; p < s_on.size(); ++p)
    CHECK(std::memcmp(s_on[p].data(), s_off[p].data(), sizeof(double) * 4) == 0);
}

TEST_CASE("restart_check: the explorer's solver line shows the step's path error",
          "[fem][path][frame]") {
  EventElastic mat(100.0, 0.3, 1.0, 1e-2);
  BiaxialRun run = biaxial_start(path_config(1, 1, 2e-3, 1e-3, true), mat);
  frame::RunRecorder rec;
  rec.record(run, mat);
  for (int k = 0; k < 2; ++k) {
    biaxial_advance(run, mat);
    rec.record(run, mat);
  }
  frame::RunSnapshot s;
  rec.fill(run, s);
  REQUIRE(s.history.size() == 3);
  CHECK(std::isnan(s.history[0]->solver.restart_force_ratio));
  for (std::size_t k = 1; k < 3; ++k)
    CHECK(s.history[k]->solver.restart_force_ratio == run.history[k].restart_force_ratio);
  char want[64];
  std::snprintf(want, sizeof want, "path error (re-run FNORM/RNORM) %.3g",
                run.history[2].restart_force_ratio);
  CHECK_THAT(frame::run_solver_summary(s), Catch::Contains(want));
}

namespace {

// A scripted axial law (fem_test::AxialLawToy): the axial compressive
// stress less σ3 is g(e), piecewise linear through the knots below, so a
// homogeneous test's q/σ3 is g(ε11) with σ3 = 1: a rise to 2.0 at 1 %, a
// one-step dip to 1.95, a climb past it to the true peak 2.6 at 3 %, and a
// softening after it.
class DipThenPeakToy final : public fem_test::AxialLawToy {
 public:
  DipThenPeakToy() : AxialLawToy(100.0, 0.3, 1.0) {}
  std::string name() const override { return "dip_then_peak_toy"; }
  static double g(double e) {
    static const double k[][2] = {{0.0, 0.0},    {0.010, 2.0}, {0.011, 1.95},
                                  {0.012, 2.05}, {0.030, 2.6}, {0.040, 2.45}};
    if (e <= 0) return 0;
    for (std::size_t i = 1; i < std::size(k); ++i)
      if (e <= k[i][0])
        return k[i - 1][1] + (k[i][1] - k[i - 1][1]) * (e - k[i - 1][0]) / (k[i][0] - k[i - 1][0]);
    return 2.45;
  }

 private:
  double axial_term(double e) const override { return Ep_ * e - g(e); }
};

struct FreezeRun {
  std::vector<MacroRecord> rows;
  std::vector<int> freezes, refreshes;  // rows where aeo_frozen turned on / off
};

// Loaded to `target`: a frozen operator on a homogeneous softening branch
// (a negative tangent) lets the element-to-element differences grow, so the
// runs stop a step or two after the freeze they test.
FreezeRun run_freeze(FreezeRule rule, int confirm_steps, double target,
                     std::vector<AttemptOutcome>* outcomes = nullptr) {
  BiaxialConfig c = fem_test::tight_config(1, 2, target, 1e-3);
  c.tangent.operator_ = TangentStrategy::CtoThenAeo;
  c.tangent.freeze = rule;
  c.tangent.confirm_drop = 0.01;
  c.tangent.confirm_steps = confirm_steps;
  c.newton.tol_force = 1e-8;
  c.newton.tol_disp = 1e-8;
  DipThenPeakToy mat;
  BiaxialRun run = biaxial_start(c, mat);
  if (outcomes)
    run.on_attempt = [outcomes](const StepReport&, double, AttemptOutcome o) {
      outcomes->push_back(o);
    };
  const std::string failure = fem_test::run_to_end(run, mat);
  INFO(failure);
  REQUIRE(failure.empty());
  FreezeRun out{run.history, {}, {}};
  for (std::size_t k = 1; k < out.rows.size(); ++k) {
    if (out.rows[k].aeo_frozen && !out.rows[k - 1].aeo_frozen)
      out.freezes.push_back(static_cast<int>(k));
    if (!out.rows[k].aeo_frozen && out.rows[k - 1].aeo_frozen)
      out.refreshes.push_back(static_cast<int>(k));
  }
  return out;
}

// The largest q/σ3 of rows [from, to).
double max_q(const std::vector<MacroRecord>& rows, std::size_t from, std::size_t to) {
  double q = -INFINITY;
  for (std::size_t k = from; k < to && k < rows.size(); ++k) q = std::max(q, rows[k].q_over_sigma3);
  return q;
}

}  // namespace

TEST_CASE("tangent.freeze: first_drop freezes at the dip, confirmed after the true peak",
          "[fem][path]") {
  // The script itself, as the test reads it: q/σ3 follows g (the rows are
  // steps of 1e-3, no cuts).
  const FreezeRun first = run_freeze(FreezeRule::FirstDrop, 2, 0.032);
  REQUIRE(first.rows.size() == 33);
  for (int k : {5, 10, 11, 12, 30, 31})
    CHECK(first.rows[k].q_over_sigma3 == Approx(DipThenPeakToy::g(k * 1e-3)).epsilon(1e-3));

  // first_drop: frozen at the end of the dip's row 11, then the true peak
  // (2.6, 30 % above the level it froze at) is climbed on the AEO.
  REQUIRE(first.freezes == std::vector<int>{11});
  CHECK(first.refreshes.empty());
  CHECK(first.rows[12].op == "aeo");
  CHECK(max_q(first.rows, 12, first.rows.size()) > 1.01 * max_q(first.rows, 0, 12));

  // confirmed (two rows below the maximum by more than 1 %): the dip is one
  // row, so the CTO serves through it; the peak at row 30 is confirmed at
  // row 33 (rows 32 and 33 are more than 1 % below it), where the run stops
  // (run_freeze).
  const FreezeRun conf = run_freeze(FreezeRule::Confirmed, 2, 0.033);
  REQUIRE(conf.rows.size() == 34);
  CHECK(conf.freezes == std::vector<int>{33});
  CHECK(conf.refreshes.empty());
  for (int k = 1; k <= 33; ++k) CHECK(conf.rows[static_cast<std::size_t>(k)].op == "cto");
  // The level it froze at is the script's true peak.
  CHECK(max_q(conf.rows, 0, 34) == Approx(2.6).epsilon(1e-3));
}

TEST_CASE("tangent.freeze confirmed: a climb past the frozen level is redone on the CTO",
          "[fem][path]") {
  // One row below the floor confirms (confirm_steps 1): frozen at the dip
  // (row 11, level 2.0). Row 12 (2.05) climbs past 2.0·1.01 when solved on
  // the AEO, so it is solved again on the CTO before it is committed (one
  // "unfrozen" attempt): no committed row climbs on the operator frozen at
  // the dip. The CTO serves on, and the operator freezes again once the true
  // peak is confirmed, at row 32 (the run ends there: run_freeze).
  std::vector<AttemptOutcome> outcomes;
  const FreezeRun r = run_freeze(FreezeRule::Confirmed, 1, 0.032, &outcomes);
  REQUIRE(r.rows.size() == 33);
  CHECK(r.freezes == std::vector<int>{11, 32});
  CHECK(r.refreshes == std::vector<int>{12});
  CHECK(std::count(outcomes.begin(), outcomes.end(), AttemptOutcome::Unfrozen) == 1);
  for (int k = 12; k <= 32; ++k) CHECK(r.rows[static_cast<std::size_t>(k)].op == "cto");
  // The redone row is the script's (the trial q/σ3 the climb test read is
  // the one committed).
  CHECK(r.rows[12].q_over_sigma3 == Approx(DipThenPeakToy::g(0.012)).epsilon(1e-3));
  CHECK(max_q(r.rows, 0, 33) == Approx(2.6).epsilon(1e-3));
}
