// Newton–Raphson: quadratic convergence with the exact tangent on a
// non-homogeneous neo-Hookean problem, and load-step cutting.
#include <catch2/catch.hpp>

#include "fem_test_helpers.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"

using namespace femxdem;
using namespace femxdem::fem;
using fem_test::tight_config;

namespace {

// Rough top (non-homogeneous field), lateral pressure 5 % of E, 4 % axial
// strain in one step: a moderately non-linear step.
BiaxialConfig neo_hookean_config(TangentStrategy strategy) {
  BiaxialConfig c = tight_config(3, 6, 0.04, 0.04);
  c.sigma3 = 5.0;
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = strategy;
  c.tangent.epsilon = 1e-8;
  c.newton.tol_force = 1e-12;
  c.newton.tol_disp = 1e-12;
  return c;
}

// Solves the first load step of `c` with `mat` from the initial state and
// returns its report (nothing is committed).
StepReport solve_first_step(const BiaxialConfig& c, Material& mat) {
  BiaxialRun run = biaxial_start(c, mat);
  const Eigen::VectorXd du = fem_test::first_step_increment(run, c);
  StepSolution sol;
  return newton_solve_step(run.problem, run.dofs, c.newton, c.tangent, run.tangent, mat, run.fem,
                           du, sol);
}

StepReport first_step_report(const BiaxialConfig& c) {
  NeoHookean mat(NeoHookeanParams{100.0, 0.3, 1.0});
  return solve_first_step(c, mat);
}

}  // namespace

TEST_CASE("Newton converges quadratically with the analytic neo-Hookean tangent", "[fem]") {
  const StepReport rep = first_step_report(neo_hookean_config(TangentStrategy::Analytic));
  REQUIRE(rep.converged);
  std::vector<double> e;
  for (const IterationNorms& it : rep.history) e.push_back(it.force_ratio);
  CAPTURE(e);
  CHECK(rep.iterations <= 6);
  // Quadratic: once in the asymptotic range (e_k < 5e-2), e_{k+1} ≤ C·e_k²
  // with C of order one; a linearly converging method would give C → ∞.
  int checked = 0;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    if (e[k] > 5e-2 || e[k + 1] < 1e-13) continue;  // pre-asymptotic, or at round-off
    CHECK(e[k + 1] / (e[k] * e[k]) < 10.0);
    ++checked;
  }
  CHECK(checked >= 1);
  // The last useful iterations gain much more than 1e-3 each.
  REQUIRE(e.size() >= 3);
  CHECK(e[e.size() - 2] / e[e.size() - 3] < 1e-3);
}

TEST_CASE("the perturbation CTO reaches the same solution at nearly the same rate", "[fem]") {
  const StepReport exact = first_step_report(neo_hookean_config(TangentStrategy::Analytic));
  const StepReport cto = first_step_report(neo_hookean_config(TangentStrategy::Cto));
  REQUIRE(cto.converged);
  CHECK(cto.iterations <= exact.iterations + 1);
}

TEST_CASE("a too-large load step is recovered by cutting it", "[fem]") {
  // 15 % axial strain in one step with the elastic operator (a modified
  // Newton method: linear convergence, slow when the step is very
  // non-linear) and only 8 iterations allowed.
  BiaxialConfig c = neo_hookean_config(TangentStrategy::Elastic);
  c.axial_strain_target = 0.15;
  c.load_step = 0.15;
  c.newton.tol_force = 1e-8;
  c.newton.tol_disp = 1e-8;
  c.newton.max_iterations = 8;
  c.newton.max_cuts = 5;
  NeoHookean mat(NeoHookeanParams{100.0, 0.3, 1.0});
  BiaxialRun run = biaxial_start(c, mat);
  biaxial_advance(run, mat);
  REQUIRE(biaxial_finished(run));
  const MacroRecord& last = run.history.back();
  CHECK(last.eps11 == Approx(0.15).epsilon(1e-12));
  CHECK(run.history.size() > 2);  // sub-steps were recorded
  double total = 0;
  for (std::size_t s = 1; s < run.history.size(); ++s) {
    CHECK(run.history[s].converged);
    CHECK(run.history[s].cuts >= 1);
    CHECK(run.history[s].newton_iterations <= 8);
    CHECK(run.history[s].load_step ==
          Approx(0.15 * std::pow(0.5, run.history[s].cuts)).epsilon(1e-12));
    total += run.history[s].load_step;
  }
  CHECK(total == Approx(0.15).epsilon(1e-12));
}

