// Tangent operators: the perturbation CTO of eq. (3) against the analytic
// ∂σ/∂ΔF (elastic: exact; neo-Hookean: first-order error O(ε)), the
// geometric part of ∂P/∂F and the follower-pressure stiffness against finite
// differences, and the CTO → AEO switch at the peak.
#include <catch2/catch.hpp>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/kinematics.hpp"
#include "femxdem/fem/tangent.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

std::vector<PointInfo> two_points() {
  std::vector<PointInfo> p(2);
  p[1].gp = 1;
  p[1].weak = true;
  return p;
}

double rel_diff(const Tangent4& a, const Tangent4& b) {
  return (a - b).norm() / b.norm();
}

}  // namespace

TEST_CASE("perturbation CTO of linear elasticity equals its analytic tangent", "[fem]") {
  LinearElastic mat(LinearElasticParams{100.0, 0.3, 1.0, 0.5});
  mat.allocate(two_points());
  Mat2 dF;
  dF << 2e-3, -1e-3, 5e-4, -3e-3;
  const std::vector<Mat2> dFs = {dF, dF};
  std::vector<Tangent4> cto, exact(2);
  perturbation_cto(mat, dFs, {}, 1e-6, cto);
  const std::vector<TrialRequest> req = {{0, dF}, {1, dF}};
  mat.analytic_tangent(req, exact);
  CHECK(rel_diff(cto[0], exact[0]) < 1e-7);  // linear: only round-off / ε
  CHECK(rel_diff(cto[1], exact[1]) < 1e-7);
  CHECK(exact[1].norm() == Approx(0.5 * exact[0].norm()).epsilon(1e-14));  // weak point: E·0.5
}

TEST_CASE("perturbation CTO of neo-Hookean converges to the analytic tangent as O(eps)", "[fem]") {
  NeoHookean mat(NeoHookeanParams{100.0, 0.3, 1.0});
  mat.allocate(two_points());
  Mat2 dF0;  // a committed, non-trivial state first
  dF0 << 0.05, 0.02, -0.03, -0.08;
  mat.commit(std::vector<Mat2>{dF0, dF0});
  Mat2 dF;
  dF << -0.02, 0.04, 0.01, 0.03;
  const std::vector<Mat2> dFs = {dF, dF};
  std::vector<Tangent4> exact(2);
  mat.analytic_tangent(std::vector<TrialRequest>{{0, dF}, {1, dF}}, exact);
  double previous = 0;
  for (double eps : {1e-3, 1e-4, 1e-5}) {
    std::vector<Tangent4> cto;
    perturbation_cto(mat, dFs, {}, eps, cto);
    const double err = rel_diff(cto[0], exact[0]);
    CAPTURE(eps, err, previous);
    CHECK(err < 10 * eps);  // O(ε) with a modest constant
    if (previous > 0) CHECK(previous / err == Approx(10).epsilon(0.1));  // first order
    previous = err;
  }
  // With the base stress supplied (4 evaluations) the result is the same.
  std::vector<Mat2> base(2);
  mat.trial(std::vector<TrialRequest>{{0, dF}, {1, dF}}, base);
  std::vector<Tangent4> c4, c5;
  perturbation_cto(mat, dFs, base, 1e-6, c4);
  perturbation_cto(mat, dFs, {}, 1e-6, c5);
  CHECK(c4[0] == c5[0]);
}

TEST_CASE("dP/dF of P = J sigma F^-T matches finite differences (geometric terms)", "[fem]") {
  const double mu = 40.0, lambda = 60.0;
  Mat2 F;
  F << 1.1, 0.2, -0.1, 0.9;
  const Tangent4 C = neo_hookean_dsigma_dF(F, mu, lambda);
  const Tangent4 A = first_piola_tangent(F, neo_hookean_stress(F, mu, lambda), C);
  const double h = 1e-6;
  Tangent4 Afd;
  for (int kl = 0; kl < 4; ++kl) {
    Mat2 Fp = F, Fm = F;
    Fp(kl / 2, kl % 2) += h;
    Fm(kl / 2, kl % 2) -= h;
    const Mat2 d = (first_piola(Fp, neo_hookean_stress(Fp, mu, lambda)) -
                    first_piola(Fm, neo_hookean_stress(Fm, mu, lambda))) /
                   (2 * h);
    for (int ij = 0; ij < 4; ++ij) Afd(ij, kl) = d(ij / 2, ij % 2);
  }
  CHECK(rel_diff(A, Afd) < 1e-8);
  // Hyperelastic: ∂P/∂F has major symmetry.
  CHECK((A - A.transpose()).norm() < 1e-10 * A.norm());
}

