// The pieces of a Newton attempt, each alone (engine/src/fem/newton_*.hpp):
// the tests of an iterate, the stall window of the refresh, its mark and
// take-back. The attempt as a whole is tested in fem_newton_test.cpp and
// fem_continuation_test.cpp.
#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "fem/newton_criteria.hpp"
#include "fem/newton_refresh.hpp"
#include "femxdem/fem/linear_elastic.hpp"

using namespace femxdem;
using namespace femxdem::fem;
using namespace femxdem::fem::newton;

namespace {

std::vector<IterationNorms> rows(std::initializer_list<double> force_ratios) {
  std::vector<IterationNorms> h;
  for (double r : force_ratios) {
    IterationNorms it;
    it.force_ratio = r;
    h.push_back(it);
  }
  return h;
}

}  // namespace

TEST_CASE("newton parts: convergence needs both tolerances, divergence a worse iterate", "[fem]") {
  NewtonSettings ns;
  ns.tol_force = 1e-2;
  ns.tol_disp = 1e-2;
  IterationNorms it;
  it.force_ratio = 0.5e-2;
  it.disp_error = 2e-2;
  CHECK_FALSE(converged(it, ns));
  it.disp_error = 1e-2;
  CHECK(converged(it, ns));

  ns.divergence_factor = 10;
  CHECK_FALSE(diverging(0.5, 0.01, ns));  // above 10 × best, but below 1
  CHECK(diverging(1.5, 0.01, ns));
  CHECK_FALSE(diverging(1.5, 0.2, ns));                                      // within 10 × best
  CHECK_FALSE(diverging(3.0, std::numeric_limits<double>::infinity(), ns));  // no best yet
  ns.divergence_factor = 0;
  CHECK_FALSE(diverging(1e9, 0.01, ns));

  CHECK(norm_ratio(0, 0) == 0);
  CHECK(norm_ratio(1, 0) == std::numeric_limits<double>::infinity());
  CHECK(norm_ratio(1, 4) == 0.25);
}

TEST_CASE("newton parts: the estimated displacement error from the corrections' contraction",
          "[fem]") {
  // Before the third correction only a correction far under the tolerance passes.
  CHECK(estimated_disp_error({1.0, 0.5}, 1e-6, 1e-3) == 1e-6);
  CHECK(estimated_disp_error({1.0, 0.5}, 1e-3, 1e-3) == std::numeric_limits<double>::infinity());
  // Three: ρ = 0.25 / 0.5, the error ρ/(1 − ρ) × UNORM/DNORM.
  CHECK(estimated_disp_error({1.0, 0.5, 0.25}, 0.1, 1e-3) == Approx(0.1));
  // Four or more: ρ the geometric mean of the last two ratios; ρ ≥ 1 never passes.
  CHECK(estimated_disp_error({1.0, 0.8, 0.4, 0.2}, 0.1, 1e-3) == Approx(0.1));
  CHECK(estimated_disp_error({1.0, 0.5, 0.6, 0.7}, 0.1, 1e-3) ==
        std::numeric_limits<double>::infinity());
}

TEST_CASE("newton parts: the stall window, and no refresh after a take-back until a re-run",
          "[fem]") {
  NewtonSettings ns;
  ns.refresh_on_stall = 3;
  StallRefresh refresh;
  CHECK_FALSE(refresh.active());
  // Too few iterates for the window; then a stall (the last above 0.9 × the first).
  CHECK_FALSE(refresh.due(ns, Operator::Aeo, rows({1.0, 0.99})));
  CHECK(refresh.due(ns, Operator::Aeo, rows({1.0, 0.99, 0.95})));
  CHECK_FALSE(refresh.due(ns, Operator::Aeo, rows({1.0, 0.99, 0.85})));  // 15 % progress
  CHECK_FALSE(refresh.due(ns, Operator::Cto, rows({1.0, 0.99, 0.95})));  // not a frozen operator
  ns.refresh_on_stall = 0;
  CHECK_FALSE(refresh.due(ns, Operator::Aeo, rows({1.0, 0.99, 0.95})));
  ns.refresh_on_stall = 3;

  // A refresh marks the iterate, computes the CTO there and opens a new window.
  LinearElastic material(LinearElasticParams{100.0, 0.25, 0.0, 1.0});
  material.allocate({PointInfo{}});
  StepSolution at;
  at.dF = {Mat2::Zero()};
  at.sigma = {Mat2::Zero()};
  IterationNorms norms;
  norms.force_ratio = 0.2;
  BestIterate best;
  best.ratio = 0.1;
  best.iteration = 2;
  refresh.refresh(material, 1e-6, at, norms, 4, best, 3);
  REQUIRE(refresh.active());
  REQUIRE(refresh.cto().size() == 1);
  CHECK_FALSE(refresh.due(ns, Operator::Aeo, rows({1.0, 0.99, 0.95, 0.95, 0.95})));  // new window
  CHECK(refresh.due(ns, Operator::Aeo, rows({1.0, 0.99, 0.95, 0.95, 0.95, 0.95})));

  // Fifty times the mark's FNORM/RNORM, or the divergence test, is a CTO gone wrong.
  CHECK_FALSE(refresh.diverged(10.0, false));
  CHECK(refresh.diverged(10.1, false));
  CHECK(refresh.diverged(0.3, true));

  // The take-back hands back the mark whole and refreshes no more...
  const RefreshMark& mark = refresh.take_back(material);
  CHECK_FALSE(refresh.active());
  CHECK(mark.norms.force_ratio == 0.2);
  CHECK(mark.corrections == 4);
  CHECK(mark.best.ratio == 0.1);
  CHECK(mark.best.iteration == 2);
  CHECK_FALSE(refresh.due(ns, Operator::Aeo, rows({1.0, 0.99, 0.95, 0.95, 0.95, 0.95, 0.95})));
  // ... until a re-run opens a new descent with its own window.
  refresh.restart(7);
  CHECK_FALSE(refresh.due(ns, Operator::Aeo, rows({1, 1, 1, 1, 1, 1, 1, 1, 1})));
  CHECK(refresh.due(ns, Operator::Aeo, rows({1, 1, 1, 1, 1, 1, 1, 1, 1, 1})));
}