TEST_CASE("a step that still fails after the last cut stops with a clear error", "[fem]") {
  BiaxialConfig c = neo_hookean_config(TangentStrategy::Elastic);
  c.axial_strain_target = 0.15;
  c.load_step = 0.15;
  c.newton.tol_force = 1e-8;
  c.newton.tol_disp = 1e-8;
  c.newton.max_iterations = 8;
  c.newton.max_cuts = 1;
  NeoHookean mat(NeoHookeanParams{100.0, 0.3, 1.0});
  BiaxialRun run = biaxial_start(c, mat);
  CHECK_THROWS_AS(biaxial_advance(run, mat), SimulationError);
  BiaxialRun again = biaxial_start(c, mat);
  CHECK_THROWS_WITH(biaxial_advance(again, mat),
                    Catch::Contains("macro step 1") &&
                        Catch::Contains("no convergence in 8 iterations") &&
                        Catch::Contains("newton.max_cuts = 1"));
  CHECK(again.history.size() == 1);  // nothing was committed

  // Only with accept_unconverged is such a step taken, and it is flagged;
  // not if it is farther out of balance than accept_limit allows.
  c.newton.accept_unconverged = true;
  c.newton.max_cuts = 0;
  BiaxialRun refused = biaxial_start(c, mat);
  CHECK_THROWS_WITH(
      biaxial_advance(refused, mat),
      Catch::Contains("newton.accept_limit = 10") && Catch::Contains("raise newton.accept_limit"));
  c.newton.accept_limit = 0;
  BiaxialRun flagged = biaxial_start(c, mat);
  biaxial_advance(flagged, mat);
  REQUIRE(flagged.history.size() == 2);
  CHECK_FALSE(flagged.history.back().converged);
  CHECK(flagged.history.back().force_ratio > c.newton.tol_force);
}

namespace {

StepReport stiff_operator_report(const BiaxialConfig& c, double stiffer) {
  fem_test::StiffOperatorNeoHookean mat(stiffer);
  return solve_first_step(c, mat);
}

}  // namespace

TEST_CASE("a diverging attempt stops early and hands back its best iterate", "[fem]") {
  // An operator 2.5 times too soft overshoots: each correction is 2.5 times
  // too long: the out-of-balance force oscillates and grows.
  BiaxialConfig c = neo_hookean_config(TangentStrategy::Elastic);
  c.load_step = c.axial_strain_target = 1e-5;
  c.newton.max_iterations = 50;
  c.newton.divergence_factor = 2;
  const StepReport rep = stiff_operator_report(c, 0.4);
  std::vector<double> ratios;
  for (const IterationNorms& it : rep.history) ratios.push_back(it.force_ratio);
  CAPTURE(rep.iterations, rep.failure, ratios);
  REQUIRE_FALSE(rep.converged);
  REQUIRE(rep.failure_kind == FailureKind::Diverging);
  CHECK(rep.iterations < 50);
  CHECK_THAT(rep.failure, Catch::Contains("diverging at iteration"));
  double best = 1e300;
  for (const IterationNorms& it : rep.history) best = std::min(best, it.force_ratio);
  CHECK(rep.force_ratio == best);
  CHECK(rep.usable);
}

TEST_CASE("accept_within takes a stalled step at once instead of cutting it", "[fem]") {
  // The 4× too-stiff operator needs far more than 3 iterations: every
  // attempt stalls short of the tolerances, at any step size.
  BiaxialConfig c = neo_hookean_config(TangentStrategy::Elastic);
  c.newton.accept_limit = 0;  // the stalled norms are far out: only the policy is under test
  c.newton.tol_force = 1e-6;
  c.newton.tol_disp = 1e-6;
  c.newton.max_iterations = 3;
  c.newton.max_cuts = 2;
  c.newton.accept_unconverged = true;
  auto run_with = [&](double within) {
    BiaxialConfig cc = c;
    cc.newton.accept_within = within;
    fem_test::StiffOperatorNeoHookean mat(4.0);
    BiaxialRun run = biaxial_start(cc, mat);
    biaxial_advance(run, mat);
    return run.history;
  };
  const auto cut = run_with(0);  // off: cut down to a quarter, then accept quarters
  REQUIRE(cut.size() == 5);
  for (std::size_t s = 1; s < cut.size(); ++s) {
    CHECK_FALSE(cut[s].converged);
    CHECK(cut[s].cuts == 2);
  }
  const auto at_once = run_with(1e6);  // any stall is "near": one flagged full step
  REQUIRE(at_once.size() == 2);
  CHECK_FALSE(at_once[1].converged);
  CHECK(at_once[1].cuts == 0);
  CHECK(at_once[1].load_step == Approx(c.load_step));
  const auto too_far = run_with(1.0);  // within 1× means converged: still cut
  CHECK(too_far.size() == 5);
}