TEST_CASE("follower-pressure stiffness is minus the derivative of the pressure load", "[fem]") {
  BiaxialConfig c = fem_test::tight_config(2, 3, 0.01, 0.01);
  c.sigma3 = 3.0;
  const Problem pb = make_biaxial_problem(c);
  const int ndof = pb.mesh.dof_count();
  Eigen::VectorXd du(ndof);
  for (int d = 0; d < ndof; ++d) du(d) = 0.01 * std::sin(1.7 * d);  // arbitrary deformed state
  const std::vector<Tangent4> A(pb.mesh.gauss_count(), Tangent4::Zero());  // load stiffness only
  const PointGeometrySet g = point_geometry(pb.mesh, pb.mesh.x0);
  const auto t = tangent_triplets(pb, g, A);
  Eigen::SparseMatrix<double> K(ndof, ndof);
  K.setFromTriplets(t.begin(), t.end());
  const double h = 1e-6;
  double worst = 0;
  for (int d = 0; d < ndof; d += 7) {
    Eigen::VectorXd dp = du, dm = du;
    dp(d) += h;
    dm(d) -= h;
    const Eigen::VectorXd col =
        -(external_force(pb, pb.mesh.x0, dp) - external_force(pb, pb.mesh.x0, dm)) / (2 * h);
    worst = std::max(worst, (Eigen::VectorXd(K.col(d)) - col).norm());
  }
  CHECK(worst < 1e-8);
  CHECK(K.norm() > 0.1);  // not trivially zero
  // The load on a side of the undeformed sample is σ3·height, pointing inwards.
  const Eigen::VectorXd f = external_force(pb, pb.mesh.x0, Eigen::VectorXd::Zero(ndof));
  double fx_left = 0;
  for (int n : pb.mesh.left) fx_left += f(2 * n);
  CHECK(fx_left == Approx(c.sigma3 * c.height).epsilon(1e-13));
}

TEST_CASE(
    "cto_aeo: CTO while hardening, then the mean hardening CTO frozen from the first drop of q",
    "[fem]") {
  // Toy: axial compressive stress rises with E' up to e_p = 3e-3 and then
  // falls with slope k = 0.1·E (fem_test_helpers.hpp).
  const double E = 100.0, nu = 0.3, ep = 3e-3, k = 10.0;
  fem_test::SofteningToy mat(E, nu, 1.0, ep, k);
  BiaxialConfig c = fem_test::tight_config(1, 2, 6e-3, 1e-3);
  c.tangent.operator_ = TangentStrategy::CtoThenAeo;
  c.tangent.epsilon = 1e-7;
  BiaxialRun run = biaxial_start(c, mat);
  while (!biaxial_finished(run)) biaxial_advance(run, mat);
  REQUIRE(run.history.size() == 7);
  const std::vector<std::string> ops = {"none", "cto", "cto", "cto", "cto", "aeo", "aeo"};
  for (std::size_t s = 0; s < ops.size(); ++s) {
    CAPTURE(s);
    CHECK(run.history[s].op == ops[s]);
    CHECK(run.history[s].converged);
  }
  CHECK(run.peak_step == 4);  // q(4) < q(3): the first drop
  REQUIRE(run.tangent.frozen);
  // The toy is linear in the total F = (I + ΔF)·F_n, so its CTO in step k is
  // C_ijkl = Σ_q D_ij,kq F_n,lq with F_n = diag(width, 1 − ε11) at the start
  // of the step; the AEO is the mean over all Newton iterations of steps
  // 1 … 3 (the hardening steps).
  Tangent4 expected = Tangent4::Zero();
  double iterations = 0;
  for (int step = 1; step <= 3; ++step) {
    const MacroRecord& before = run.history[step - 1];
    const Mat2 Fn = (Mat2() << before.width_top, 0, 0, 1 - before.eps11).finished();
    Tangent4 Ck = Tangent4::Zero();
    for (int ij = 0; ij < 4; ++ij)
      for (int kk = 0; kk < 2; ++kk)
        for (int l = 0; l < 2; ++l)
          for (int q = 0; q < 2; ++q)
            Ck(ij, 2 * kk + l) += mat.elastic()(ij, 2 * kk + q) * Fn(l, q);
    expected += run.history[step].newton_iterations * Ck;
    iterations += run.history[step].newton_iterations;
  }
  expected /= iterations;
  for (const Tangent4& a : run.tangent.aeo) CHECK(rel_diff(a, expected) < 1e-6);
  // q follows the toy's closed form through the peak (small-strain, O(ε)).
  const double Ep = E / (1 - nu * nu);
  CHECK(run.history[3].q_over_sigma3 == Approx(Ep * ep).epsilon(0.02));
  CHECK(run.history[6].q_over_sigma3 == Approx(Ep * ep - k * 3e-3).epsilon(0.02));
}

