// newton.refresh_on_stall with the second gradient (docs/second-gradient.md
// §6, docs/solver.md): the stall refresh of a frozen operator and the
// take-back of a diverging refreshed CTO on the [u | v | λ] system, on the
// softening toys of the first-gradient refresh tests (fem_continuation_test).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/biaxial.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

constexpr double kE = 100.0;

struct SgToyRun {
  BiaxialRun run;
  std::string failure;
  int refreshes = 0, drops = 0;  // refreshed CTOs; attempts that went back to the frozen one
};

// The softening toy past e_p (slope −k), rough top, the operator frozen from
// the first iteration (aeo: the elastic one, far stiffer than the branch past
// e_p, as the AEO after a DEM peak), no cuts, no divergence test; with the
// second gradient of modulus D [N] and newton.refresh_on_stall = refresh.
SgToyRun run_sg_toy(double k, int refresh, int max_iterations, double D) {
  fem_test::SofteningToy toy(kE, 0.3, 1.0, 2e-3, k);
  BiaxialConfig c = fem_test::tight_config(2, 4, 5e-3, 5e-4);
  c.top_platen = TopPlaten::Rough;
  c.regularisation = Regularisation::SecondGradient;
  c.second_gradient.modulus = D;
  c.tangent.operator_ = TangentStrategy::Aeo;
  c.tangent.epsilon = 1e-7;
  c.newton.tol_force = 1e-5;
  c.newton.tol_disp = 1e-5;
  c.newton.max_iterations = max_iterations;
  c.newton.max_cuts = 0;
  c.newton.divergence_factor = 0;
  c.newton.refresh_on_stall = refresh;
  SgToyRun out{biaxial_start(c, toy), "", 0, 0};
  out.run.on_attempt = [&out](const StepReport& rep, double, AttemptOutcome) {
    for (std::size_t i = 0; i < rep.history.size(); ++i) {
      out.refreshes += rep.history[i].refreshed ? 1 : 0;
      if (i > 0 && rep.history[i - 1].op == Operator::Cto && rep.history[i].op == Operator::Aeo)
        ++out.drops;
    }
  };
  out.failure = fem_test::run_to_end(out.run, toy);
  return out;
}

// The constraint rows of the committed state, K_λ·[u | v], against the size
// of their ∇u term: v equals ∇u in the mean of each element.
double constraint_error(const BiaxialRun& run) {
  const SecondGradientPart& sg = *run.problem.second_gradient;
  Eigen::VectorXd q(sg.layout.dof_count()), qu = Eigen::VectorXd::Zero(sg.layout.dof_count());
  q << run.fem.u, run.fem.sg;
  qu.head(run.fem.u.size()) = run.fem.u;
  const int nl = 4 * sg.layout.elements;
  const Eigen::VectorXd r = (sg.K * q).tail(nl), ru = (sg.K * qu).tail(nl);
  return r.cwiseAbs().maxCoeff() / ru.cwiseAbs().maxCoeff();
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace

TEST_CASE("refresh_on_stall with the second gradient: a stalling frozen operator gets a CTO",
          "[second_gradient][refresh]") {
  // The toy's near-plastic slope past e_p (k = −2): the frozen operator is
  // 50 times stiffer than the plateau and contracts the residual by about
  // 1 % per iteration. A CTO computed where it stalls enters the [u | v | λ]
  // system in the place of the frozen operator (the second-gradient block is
  // exact and unchanged), and every step converges in fewer iterations; the
  // reference is the frozen operator given 1 000 iterations. D = 0.01 N
  // (√(D/E) = 1 cm against elements of 0.5 m): the frozen operator does not
  // converge step 5 in 200 iterations; D = 1 N (10 cm): the second gradient
  // carries 50 times the multiplier, and stiffens the problem enough for the
  // frozen operator to converge in 200, slowly.
  for (double D : {0.01, 1.0}) {
    CAPTURE(D);
    const SgToyRun frozen = run_sg_toy(-2.0, 0, 200, D);
    const SgToyRun refresh = run_sg_toy(-2.0, 3, 200, D);
    const SgToyRun ref = run_sg_toy(-2.0, 0, 1000, D);
    CAPTURE(frozen.failure, refresh.failure, ref.failure);
    if (D < 0.1)
      CHECK(frozen.failure.find("no convergence in 200 iterations") != std::string::npos);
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
    // The second gradient carries force (λ ≠ 0, σ3 = 1) and its constraint holds.
    const SgLayout& l = refresh.run.problem.second_gradient->layout;
    CHECK(refresh.run.fem.sg.tail(4 * l.elements).cwiseAbs().maxCoeff() > 1e-4);
    CHECK(constraint_error(refresh.run) <= 1e-10);
  }
}

TEST_CASE("refresh_on_stall with the second gradient: a diverging CTO is taken back, v and λ too",
          "[second_gradient][refresh]") {
  // The toy's softening slope (k = 10): a CTO correction overshoots there,
  // the stiff frozen operator still contracts. The refreshed CTO diverges,
  // the attempt returns to the iterate it was computed at — u, v and λ — and
  // goes on with the frozen operator from there, exactly as the attempt that
  // never refreshed: every committed [u | v | λ] is bit for bit the frozen
  // run's. A take-back that left v and λ at the diverged iterate changes the
  // bits of the steps after it. (With D = 1 N the second gradient stiffens
  // the incremental problem enough for some refreshed CTOs to converge: no
  // longer the frozen run's path.)
  for (double D : {0.001, 0.01}) {
    CAPTURE(D);
    const SgToyRun frozen = run_sg_toy(10.0, 0, 200, D);
    const SgToyRun refresh = run_sg_toy(10.0, 3, 200, D);
    CAPTURE(frozen.failure, refresh.failure);
    REQUIRE(frozen.failure.empty());
    REQUIRE(refresh.failure.empty());
    CHECK(refresh.refreshes > 0);
    CHECK(refresh.drops > 0);
    REQUIRE(refresh.run.history.size() == frozen.run.history.size());
    for (std::size_t s = 1; s < frozen.run.history.size(); ++s) {
      CAPTURE(s);
      CHECK(refresh.run.history[s].converged);
      CHECK(std::memcmp(&refresh.run.history[s].axial_force, &frozen.run.history[s].axial_force,
                        sizeof(double)) == 0);
    }
    CHECK(same_bits(refresh.run.fem.u, frozen.run.fem.u));
    CHECK(same_bits(refresh.run.fem.sg, frozen.run.fem.sg));
    const SgLayout& l = refresh.run.problem.second_gradient->layout;
    CHECK(refresh.run.fem.sg.tail(4 * l.elements).cwiseAbs().maxCoeff() > 1e-5);
    CHECK(constraint_error(refresh.run) <= 1e-10);
  }
}
