// tangent.elastic_on_aeo_failure: where the frozen AEO cannot converge a
// sub-step even at the smallest cut, the elastic operator gets it through,
// and the run is the material's closed-form answer; without it the run stops.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "fem_test_helpers.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/linear_elastic.hpp"
#include "femxdem/fem/step_control.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

// Linear elastic in total small strain, with an axial law that dips and then
// stiffens (as a DEM VE whose weak bonds break in a short plateau before its
// contacts lock): the axial slope is E' up to e1, −0.2·E' on (e1, e2] (q
// drops: the AEO freezes, as the mean of the elastic CTOs), then 3·E'. The
// AEO (E') is a third of that last slope: its corrections overshoot by a
// factor 2 and diverge at any step size. Its elastic operator is 4·D, stiffer
// than any of its tangents (as a VE's contact-stiffness operator is): its
// corrections contract by at most 1 − 1/4 per iteration.
class DipThenStiffToy final : public fem_test::AxialLawToy {
 public:
  DipThenStiffToy(double E, double nu, double e1, double e2)
      : AxialLawToy(E, nu, 1.0), e1_(e1), e2_(e2) {}
  std::string name() const override { return "dip_then_stiff_toy"; }
  bool has_elastic_operator() const override { return true; }
  void elastic_operator(std::span<Tangent4> C) const override {
    for (auto& c : C) c = 4.0 * D_;
  }
  // q/σ3 at axial strain e (the closed form, small strain).
  double q_over_sigma3(double e, double sigma3) const { return (Ep_ * e - axial_term(e)) / sigma3; }

 private:
  // Minus what the law adds to the elastic axial compressive stress past e1.
  double axial_term(double e) const override {
    if (e <= e1_) return 0;
    if (e <= e2_) return 1.2 * Ep_ * (e - e1_);
    return 1.2 * Ep_ * (e2_ - e1_) - 2.0 * Ep_ * (e - e2_);
  }
  double e1_, e2_;
};

struct Outcome {
  BiaxialRun run;
  std::string failure;
  int to_elastic = 0;  // attempts that ended in AttemptOutcome::ToElastic
};

Outcome run_toy(DipThenStiffToy& mat, bool fallback) {
  BiaxialConfig c = fem_test::tight_config(2, 4, 4e-3, 5e-4);
  c.tangent.operator_ = TangentStrategy::CtoThenAeo;
  c.tangent.epsilon = 1e-7;
  c.tangent.elastic_on_aeo_failure = fallback;
  c.newton.tol_force = 1e-5;
  c.newton.tol_disp = 1e-5;
  c.newton.max_iterations = 80;
  c.newton.max_cuts = 2;
  Outcome out{biaxial_start(c, mat), "", 0};
  out.run.on_attempt = [&out](const StepReport&, double, AttemptOutcome o) {
    out.to_elastic += o == AttemptOutcome::ToElastic ? 1 : 0;
  };
  out.failure = fem_test::run_to_end(out.run, mat);
  return out;
}

}  // namespace

TEST_CASE("elastic_on_aeo_failure: the elastic operator converges where the frozen AEO diverges",
          "[fem]") {
  const double e1 = 2e-3, e2 = 2.5e-3;
  DipThenStiffToy with_mat(100.0, 0.3, e1, e2), without_mat(100.0, 0.3, e1, e2);
  const Outcome with = run_toy(with_mat, true);
  const Outcome without = run_toy(without_mat, false);
  CAPTURE(with.failure, without.failure);
  // Without the fallback the run stops on the stiff branch (the AEO's
  // corrections there may land close to a solution once, then diverge), with
  // the message that names the step.
  CHECK(without.failure.find("Newton-Raphson failed") != std::string::npos);
  CHECK(without.run.history.back().eps11 >= e2 - 1e-12);
  CHECK(without.run.history.back().eps11 < 4e-3 - 1e-12);
  // With it: every step converged, on the closed form (σ_xx = −σ3 = −1).
  REQUIRE(with.failure.empty());
  CHECK(with.to_elastic > 0);
  CHECK(with.run.tangent.frozen);
  for (std::size_t s = 1; s < with.run.history.size(); ++s) {
    const MacroRecord& h = with.run.history[s];
    CAPTURE(s, h.eps11);
    CHECK(h.converged);
    CHECK(h.q_over_sigma3 == Approx(with_mat.q_over_sigma3(h.eps11, 1.0)).epsilon(0.02));
  }
  CHECK(with.run.history.back().eps11 == Approx(4e-3));
}
