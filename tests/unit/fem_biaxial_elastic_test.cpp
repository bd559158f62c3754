// The biaxial test on a linear elastic sample with smooth base and top has a
// homogeneous exact solution: σ_xx = −σ3 everywhere (the follower pressure),
// and σ_yy from the imposed axial strain through the plane-strain modulus
// E' = E/(1 − ν²), with lateral strain ν/(1 − ν)·ε.
#include <catch2/catch.hpp>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/biaxial.hpp"

using namespace femxdem;
using namespace femxdem::fem;
using fem_test::tight_config;

namespace {

const double kE = 100.0, kNu = 0.3, kSigma3 = 1.0;

BiaxialRun run_elastic(TopPlaten platen, TangentStrategy strategy, double target, double step) {
  BiaxialConfig c = tight_config(5, 10, target, step);
  c.sigma3 = kSigma3;
  c.top_platen = platen;
  c.tangent.operator_ = strategy;
  LinearElastic mat(LinearElasticParams{kE, kNu, kSigma3, 1.0});
  BiaxialRun run = biaxial_start(c, mat);
  while (!biaxial_finished(run)) biaxial_advance(run, mat);
  return run;
}

}  // namespace

TEST_CASE("uniform elastic biaxial matches the closed-form plane-strain solution", "[fem]") {
  const double target = 1e-4, step = 2.5e-5;
  const auto strategy =
      GENERATE(TangentStrategy::Analytic, TangentStrategy::CtoThenAeo, TangentStrategy::Elastic);
  CAPTURE(setting_choice_name(strategy));
  const BiaxialRun run = run_elastic(TopPlaten::Smooth, strategy, target, step);
  REQUIRE(run.history.size() == 5);  // step 0 and 4 steps
  const MacroRecord& last = run.history.back();
  CHECK(last.eps11 == Approx(target).epsilon(1e-12));
  for (const MacroRecord& r : run.history) CHECK(r.converged);

  // Small-strain closed form; the hypoelastic law in the step and the
  // geometric update differ from it at O(ε) relative, so tolerance 10·ε.
  const double Ep = kE / (1 - kNu * kNu);
  const double tol = 10 * target;
  CHECK(last.q_over_sigma3 == Approx(Ep * target / kSigma3).epsilon(tol));
  CHECK(last.axial_force == Approx((kSigma3 + Ep * target) * 1.0).epsilon(tol));
  CHECK(last.eps_v == Approx(target * (1 - 2 * kNu) / (1 - kNu)).epsilon(tol));

  // Exact for the incremental law: every step applies b_k = ΔF_yy =
  // −Δε/(1 − ε_{k−1}) and a_k = ΔF_xx = −ν/(1 − ν)·b_k (σ_xx unchanged),
  // so σ_yy = −σ3 + E'·Σ b_k and width = W·Π(1 + a_k).
  double sum_b = 0, width = 1.0;
  for (int k = 1; k <= 4; ++k) {
    const double b = -step / (1 - step * (k - 1));
    sum_b += b;
    width *= 1 - kNu / (1 - kNu) * b;
  }
  const double syy = -kSigma3 + Ep * sum_b;
  CHECK(last.width_top == Approx(width).epsilon(1e-12));
  CHECK(last.q_over_sigma3 == Approx((-syy - kSigma3) / kSigma3).epsilon(1e-9));
  CHECK(last.axial_force == Approx(-syy * width).epsilon(1e-10));
  for (const Mat2& s : run.fem.sigma) {
    CHECK(s(0, 0) == Approx(-kSigma3).epsilon(1e-10));
    CHECK(s(1, 1) == Approx(syy).epsilon(1e-10));
    CHECK(std::abs(s(0, 1)) < 1e-10 * kSigma3);
  }
}

TEST_CASE("a rough top platen stiffens the elastic sample (more constraint, more reaction)",
          "[fem]") {
  // Displacement control: the reaction work equals twice the minimum strain
  // energy over admissible fields; tying ux on the top shrinks that set.
  const BiaxialRun smooth = run_elastic(TopPlaten::Smooth, TangentStrategy::Analytic, 1e-4, 1e-4);
  const BiaxialRun rough = run_elastic(TopPlaten::Rough, TangentStrategy::Analytic, 1e-4, 1e-4);
  CHECK(rough.history.back().converged);
  CHECK(rough.history.back().q_over_sigma3 > smooth.history.back().q_over_sigma3 * (1 + 1e-4));
  CHECK(rough.history.back().width_top == Approx(1.0).epsilon(1e-14));
  // The rough solution is no longer homogeneous but stays symmetric about x = W/2.
  const Mesh& m = rough.problem.mesh;
  const int left = m.left[m.left.size() / 2], right = m.right[m.right.size() / 2];
  CHECK(rough.fem.u(2 * left) == Approx(-rough.fem.u(2 * right)).epsilon(1e-9));
  CHECK(rough.fem.u(2 * left) < 0);
}
