// Patch test: a distorted Q8 patch (straight edges, midside nodes at the
// middle) with the boundary displaced by an affine field must reproduce that
// field exactly inside, with a uniform stress, for a linear and a
// finite-strain material alike (the updated-Lagrangian step is exact for a
// uniform F).
#include <catch2/catch.hpp>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/newton.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

void run_patch(Material& material, const Mat2& G, const TangentSettings& ts) {
  Problem pb = fem_test::boundary_fixed_patch();
  const DofMap dofs = make_dof_map(pb);
  FemState st = make_fem_state(pb, material);
  Eigen::VectorXd du_fixed(pb.fixed_dofs.size());
  for (std::size_t k = 0; k < pb.fixed_dofs.size(); ++k) {
    const int d = pb.fixed_dofs[k];
    du_fixed(k) = (G * pb.mesh.x0[d / 2])(d % 2);
  }
  NewtonSettings ns;
  ns.tol_force = 1e-12;
  ns.tol_disp = 1e-12;
  TangentState t = make_tangent_state(pb.mesh.gauss_count());
  StepSolution sol;
  const StepReport rep = newton_solve_step(pb, dofs, ns, ts, t, material, st, du_fixed, sol);
  REQUIRE(rep.converged);
  commit_step(pb, material, st, sol);

  const double scale = (G * Vec2(1, 1)).norm();
  double err = 0;
  for (int n = 0; n < pb.mesh.node_count(); ++n)
    err = std::max(err, (Vec2(st.u(2 * n), st.u(2 * n + 1)) - G * pb.mesh.x0[n]).norm());
  CAPTURE(rep.iterations, err, scale);
  CHECK(err <= 1e-10 * scale);
  double smax = 0, sdev = 0;
  for (const Mat2& s : st.sigma) {
    smax = std::max(smax, s.norm());
    sdev = std::max(sdev, (s - st.sigma[0]).norm());
  }
  CHECK(sdev <= 1e-10 * smax);
}

}  // namespace

TEST_CASE("patch test: a distorted Q8 patch reproduces a uniform strain (linear elastic)",
          "[fem]") {
  LinearElastic mat(LinearElasticParams{100.0, 0.3, 0.0, 1.0});
  Mat2 G;
  G << 1e-3, 4e-4, -2e-4, -6e-4;
  TangentSettings ts;
  ts.operator_ = TangentStrategy::Analytic;
  run_patch(mat, G, ts);
}

TEST_CASE("patch test: uniform finite strain with neo-Hookean and the perturbation CTO", "[fem]") {
  NeoHookean mat(NeoHookeanParams{100.0, 0.3, 1.0});
  Mat2 G;
  G << 0.08, 0.05, -0.03, -0.10;
  TangentSettings ts;
  ts.operator_ = TangentStrategy::Cto;
  ts.epsilon = 1e-7;
  run_patch(mat, G, ts);
}
