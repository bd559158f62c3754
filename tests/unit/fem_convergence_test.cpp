// Mesh convergence on a manufactured solution. On the unit square, with all
// boundary DOFs fixed at zero and the body force b = −div σ(u*) of
//   u*_x = A sin(πx) sin(πy),  u*_y = A sin(2πx) sin(πy)
// for Hooke's law (plane strain), the Q8 solution must converge like h³ in
// the L2 norm of displacement and h² in the energy norm. A is tiny so the
// geometric non-linearity of the updated-Lagrangian step (relative O(A))
// stays far below the discretisation errors.
#include <catch2/catch.hpp>
#include <cmath>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/newton.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

const double kPi = 3.14159265358979323846;
const double kA = 1e-8, kE = 1.0, kNu = 0.3;
const double kLambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), kMu = kE / (2 * (1 + kNu));

Vec2 exact_u(const Vec2& p) {
  const double x = p.x(), y = p.y();
  return kA *
         Vec2(std::sin(kPi * x) * std::sin(kPi * y), std::sin(2 * kPi * x) * std::sin(kPi * y));
}

Mat2 exact_grad(const Vec2& p) {  // H_ij = ∂u_i/∂x_j
  const double x = p.x(), y = p.y();
  Mat2 H;
  H << kPi * std::cos(kPi * x) * std::sin(kPi * y), kPi * std::sin(kPi * x) * std::cos(kPi * y),
      2 * kPi * std::cos(2 * kPi * x) * std::sin(kPi * y),
      kPi * std::sin(2 * kPi * x) * std::cos(kPi * y);
  return kA * H;
}

// b = −[(λ + μ) ∇(div u) + μ Δu].
Vec2 body_force(const Vec2& p) {
  const double x = p.x(), y = p.y(), pi2 = kPi * kPi;
  const double ddx_div = kA * (-pi2 * std::sin(kPi * x) * std::sin(kPi * y) +
                               2 * pi2 * std::cos(2 * kPi * x) * std::cos(kPi * y));
  const double ddy_div = kA * (pi2 * std::cos(kPi * x) * std::cos(kPi * y) -
                               pi2 * std::sin(2 * kPi * x) * std::sin(kPi * y));
  const Vec2 u = exact_u(p);
  const Vec2 lap(-2 * pi2 * u.x(), -5 * pi2 * u.y());
  return -((kLambda + kMu) * Vec2(ddx_div, ddy_div) + kMu * lap);
}

struct Errors {
  double l2, energy;
};

Errors solve(int n) {
  Problem pb;
  pb.mesh = make_structured_mesh(1.0, 1.0, n, n);
  pb.body_force = body_force;
  for (const auto* set : {&pb.mesh.base, &pb.mesh.top, &pb.mesh.left, &pb.mesh.right})
    for (int node : *set) {
      pb.fixed_dofs.push_back(2 * node);
      pb.fixed_dofs.push_back(2 * node + 1);
    }
  std::sort(pb.fixed_dofs.begin(), pb.fixed_dofs.end());
  pb.fixed_dofs.erase(std::unique(pb.fixed_dofs.begin(), pb.fixed_dofs.end()), pb.fixed_dofs.end());
  LinearElastic mat(LinearElasticParams{kE, kNu, 0.0, 1.0});
  const DofMap dofs = make_dof_map(pb);
  FemState st = make_fem_state(pb, mat);
  NewtonSettings ns;
  ns.tol_force = 1e-10;
  ns.tol_disp = 1e-10;
  TangentSettings ts;
  ts.operator_ = TangentStrategy::Elastic;
  TangentState t = make_tangent_state(pb.mesh.gauss_count());
  StepSolution sol;
  const StepReport rep = newton_solve_step(pb, dofs, ns, ts, t, mat, st,
                                           Eigen::VectorXd::Zero(pb.fixed_dofs.size()), sol);
  REQUIRE(rep.converged);

  // Errors on the initial mesh (the solution is a displacement field on x0).
  const Tangent4 D = linear_elastic_tangent(kE, kNu);
  double l2 = 0, en = 0;
  for (const Element& el : pb.mesh.elements) {
    const NodeCoords xe = element_coordinates(pb.mesh.x0, el);
    Eigen::Matrix<double, 8, 2> ue;
    for (int a = 0; a < 8; ++a) ue.row(a) << sol.du(2 * el[a]), sol.du(2 * el[a] + 1);
    for (const GaussPoint& g : kGauss3x3) {
      const PointGeometry pg = q8_geometry(xe, g.xi, g.eta);
      const Vec2 eu = ue.transpose() * pg.N - exact_u(pg.x);
      const Mat2 eH = ue.transpose() * pg.dNdx - exact_grad(pg.x);
      const Mat2 ee = 0.5 * (eH + eH.transpose());
      const Eigen::Vector4d e(ee(0, 0), ee(0, 1), ee(1, 0), ee(1, 1));
      l2 += g.weight * pg.detJ * eu.squaredNorm();
      en += g.weight * pg.detJ * e.dot(D * e);
    }
  }
  return {std::sqrt(l2) / kA, std::sqrt(en) / kA};  // relative to the amplitude
}

}  // namespace

TEST_CASE("Q8 mesh convergence: L2 error ~ h^3, energy error ~ h^2", "[fem]") {
  const Errors e8 = solve(8), e16 = solve(16), e32 = solve(32);
  const double r_l2_a = std::log2(e8.l2 / e16.l2), r_l2_b = std::log2(e16.l2 / e32.l2);
  const double r_en_a = std::log2(e8.energy / e16.energy),
               r_en_b = std::log2(e16.energy / e32.energy);
  CAPTURE(e8.l2, e16.l2, e32.l2, e8.energy, e16.energy, e32.energy, r_l2_a, r_l2_b, r_en_a, r_en_b);
  // Rates on the two mesh pairs, each within ±0.15 of the theory.
  CHECK(r_l2_a == Approx(3.0).margin(0.15));
  CHECK(r_l2_b == Approx(3.0).margin(0.15));
  CHECK(r_en_a == Approx(2.0).margin(0.15));
  CHECK(r_en_b == Approx(2.0).margin(0.15));
  // The errors are discretisation errors, far above the geometric
  // non-linearity (relative O(A)).
  CHECK(e32.l2 > 1e3 * kA);
}
