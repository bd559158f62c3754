// macro.tangent.cto_update: the Broyden update of a point's tangent against
// its defining properties (the secant condition, no change normal to the
// step), and the three CTO schedules on the non-linear neo-Hookean biaxial
// step of fem_newton_test: the same solution, one perturbation per attempt
// for per_attempt and broyden, and Broyden's secant iterations faster than
// the modified Newton's.
#include <catch2/catch.hpp>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/tangent.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

// Neo-Hookean (final) behind a material that counts the trial evaluations
// it is asked for.
class CountingNeoHookean : public Material {
 public:
  std::string name() const override { return "counting neo-Hookean"; }
  void allocate(const std::vector<PointInfo>& points) override { inner_.allocate(points); }
  void trial(std::span<const TrialRequest> requests, std::span<Mat2> sigma) override {
    evaluations += requests.size();
    inner_.trial(requests, sigma);
  }
  void commit(std::span<const Mat2> dF) override { inner_.commit(dF); }
  void committed_stress(std::span<Mat2> sigma) const override { inner_.committed_stress(sigma); }
  std::size_t evaluations = 0;

 private:
  NeoHookean inner_{NeoHookeanParams{100.0, 0.3, 1.0}};
};

struct Solved {
  StepReport report;
  int ctos = 0;  // CTOs averaged into the attempt's sum (TangentState::attempt_count)
  StepSolution sol;
  std::size_t evaluations = 0;
  std::size_t points = 0;
};

Solved solve(CtoUpdate update) {
  BiaxialConfig c = fem_test::tight_config(3, 6, 0.04, 0.04);
  c.sigma3 = 5.0;
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::Cto;
  c.tangent.epsilon = 1e-8;
  c.tangent.cto_update = update;
  c.newton.tol_force = 1e-10;
  c.newton.tol_disp = 1e-10;
  c.newton.max_iterations = 200;
  CountingNeoHookean mat;
  BiaxialRun run = biaxial_start(c, mat);
  const Eigen::VectorXd du = fem_test::first_step_increment(run, c);
  Solved s;
  mat.evaluations = 0;
  s.report = newton_solve_step(run.problem, run.dofs, c.newton, c.tangent, run.tangent, mat,
                               run.fem, du, s.sol);
  s.evaluations = mat.evaluations;
  s.ctos = run.tangent.attempt_count;
  s.points = s.sol.dF.size();
  return s;
}

Mat2 mat2(double a, double b, double c, double d) {
  Mat2 m;
  m << a, b, c, d;
  return m;
}

Eigen::Vector4d vec(const Mat2& m) {
  Eigen::Vector4d v;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) v(pair_index(i, j)) = m(i, j);
  return v;
}

}  // namespace

TEST_CASE("broyden_update: the secant condition, and no change normal to the step", "[fem]") {
  Tangent4 C;
  C << 4, 1, 0, 2, 1, 3, 1, 0, 0, 1, 5, 1, 2, 0, 1, 6;
  const Tangent4 C0 = C;
  const Mat2 dF0 = mat2(1e-3, 2e-4, -1e-4, -5e-4), dF1 = mat2(1.5e-3, 1e-4, 3e-4, -9e-4);
  const Mat2 s0 = mat2(10, 2, 2, -3), s1 = mat2(12, 1.5, 3.1, -4.4);
  broyden_update(C, dF0, s0, dF1, s1, 0);
  const Eigen::Vector4d s = vec(dF1 - dF0), y = vec(s1 - s0);
  CHECK((C * s - y).norm() < 1e-12 * y.norm());  // C·ΔF = Δσ
  // A direction normal to ΔF sees the old operator.
  Eigen::Vector4d v(1, -2, 0.5, 3);
  v -= v.dot(s) / s.squaredNorm() * s;
  CHECK((C * v - C0 * v).norm() < 1e-12 * (C0 * v).norm());
  // A point that did not move, or moved less than min_step (where a DEM
  // VE's relaxation noise would be divided by |ΔF|), keeps its tangent.
  Tangent4 D = C0;
  broyden_update(D, dF1, s0, dF1, s1, 0);
  CHECK(D == C0);
  broyden_update(D, dF0, s0, dF1, s1, 1.01 * s.norm());
  CHECK(D == C0);
  broyden_update(D, dF0, s0, dF1, s1, 0.99 * s.norm());
  CHECK((D * s - y).norm() < 1e-12 * y.norm());
}