TEST_CASE("tangent strategy aeo freezes the first CTO, and end_step bookkeeping", "[fem]") {
  LinearElastic mat(LinearElasticParams{100.0, 0.3, 0.0, 1.0});
  mat.allocate(two_points());
  TangentSettings s;
  s.operator_ = TangentStrategy::Aeo;
  TangentState t = make_tangent_state(2);
  const std::vector<Mat2> dF(2, Mat2::Zero());
  std::vector<Tangent4> C;
  CHECK(current_operator(s, t) == Operator::Aeo);
  compute_operator(s, t, mat, dF, {}, C);
  REQUIRE(t.frozen);
  CHECK(rel_diff(t.aeo[0], linear_elastic_tangent(100.0, 0.3)) < 1e-7);

  // cto_aeo: two converged hardening attempts averaged; an accepted
  // unconverged one (50) and the peak step (100) excluded.
  TangentSettings s2;
  TangentState t2 = make_tangent_state(1);
  for (double v : {1.0, 50.0, 3.0, 100.0}) {
    begin_attempt(t2);
    t2.attempt_sum[0] = Tangent4::Constant(v);
    t2.attempt_count = 1;
    end_step(s2, t2, v == 100.0, v != 50.0);
  }
  REQUIRE(t2.frozen);
  CHECK(t2.aeo[0](0, 0) == 2.0);
  CHECK(current_operator(s2, t2) == Operator::Aeo);
}

TEST_CASE("a failed CTO attempt freezes the AEO of the hardening CTOs so far", "[fem]") {
  TangentSettings s;
  TangentState t = make_tangent_state(1);
  CHECK_FALSE(freeze_aeo_after_cto_failure(s, t));  // no hardening CTO yet: nothing to freeze
  for (double v : {2.0, 4.0}) {
    begin_attempt(t);
    t.attempt_sum[0] = Tangent4::Constant(v);
    t.attempt_count = 1;
    end_step(s, t, false, true);
  }
  TangentState off = t;
  TangentSettings s_off = s;
  s_off.aeo_on_cto_failure = false;
  CHECK_FALSE(freeze_aeo_after_cto_failure(s_off, off));
  CHECK_FALSE(off.frozen);
  REQUIRE(freeze_aeo_after_cto_failure(s, t));
  CHECK(t.frozen);
  CHECK(t.aeo[0](0, 0) == 3.0);
  CHECK(current_operator(s, t) == Operator::Aeo);
  CHECK_FALSE(freeze_aeo_after_cto_failure(s, t));  // once
}

TEST_CASE("below_peak: a drop below the largest q so far by more than peak_drop", "[fem]") {
  struct Case {
    const char* what;
    std::vector<double> before;
    double q, peak_drop;
    bool peak;
  };
  const std::vector<Case> cases{
      {"rising", {0.0, 1.0, 2.0}, 2.1, 0.0, false},
      {"any drop with peak_drop 0", {0.0, 1.0, 2.0}, 1.999, 0.0, true},
      // cgm2 standard calibrated, packing 2 (docs/solver.md): a 0.19 % dip at
      // 0.9 % froze the AEO there, long before the peak at 1.3 %.
      {"a dip smaller than peak_drop", {0.0, 2.4178, 2.4228}, 2.4183, 0.01, false},
      {"a drop larger than peak_drop", {0.0, 2.4178, 2.8663}, 2.8200, 0.01, true},
      // 0.4 % per step: never 1 % below the previous step, 1.2 % below the
      // peak after three.
      {"a slow decline, two steps", {0.0, 3.0, 2.988}, 2.976, 0.01, false},
      {"a slow decline, three steps", {0.0, 3.0, 2.988, 2.976}, 2.964, 0.01, true},
      {"equal to the bar is not below it", {0.0, 2.0}, 1.98, 0.01, false},
      {"no step before", {}, 1.0, 0.0, false},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    CHECK(below_peak(c.before, c.q, c.peak_drop) == c.peak);
  }
}
