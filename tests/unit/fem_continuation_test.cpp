// Newton iterates that continue from the last iterate (material.trial_start
// "last_iterate", docs/solver.md) and the previous-step predictor: the DEM
// material applies exactly the correction, commits the last iterate, and
// starts again from the committed VE at each attempt; on a material whose
// re-run answers are noisy the restart never gets under the noise floor while
// the continued iterates converge; after a closed-form peak the previous-step
// predictor needs fewer iterations than the tangent one, to the same answer.
#include <Eigen/Dense>
#include <bit>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>

#include "dem_test_helpers.hpp"
#include "fem_test_helpers.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/linear_elastic.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

bool same_bits(const Mat2& a, const Mat2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

Mat2 symmetric(const Mat2& s) {
  return 0.5 * (s + s.transpose());
}

// A macro-like increment of point p (compression along y, some shear).
Mat2 increment(double size, double shear) {
  Mat2 d;
  d << 0.4 * size, shear, 0.0, -size;
  return d;
}

// Linear elasticity plus a term standing for a granular VE's events (a
// contact that slides, a bond that breaks, docs/solver.md): an isotropic
// stress offset drawn from the bits of the deformation that produced it.
// Re-run from the committed state, any change of ΔF, however small, draws a
// new offset of size `noise`; continued from the last iterate, only the
// correction draws one, scaled by its size relative to `scale` (an event
// needs deformation to happen), and the iterate's offset stays.
class EventfulElastic final : public Material {
 public:
  EventfulElastic(double E, double nu, double p0, double noise, double scale, bool continues)
      : D_(linear_elastic_tangent(E, nu)),
        p0_(p0),
        noise_(noise),
        scale_(scale),
        continues_(continues) {}
  std::string name() const override { return "eventful_elastic"; }
  void allocate(const std::vector<PointInfo>& points) override {
    F_.assign(points.size(), Mat2::Identity());
    offset_.assign(points.size(), 0.0);
  }
  bool continues_trials() const override { return continues_; }
  void begin_attempt() override { iterate_.clear(); }
  void trial(std::span<const TrialRequest> req, std::span<Mat2> sigma) override {
    for (std::size_t r = 0; r < req.size(); ++r) {
      const auto p = static_cast<std::size_t>(req[r].point);
      sigma[r] = evaluate(p, req[r].dF).second;
    }
  }
  void advance(std::span<const Mat2> dF, std::span<Mat2> sigma) override {
    std::vector<Iterate> next(dF.size());
    for (std::size_t p = 0; p < dF.size(); ++p) {
      const auto [offset, s] = evaluate(p, dF[p]);
      next[p] = Iterate{dF[p], offset};
      sigma[p] = s;
    }
    if (continues_) iterate_ = std::move(next);
  }
  void commit(std::span<const Mat2> dF) override {
    for (std::size_t p = 0; p < F_.size(); ++p) {
      offset_[p] = continues_ && !iterate_.empty() && same_bits(iterate_[p].dF, dF[p])
                       ? iterate_[p].offset
                       : evaluate(p, dF[p]).first;
      F_[p] = (Mat2::Identity() + dF[p]) * F_[p];
    }
    iterate_.clear();
  }
  void committed_stress(std::span<Mat2> sigma) const override {
    for (std::size_t p = 0; p < F_.size(); ++p)
      sigma[p] = elastic(F_[p]) + offset_[p] * Mat2::Identity();
  }
  bool has_elastic_operator() const override { return true; }
  void elastic_operator(std::span<Tangent4> C) const override {
    for (auto& c : C) c = D_;
  }

 private:
  struct Iterate {
    Mat2 dF;
    double offset = 0;
  };
  // A value in [−1, 1) from the bits of m (any bit changed: another value).
  static double draw(const Mat2& m) {
    std::uint64_t h = 1469598103934665603ull;
    for (int k = 0; k < 4; ++k) {
      h ^= std::bit_cast<std::uint64_t>(m(k / 2, k % 2));
      h *= 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<double>(h >> 11) * 0x1.0p-53 * 2 - 1;
  }
  Mat2 elastic(const Mat2& F) const {
    const Mat2 H = F - Mat2::Identity();
    const Mat2 e = 0.5 * (H + H.transpose());
    const Eigen::Vector4d s = D_ * Eigen::Vector4d(e(0, 0), e(0, 1), e(1, 0), e(1, 1));
    Mat2 sig;
    sig << s(0) - p0_, s(1), s(2), s(3) - p0_;
    return sig;
  }
  std::pair<double, Mat2> evaluate(std::size_t p, const Mat2& dF) const {
    double offset;
    if (continues_ && !iterate_.empty()) {
      const Mat2 G = (Mat2::Identity() + dF) * (Mat2::Identity() + iterate_[p].dF).inverse() -
                     Mat2::Identity();
      offset = iterate_[p].offset + noise_ * draw(G) * std::min(1.0, G.norm() / scale_);
    } else {
      offset = offset_[p] + noise_ * draw(dF);
    }
    return {offset, elastic((Mat2::Identity() + dF) * F_[p]) + offset * Mat2::Identity()};
  }
  Tangent4 D_;
  double p0_, noise_, scale_;
  bool continues_;
  std::vector<Mat2> F_;
  std::vector<double> offset_;
  std::vector<Iterate> iterate_;
};

}  // namespace

TEST_CASE("continuing DEM trials apply only the correction and commit the last iterate",
          "[fem][dem]") {
  LoadedScene loaded = load_scene("femxdem-tiny");
  loaded.json["material"]["trial_start"] = "last_iterate";
  const MacroScene scene = parse_macro_scene(loaded);
  REQUIRE(scene.continue_trials());
  std::unique_ptr<Material> owned = make_macro_material(scene);
  auto& m = dynamic_cast<DemMaterial&>(*owned);
  REQUIRE(m.continues_trials());
  BiaxialRun run = biaxial_start(scene.config, m);
  const int np = static_cast<int>(run.fem.sigma.size());
  const dem::DriverSettings& driver = scene.ve.driver;
  const int p = 5;
  const dem::VeState committed = m.committed(p);

  std::vector<Mat2> dF1(np, increment(2e-3, 1e-4)), sigma(np);
  m.begin_attempt();
  m.advance(dF1, sigma);
  dem::VeState it1 = committed;
  dem::VeWorkspace ws;
  dem::apply_increment(m.model(), it1, ws, dF1[p], driver);
  CHECK(same_bits(sigma[p], symmetric(it1.stress)));

  // A trial of the same attempt starts from the iterate.
  const Mat2 dF2 = increment(2.2e-3, 1.5e-4);
  Mat2 s2;
  const TrialRequest req{p, dF2};
  m.trial({&req, 1}, {&s2, 1});
  dem::VeState it2 = it1;
  dem::apply_increment(
      m.model(), it2, ws,
      (Mat2::Identity() + dF2) * (Mat2::Identity() + dF1[p]).inverse() - Mat2::Identity(), driver);
  CHECK(same_bits(s2, symmetric(it2.stress)));

  // Restarting from the committed VE gives another answer (the re-run path).
  dem::VeState restart = committed;
  dem::apply_increment(m.model(), restart, ws, dF2, driver);
  CHECK_FALSE(same_bits(s2, symmetric(restart.stress)));

  // A new attempt forgets the iterate.
  m.begin_attempt();
  Mat2 s3;
  m.trial({&req, 1}, {&s3, 1});
  CHECK(same_bits(s3, symmetric(restart.stress)));

  // Commit takes the VE of the last advance, not a recomputation.
  m.begin_attempt();
  m.advance(dF1, sigma);
  std::vector<Mat2> dF3(np, increment(2.1e-3, 0.0)), sigma3(np);
  m.advance(dF3, sigma3);
  dem::VeState it3 = it1;
  dem::apply_increment(
      m.model(), it3, ws,
      (Mat2::Identity() + dF3[p]) * (Mat2::Identity() + dF1[p]).inverse() - Mat2::Identity(),
      driver);
  m.commit(dF3);
  CHECK(dem_test::state_differences(m.committed(p), it3).empty());
}

TEST_CASE(
    "tangent_relax_steps: a perturbation tangent's trials relax a fixed length, iterates to rest",
    "[fem][dem]") {
  LoadedScene loaded = load_scene("femxdem-tiny");
  loaded.json["material"]["trial_start"] = "last_iterate";
  loaded.json["driver"]["fixed_relax_steps"] = 0;
  loaded.json["driver"]["tangent_relax_steps"] = 330;  // rounded up to check_every (50): 350
  const MacroScene scene = parse_macro_scene(loaded);
  std::unique_ptr<Material> owned = make_macro_material(scene);
  auto& m = dynamic_cast<DemMaterial&>(*owned);
  BiaxialRun run = biaxial_start(scene.config, m);
  const int np = static_cast<int>(run.fem.sigma.size());
  const dem::DriverSettings& rest = scene.ve.driver;
  dem::DriverSettings fixed = rest;
  fixed.fixed_relax_steps = 330;
  const int p = 3;
  const dem::VeState committed = m.committed(p);
  dem::VeWorkspace ws;

  // The iterate (kept, then committed) relaxes to rest.
  std::vector<Mat2> dF1(np, increment(2e-3, 1e-4)), sigma(np);
  m.begin_attempt();
  m.advance(dF1, sigma);
  dem::VeState it1 = committed;
  const dem::IncrementReport r1 = dem::apply_increment(m.model(), it1, ws, dF1[p], rest);
  CHECK(same_bits(sigma[p], symmetric(it1.stress)));
  CHECK_FALSE(r1.capped);

  // A trial from it (a perturbation tangent's call) relaxes exactly 350 steps.
  const Mat2 dF2 = dF1[p] + Mat2{{1e-4, 0.0}, {0.0, 0.0}};
  Mat2 s2;
  const TrialRequest req{p, dF2};
  m.trial({&req, 1}, {&s2, 1});
  dem::VeState it2 = it1;
  const dem::IncrementReport r2 = dem::apply_increment(
      m.model(), it2, ws,
      (Mat2::Identity() + dF2) * (Mat2::Identity() + dF1[p]).inverse() - Mat2::Identity(), fixed);
  CHECK(r2.relax_steps == 350);
  CHECK(same_bits(s2, symmetric(it2.stress)));

  // The commit takes the rested iterate, not a trial.
  m.commit(dF1);
  CHECK(dem_test::state_differences(m.committed(p), it1).empty());

  // With a fixed relaxation for every call the key has nothing to do: refused.
  loaded.json["driver"]["fixed_relax_steps"] = 400;
  try {
    (void)parse_macro_scene(loaded);
    FAIL("tangent_relax_steps with fixed_relax_steps > 0 was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("tangent_relax_steps") != std::string::npos);
  }
}

TEST_CASE("re-run answers stall at their noise floor, continued iterates converge", "[fem]") {
  // Linear elasticity: with its own (exact) operator Newton needs two
  // iterations. The event offsets (1e-4·E) put a floor under a re-run
  // evaluation far above the tolerance.
  BiaxialConfig c = fem_test::tight_config(2, 4, 2e-3, 2e-3);
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::Elastic;
  c.newton.tol_force = 1e-8;
  c.newton.tol_disp = 1e-8;
  c.newton.max_iterations = 12;
  c.newton.max_cuts = 0;
  c.newton.divergence_factor = 0;
  auto first_step = [&](bool continues) {
    EventfulElastic mat(100.0, 0.3, 1.0, 1e-2, 2e-3, continues);
    BiaxialRun run = biaxial_start(c, mat);
    const Eigen::VectorXd du = fem_test::first_step_increment(run, c);
    StepSolution sol;
    return newton_solve_step(run.problem, run.dofs, c.newton, c.tangent, run.tangent, mat, run.fem,
                             du, sol);
  };
  const StepReport restart = first_step(false);
  const StepReport continued = first_step(true);
  std::vector<double> r, k;
  for (const auto& it : restart.history) r.push_back(it.force_ratio);
  for (const auto& it : continued.history) k.push_back(it.force_ratio);
  CAPTURE(r, k);
  CHECK_FALSE(restart.converged);
  CHECK(restart.failure_kind == FailureKind::MaxIterations);
  for (std::size_t i = 1; i < r.size(); ++i) CHECK(r[i] > 1e-5);  // never near the tolerance
  REQUIRE(continued.converged);
  CHECK(continued.iterations <= 8);
}

TEST_CASE("continued iterates: an unconverged attempt hands back its last iterate", "[fem]") {
  // The material holds only the last iterate; the best one cannot be
  // recomputed. One iteration allowed: the handed-back norms are the last.
  BiaxialConfig c = fem_test::tight_config(2, 4, 2e-3, 2e-3);
  c.tangent.operator_ = TangentStrategy::Elastic;
  c.newton.max_iterations = 3;
  c.newton.divergence_factor = 0;
  EventfulElastic mat(100.0, 0.3, 1.0, 1e-2, 1e-9, true);  // every correction draws a full event
  BiaxialRun run = biaxial_start(c, mat);
  const Eigen::VectorXd du = fem_test::first_step_increment(run, c);
  StepSolution sol;
  const StepReport rep = newton_solve_step(run.problem, run.dofs, c.newton, c.tangent, run.tangent,
                                           mat, run.fem, du, sol);
  REQUIRE_FALSE(rep.converged);
  REQUIRE(rep.history.size() == 3);
  CHECK(rep.force_ratio == rep.history.back().force_ratio);
  CHECK(rep.disp_ratio == rep.history.back().disp_ratio);
}

TEST_CASE("after a closed-form peak the previous-step predictor converges in fewer iterations",
          "[fem]") {
  // The toy softens past e_p = 2e-3 with slope k = 0.1·E; a rough top makes
  // the field non-homogeneous. The operator is frozen from the first
  // iteration (strategy aeo: the initial, elastic CTO), so it is far stiffer
  // than the softening material, as the AEO is after a DEM peak (and no
  // perturbation tangent meets the toy's kink at e_p).
  const double E = 100.0, nu = 0.3, ep = 2e-3, k = 10.0;
  auto run_with = [&](Predictor predictor, TopPlaten top = TopPlaten::Rough) {
    fem_test::SofteningToy mat(E, nu, 1.0, ep, k);
    BiaxialConfig c = fem_test::tight_config(2, 4, 5e-3, 5e-4);
    c.top_platen = top;
    c.tangent.operator_ = TangentStrategy::Aeo;
    c.tangent.epsilon = 1e-7;
    // Not tighter: a point whose strain sits on the toy's kink at e_p can
    // flip sides from one iteration to the next (a few 1e-6 in FNORM/RNORM).
    c.newton.tol_force = 1e-5;
    c.newton.tol_disp = 1e-5;
    c.newton.max_iterations = 200;
    c.newton.divergence_factor = 0;
    c.newton.predictor = predictor;
    BiaxialRun run = biaxial_start(c, mat);
    while (!biaxial_finished(run)) biaxial_advance(run, mat);
    return run;
  };
  const BiaxialRun tangent = run_with(Predictor::Tangent);
  const BiaxialRun previous = run_with(Predictor::PreviousStep);
  REQUIRE(tangent.history.size() == previous.history.size());
  int after_tangent = 0, after_previous = 0;
  for (std::size_t s = 1; s < tangent.history.size(); ++s) {
    CAPTURE(s);
    REQUIRE(tangent.history[s].converged);
    REQUIRE(previous.history[s].converged);
    // One solution: the predictor only changes the way to it.
    CHECK(previous.history[s].q_over_sigma3 ==
          Approx(tangent.history[s].q_over_sigma3).epsilon(1e-4));
    if (tangent.history[s].eps11 > ep + 1e-12) {  // the softening branch
      after_tangent += tangent.history[s].newton_iterations;
      after_previous += previous.history[s].newton_iterations;
    }
  }
  CAPTURE(after_tangent, after_previous);
  REQUIRE(after_tangent > 0);
  CHECK(after_previous * 3 <= after_tangent * 2);
  // With a smooth top the field is homogeneous and the softening branch is
  // the toy's closed form (small strain, O(ε)).
  const BiaxialRun smooth = run_with(Predictor::PreviousStep, TopPlaten::Smooth);
  const double Ep = E / (1 - nu * nu);
  CHECK(smooth.history.back().q_over_sigma3 == Approx(Ep * ep - k * 3e-3).epsilon(0.05));
}

TEST_CASE("a frozen operator's small corrections are not a small error: the estimated-error test",
          "[fem]") {
  // The softening toy with the frozen elastic operator after its peak (as the
  // AEO after a DEM peak): the iterations contract linearly, the correction
  // is a fraction of the distance still to go, and UNORM/DNORM ≤ tol stops
  // the step short of the solution; the estimated-error test stops within
  // its tolerance of it. One step on the softening branch, from one
  // committed state: the loose attempts are the first iterations of the
  // tight one (same operator, same start), whose end is the reference.
  const double E = 100.0, nu = 0.3, ep = 2e-3, k = 10.0;
  fem_test::SofteningToy mat(E, nu, 1.0, ep, k);
  BiaxialConfig c = fem_test::tight_config(2, 4, 4e-3, 5e-4);
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::Aeo;
  c.tangent.epsilon = 1e-7;
  c.newton.tol_force = 1e-7;  // the toy's kink at e_p stalls tighter ones
  c.newton.tol_disp = 1e-7;
  c.newton.max_iterations = 400;
  c.newton.divergence_factor = 0;
  BiaxialRun run = biaxial_start(c, mat);
  while (run.history.back().eps11 < ep + 1e-12) biaxial_advance(run, mat);
  const Eigen::VectorXd du_fixed = fem_test::first_step_increment(run, c);
  auto solve = [&](DispTest test, double tol_disp) {
    NewtonSettings ns = c.newton;
    ns.disp_test = test;
    ns.tol_disp = tol_disp;
    if (tol_disp > 1e-6) ns.tol_force = 0.5;  // only the displacement test decides
    TangentState tangent = run.tangent;
    StepSolution sol;
    const StepReport rep = newton_solve_step(run.problem, run.dofs, ns, c.tangent, tangent, mat,
                                             run.fem, du_fixed, sol);
    REQUIRE(rep.converged);
    return std::pair{sol.du, rep.iterations};
  };
  const auto [ref, n_ref] = solve(DispTest::Correction, 1e-7);
  const double tol = 1e-2;
  const auto [corr, n_corr] = solve(DispTest::Correction, tol);
  const auto [est, n_est] = solve(DispTest::EstimatedError, tol);
  const double e_corr = (corr - ref).norm() / ref.norm(), e_est = (est - ref).norm() / ref.norm();
  CAPTURE(n_ref, n_corr, n_est, e_corr, e_est);
  CHECK(n_ref > 20);          // linear convergence: many iterations
  CHECK(e_corr > 2 * tol);    // stopped short
  CHECK(e_est <= 1.5 * tol);  // within its tolerance
  CHECK(n_est < n_ref);
}

TEST_CASE("final_restarts: a converged continued attempt is re-run from the committed state",
          "[fem]") {
  // Small events (1e-5·E), a tolerance above their floor: the continued
  // iterates converge, the final ΔF is re-run from the committed state, that
  // re-run converges too, and what is committed is the re-run's answer: the
  // state a material that never continues commits for the same ΔF.
  BiaxialConfig c = fem_test::tight_config(2, 4, 2e-3, 2e-3);
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::Elastic;
  c.newton.tol_force = 1e-3;
  c.newton.tol_disp = 1e-3;
  c.newton.final_restarts = 1;
  EventfulElastic mat(100.0, 0.3, 1.0, 1e-5, 2e-3, true);
  BiaxialRun run = biaxial_start(c, mat);
  const Eigen::VectorXd du = fem_test::first_step_increment(run, c);
  StepSolution sol;
  const StepReport rep = newton_solve_step(run.problem, run.dofs, c.newton, c.tangent, run.tangent,
                                           mat, run.fem, du, sol);
  REQUIRE(rep.converged);
  int restarts = 0;
  for (const auto& it : rep.history) restarts += it.restart ? 1 : 0;
  CHECK(restarts == 1);
  CHECK(rep.history.back().restart);
  CHECK(rep.history.back().unorm == 0);

  EventfulElastic once(100.0, 0.3, 1.0, 1e-5, 2e-3, false);
  BiaxialRun other = biaxial_start(c, once);
  mat.commit(sol.dF);
  once.commit(sol.dF);
  std::vector<Mat2> a(sol.dF.size()), b(sol.dF.size());
  mat.committed_stress(a);
  once.committed_stress(b);
  for (std::size_t p = 0; p < a.size(); ++p) CHECK(same_bits(a[p], b[p]));

  // Off (the default), the same attempt commits its last continued iterate.
  c.newton.final_restarts = 0;
  EventfulElastic plain(100.0, 0.3, 1.0, 1e-5, 2e-3, true);
  BiaxialRun third = biaxial_start(c, plain);
  const StepReport rep0 = newton_solve_step(third.problem, third.dofs, c.newton, c.tangent,
                                            third.tangent, plain, third.fem, du, sol);
  REQUIRE(rep0.converged);
  for (const auto& it : rep0.history) CHECK_FALSE(it.restart);
}

namespace {

// The softening toy past e_p (slope −k) in a rough-top biaxial test, the
// operator frozen from the first iteration (strategy aeo: elastic, far
// stiffer than the branch past the peak, as the AEO after a DEM peak), no
// cuts; with newton.refresh_on_stall = refresh. Counts the refreshed CTOs
// and the attempts that dropped one for the frozen operator again.
struct RefreshToyRun {
  BiaxialRun run;
  std::string failure;  // the SimulationError that stopped it, if any
  int refreshes = 0, drops = 0;
  // Iterates whose evaluation failed under a refreshed CTO, and of those the
  // ones taken back (all of them, with the take-back).
  int material_failures = 0, material_failures_taken_back = 0;
};

// The softening toy whose trials continue and remember their violent
// iterates, as a DEM VE remembers the bonds an overshooting iterate broke: a
// correction whose ΔF change exceeds `big` leaves a scar, an isotropic
// pressure `scar` that stays in the iterate and is committed with it. Small
// corrections (a frozen operator's) leave none. honour_return = false stands
// for a material that cannot take its iterates back: return_to_mark keeps
// the scars (what the solver did before it called return_to_mark).
class ScarredToy final : public Material {
 public:
  ScarredToy(double k, double big, double scar, bool honour_return)
      : toy_(100.0, 0.3, 1.0, 2e-3, k), big_(big), scar_(scar), honour_(honour_return) {}
  // Instead of a scar, a violent correction makes the iterate's evaluation
  // fail, as a DEM VE ends in a runaway overlap under a strain far past the
  // band's (SimulationError; the iterate is left as it was).
  void fail_on_violent(bool on) { fail_ = on; }
  std::string name() const override { return "scarred_toy"; }
  void allocate(const std::vector<PointInfo>& points) override {
    toy_.allocate(points);
    committed_.assign(points.size(), 0.0);
  }
  bool continues_trials() const override { return true; }
  void begin_attempt() override {
    iterate_.clear();
    marked_.clear();
  }
  void mark_iterate() override { marked_ = iterate_; }
  void return_to_mark() override {
    if (honour_) iterate_ = marked_;
  }
  void trial(std::span<const TrialRequest> req, std::span<Mat2> sigma) override {
    for (std::size_t r = 0; r < req.size(); ++r)
      sigma[r] = evaluate(static_cast<std::size_t>(req[r].point), req[r].dF).second;
  }
  void advance(std::span<const Mat2> dF, std::span<Mat2> sigma) override {
    if (fail_)
      for (std::size_t p = 0; p < dF.size(); ++p)
        if ((dF[p] - (iterate_.empty() ? Mat2::Zero() : iterate_[p].dF)).norm() > big_)
          throw SimulationError("scarred_toy: runaway at point " + std::to_string(p));
    std::vector<Iterate> next(dF.size());
    for (std::size_t p = 0; p < dF.size(); ++p) {
      const auto [scars, s] = evaluate(p, dF[p]);
      next[p] = Iterate{dF[p], scars};
      sigma[p] = s;
    }
    iterate_ = std::move(next);
  }
  void commit(std::span<const Mat2> dF) override {
    for (std::size_t p = 0; p < committed_.size(); ++p)
      committed_[p] = !iterate_.empty() && same_bits(iterate_[p].dF, dF[p])
                          ? iterate_[p].scars
                          : evaluate(p, dF[p]).first;
    toy_.commit(dF);
    iterate_.clear();
  }
  void committed_stress(std::span<Mat2> sigma) const override {
    toy_.committed_stress(sigma);
    for (std::size_t p = 0; p < sigma.size(); ++p)
      sigma[p] -= scar_ * committed_[p] * Mat2::Identity();
  }
  bool has_elastic_operator() const override { return true; }
  void elastic_operator(std::span<Tangent4> C) const override {
    for (auto& c : C) c = toy_.elastic();
  }

 private:
  struct Iterate {
    Mat2 dF;
    double scars = 0;
  };
  // (scars, stress) after dF from the iterate (or the committed state).
  std::pair<double, Mat2> evaluate(std::size_t p, const Mat2& dF) const {
    const bool from_iterate = !iterate_.empty();
    const Mat2 last = from_iterate ? iterate_[p].dF : Mat2::Zero();
    double scars = from_iterate ? iterate_[p].scars : committed_[p];
    if ((dF - last).norm() > big_) scars += 1;
    Mat2 s;
    const TrialRequest req{static_cast<int>(p), dF};
    toy_.trial(std::span<const TrialRequest>(&req, 1), std::span<Mat2>(&s, 1));
    return {scars, s - scar_ * scars * Mat2::Identity()};
  }
  mutable fem_test::SofteningToy toy_;
  double big_, scar_;
  bool honour_, fail_ = false;
  std::vector<double> committed_;
  std::vector<Iterate> iterate_, marked_;
};

RefreshToyRun run_refresh_toy(double k, int refresh, int max_iterations,
                              StallTest stall_test = StallTest::Last,
                              Material* material = nullptr) {
  const double E = 100.0, nu = 0.3, ep = 2e-3;
  fem_test::SofteningToy toy(E, nu, 1.0, ep, k);
  Material& mat = material ? *material : toy;
  BiaxialConfig c = fem_test::tight_config(2, 4, 5e-3, 5e-4);
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::Aeo;
  c.tangent.epsilon = 1e-7;
  c.newton.tol_force = 1e-5;  // the toy's kink stalls tighter ones (above)
  c.newton.tol_disp = 1e-5;
  c.newton.max_iterations = max_iterations;
  c.newton.max_cuts = 0;
  c.newton.divergence_factor = 0;
  c.newton.refresh_on_stall = refresh;
  c.newton.stall_test = stall_test;
  RefreshToyRun out{biaxial_start(c, mat), "", 0, 0};
  out.run.on_attempt = [&out](const StepReport& rep, double, AttemptOutcome) {
    for (std::size_t i = 0; i < rep.history.size(); ++i) {
      out.refreshes += rep.history[i].refreshed ? 1 : 0;
      if (rep.history[i].material_failed) {
        ++out.material_failures;
        if (rep.history[i].returned && std::isinf(rep.history[i].force_ratio))
          ++out.material_failures_taken_back;
      }
      if (i > 0 && rep.history[i - 1].op == Operator::Cto && rep.history[i].op == Operator::Aeo)
        ++out.drops;
    }
  };
  out.failure = fem_test::run_to_end(out.run, mat);
  return out;
}

// `got` converged every step to `want`'s q/σ3 (the same step count).
void check_same_converged_run(const RefreshToyRun& got, const RefreshToyRun& want) {
  REQUIRE(got.run.history.size() == want.run.history.size());
  for (std::size_t s = 1; s < want.run.history.size(); ++s) {
    CAPTURE(s);
    CHECK(got.run.history[s].converged);
    CHECK(got.run.history[s].q_over_sigma3 ==
          Approx(want.run.history[s].q_over_sigma3).epsilon(1e-4));
  }
}

}  // namespace

TEST_CASE("refresh_on_stall: a frozen operator stalling on a plateau gets a CTO and converges",
          "[fem]") {
  // A near-plastic slope past e_p (+0.02·E': k = −2): the frozen operator is
  // 50 times stiffer than the plateau, as the AEO is where a DEM band slides
  // at its residual strength. Its corrections contract the residual by about
  // 1 % per iteration: 200 iterations do not converge a step. A CTO computed
  // where the residual stalls is the toy's tangent off its kink, and the
  // step converges in a few more. The reference is the frozen operator given
  // 1 000 iterations.
  const RefreshToyRun frozen = run_refresh_toy(-2.0, 0, 200);
  const RefreshToyRun refresh = run_refresh_toy(-2.0, 3, 200);
  const RefreshToyRun ref = run_refresh_toy(-2.0, 0, 1000);
  CAPTURE(frozen.failure, refresh.failure, ref.failure);
  CHECK(frozen.failure.find("no convergence in 200 iterations") != std::string::npos);
  CHECK(frozen.refreshes == 0);
  REQUIRE(refresh.failure.empty());
  REQUIRE(ref.failure.empty());
  CHECK(refresh.refreshes > 0);
  REQUIRE(refresh.run.history.size() == ref.run.history.size());
  int it_refresh = 0, it_ref = 0;
  for (std::size_t s = 1; s < ref.run.history.size(); ++s) {
    CAPTURE(s);
    CHECK(refresh.run.history[s].converged);
    CHECK(refresh.run.history[s].q_over_sigma3 ==
          Approx(ref.run.history[s].q_over_sigma3).epsilon(1e-4));
    it_refresh += refresh.run.history[s].newton_iterations;
    it_ref += ref.run.history[s].newton_iterations;
  }
  CAPTURE(it_refresh, it_ref, refresh.refreshes);
  CHECK(it_refresh * 2 <= it_ref);
}

TEST_CASE("refresh_on_stall: a dropped CTO's iterates are taken back whole, VEs included",
          "[fem]") {
  // The softening slope of the test above, with a material that continues
  // its trials and keeps a scar from every violent correction (the
  // diverging CTO's; the frozen operator's corrections are far smaller than
  // `big`). The drop returns the material to the iterate the CTO was
  // computed at, so the run ends as the frozen one, scars and all; a
  // material that kept the diverged iterates' scars would end elsewhere.
  const double big = 2e-3, scar = 0.02;
  ScarredToy frozen_mat(10.0, big, scar, true), back_mat(10.0, big, scar, true),
      kept_mat(10.0, big, scar, false);
  const RefreshToyRun frozen = run_refresh_toy(10.0, 0, 200, StallTest::Last, &frozen_mat);
  const RefreshToyRun back = run_refresh_toy(10.0, 3, 200, StallTest::Last, &back_mat);
  const RefreshToyRun kept = run_refresh_toy(10.0, 3, 200, StallTest::Last, &kept_mat);
  CAPTURE(frozen.failure, back.failure, kept.failure);
  REQUIRE(frozen.failure.empty());
  REQUIRE(back.failure.empty());
  CHECK(back.drops > 0);
  check_same_converged_run(back, frozen);
  double kept_gap = 0;
  for (std::size_t s = 1; s < std::min(kept.run.history.size(), frozen.run.history.size()); ++s)
    kept_gap = std::max(kept_gap, std::fabs(kept.run.history[s].q_over_sigma3 -
                                            frozen.run.history[s].q_over_sigma3));
  // The scars the diverged iterates left change the answer (or stop the run):
  // the test can tell a material that takes its iterates back from one that
  // does not.
  CAPTURE(kept_gap);
  CHECK((!kept.failure.empty() || kept_gap > 1e-3));
}

TEST_CASE("refresh_on_stall: a refreshed CTO's iterate that a VE cannot take is taken back",
          "[fem]") {
  // The softening slope again, with a material whose evaluation fails under
  // a violent correction (the DEM's runaway overlap: cgm2-teaching packing 3
  // relaxed to rest, after 5.4 %): the diverging CTO's corrections are violent,
  // the frozen operator's are not. Without the take-back the failure ends the
  // attempt (and, with no cuts left, the run); with it the attempt returns to
  // the mark and the run ends as the frozen one.
  const double big = 2e-3;
  ScarredToy frozen_mat(10.0, big, 0.0, true), brittle(10.0, big, 0.0, true);
  brittle.fail_on_violent(true);
  frozen_mat.fail_on_violent(true);
  const RefreshToyRun frozen = run_refresh_toy(10.0, 0, 200, StallTest::Last, &frozen_mat);
  const RefreshToyRun back = run_refresh_toy(10.0, 3, 200, StallTest::Last, &brittle);
  CAPTURE(frozen.failure, back.failure);
  REQUIRE(frozen.failure.empty());
  REQUIRE(back.failure.empty());
  CHECK(back.drops > 0);
  check_same_converged_run(back, frozen);
  // The failed iterates are in the attempts' histories, marked and taken back.
  CHECK(back.material_failures > 0);
  CHECK(back.material_failures == back.material_failures_taken_back);
}

TEST_CASE("stall_test: a burst after progress is a stall for \"last\", not for \"best\"", "[fem]") {
  struct Window {
    const char* what;
    std::vector<double> ratios;
    bool last, best;  // stalled under each test
  };
  const std::vector<Window> windows{
      // cgm2 paper step 57 (docs/solver.md): 0.056 falling to 0.023, then a
      // bond breaking in a band VE lifts it to 0.057: the last value is above
      // 0.9 of the window's first, the window's best 41 % of it.
      {"burst after progress", {0.056, 0.041, 0.030, 0.023, 0.057}, true, false},
      // The AEO on a plateau: 2 % per iteration.
      {"slow contraction", {0.050, 0.049, 0.048, 0.047, 0.046}, true, true},
      {"rising", {0.050, 0.052, 0.055, 0.060, 0.070}, true, true},
      {"10 % reached and kept", {0.050, 0.049, 0.047, 0.045, 0.044}, false, false},
      // The bar is 0.9 of the first value: reaching it is progress.
      {"at the bar", {0.1, 0.09}, false, false},
      // refresh_on_stall = 1: a CTO at every frozen iteration.
      {"a window of one", {0.05}, true, true},
  };
  for (const Window& w : windows) {
    CAPTURE(w.what);
    CHECK(stalled_window(w.ratios, StallTest::Last) == w.last);
    CHECK(stalled_window(w.ratios, StallTest::Best) == w.best);
  }
}

TEST_CASE("stall_test best: the plateau toy still gets its CTO and converges", "[fem]") {
  // The plateau's slow contraction has no burst: "best" refreshes where
  // "last" does and converges the same steps to the same answer.
  const RefreshToyRun last = run_refresh_toy(-2.0, 3, 200, StallTest::Last);
  const RefreshToyRun best = run_refresh_toy(-2.0, 3, 200, StallTest::Best);
  CAPTURE(last.failure, best.failure);
  REQUIRE(last.failure.empty());
  REQUIRE(best.failure.empty());
  CHECK(best.refreshes > 0);
  check_same_converged_run(best, last);
}

TEST_CASE("refresh_on_stall: on a softening slope the refreshed CTO is dropped for the frozen one",
          "[fem]") {
  // The toy's softening slope (k = 10: −0.09·E' past e_p): the incremental
  // problem has a negative tangent, a CTO correction there overshoots (alone
  // it inverts an element within 3 iterations), and the stiff frozen
  // operator still contracts. With refresh_on_stall the diverging CTO is
  // dropped, the iterate taken back, and the run ends as the frozen one.
  const RefreshToyRun frozen = run_refresh_toy(10.0, 0, 200);
  const RefreshToyRun refresh = run_refresh_toy(10.0, 3, 200);
  CAPTURE(frozen.failure, refresh.failure);
  REQUIRE(frozen.failure.empty());
  REQUIRE(refresh.failure.empty());
  CHECK(refresh.refreshes > 0);
  CHECK(refresh.drops > 0);
  check_same_converged_run(refresh, frozen);
}