TEST_CASE("tangent.cto_update: one CTO per attempt, the same solution, Broyden faster", "[fem]") {
  const Solved every = solve(CtoUpdate::EveryIteration);
  const Solved once = solve(CtoUpdate::PerAttempt);
  const Solved broyden = solve(CtoUpdate::Broyden);
  REQUIRE(every.report.converged);
  REQUIRE(once.report.converged);
  REQUIRE(broyden.report.converged);
  CAPTURE(every.report.iterations, once.report.iterations, broyden.report.iterations);
  // Every iteration evaluates its iterate once; a CTO adds 4 per point (the
  // base is the evaluated iterate with a material that does not continue
  // trials) or 5 at the first iteration (nothing evaluated yet).
  const std::size_t n = every.points;
  auto cto_calls = [n](const Solved& s) {
    return s.evaluations - static_cast<std::size_t>(s.report.iterations) * n;
  };
  CHECK(cto_calls(once) == 5 * n);
  CHECK(cto_calls(broyden) == 5 * n);
  CHECK(cto_calls(every) > 5 * n);
  // Only computed CTOs enter the AEO's sums.
  CHECK(once.ctos == 1);
  CHECK(broyden.ctos == 1);
  CHECK(every.ctos == every.report.iterations);
  // The same converged displacement (all to FNORM/RNORM 1e-10).
  const double scale = every.sol.du.norm();
  CHECK((once.sol.du - every.sol.du).norm() < 1e-7 * scale);
  CHECK((broyden.sol.du - every.sol.du).norm() < 1e-7 * scale);
  // A frozen operator converges linearly, the secant superlinearly.
  CHECK(once.report.iterations > every.report.iterations);
  CHECK(broyden.report.iterations < once.report.iterations);
}

TEST_CASE(
    "tangent.cto_update: an attempt that fails on a held CTO is retried with a CTO every "
    "iteration, not frozen to the AEO",
    "[fem]") {
  // per_attempt needs 11 iterations on this step, every_iteration 5 or so:
  // with 8, the held CTO's attempt fails and the full CTO's converges.
  BiaxialConfig c = fem_test::tight_config(3, 6, 0.04, 0.04);
  c.sigma3 = 5.0;
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::CtoThenAeo;
  c.tangent.aeo_on_cto_failure = true;
  c.tangent.epsilon = 1e-8;
  c.tangent.cto_update = CtoUpdate::PerAttempt;
  c.newton.tol_force = 1e-10;
  c.newton.tol_disp = 1e-10;
  c.newton.max_iterations = 8;
  c.newton.max_cuts = 0;
  CountingNeoHookean mat;
  BiaxialRun run = biaxial_start(c, mat);
  const Eigen::VectorXd du = fem_test::first_step_increment(run, c);
  std::vector<AttemptOutcome> outcomes;
  std::vector<int> committed_rows;
  advance_load_step(
      run.problem, run.dofs, c.newton, c.tangent, run.tangent, mat, run.fem, du,
      [&](const StepReport& rep, const SubstepInfo&) { committed_rows.push_back(rep.iterations); },
      [&](const StepReport&, double, AttemptOutcome o) { outcomes.push_back(o); });
  REQUIRE(outcomes.size() == 2);
  CHECK(outcomes[0] == AttemptOutcome::ToFullCto);
  CHECK(outcomes[1] == AttemptOutcome::Committed);
  CHECK_FALSE(run.tangent.frozen);  // the AEO was not frozen by the held CTO's failure
  REQUIRE(committed_rows.size() == 1);
  CHECK(committed_rows[0] <= 8);
}
