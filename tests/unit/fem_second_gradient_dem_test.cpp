// The second-gradient driver with the DEM Volume Element as its Material
// (femxdem-tiny: 2 × 4 elements, 60-disc VEs whose trials continue from the
// last iterate, perturbation CTO): the steps converge at the scene's
// tolerances, the multiplier constraint holds, and with a length
// √(D/E) far below the element the axial response is the first-gradient
// one of the production Newton.
#include <catch2/catch.hpp>
#include <cmath>

#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/newton.hpp"
#include "femxdem/fem/second_gradient_solver.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

// One nominal load step of the scene: the top moves down by load_step·H.
Eigen::VectorXd top_increment(const Problem& pb, const BiaxialConfig& c) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(pb.fixed_dofs.size());
  for (std::size_t k = 0; k < pb.fixed_dofs.size(); ++k) {
    const int dof = pb.fixed_dofs[k];
    if (dof % 2 == 1 && pb.mesh.x0[dof / 2].y() == c.height) d(k) = -c.load_step * c.height;
  }
  return d;
}

// The top's axial reaction −Σ (f_int − f_ext)_y per unit thickness.
double axial_force(const Problem& pb, const Eigen::VectorXd& residual) {
  double f = 0;
  for (int n : pb.mesh.top) f -= residual(2 * n + 1);
  return f;
}

}  // namespace

TEST_CASE(
    "second gradient: the driver converges with the DEM VE and matches the first-gradient "
    "response for a small length",
    "[fem][dem][second_gradient]") {
  const MacroScene scene = parse_macro_scene(load_scene("femxdem-tiny"));
  const BiaxialConfig& c = scene.config;
  constexpr int kSteps = 3;

  SecondGradientProblem sp;
  sp.base = make_biaxial_problem(c);
  sp.modulus = 1e3;  // [N]: √(D/E) ~ mm for a VE modulus ~ 10⁸ Pa, elements 0.5 m
  SgNewtonSettings ns;
  ns.tol_force = c.newton.tol_force;
  ns.tol_disp = c.newton.tol_disp;
  ns.cto_epsilon = c.tangent.epsilon;
  std::unique_ptr<Material> dem = make_macro_material(scene);
  REQUIRE(dem->continues_trials());
  SecondGradientSolver solver(sp, *dem, ns);
  std::vector<double> f_sg;
  for (int s = 0; s < kSteps; ++s) {
    const SgStepReport rep = solver.step(top_increment(sp.base, c));
    CAPTURE(s, rep.failure, rep.iterations, rep.force_ratio);
    REQUIRE(rep.converged);
    CHECK(rep.force_ratio <= c.newton.tol_force);
    f_sg.push_back(axial_force(sp.base, solver.state().fem.residual));
  }

  // The constraint rows are linear: solved to round-off whatever the VE.
  const Eigen::VectorXd q = solver.committed_unknowns();
  const Eigen::VectorXd r = solver.second_gradient_residual(q);
  const SgLayout& L = solver.layout();
  const double scale = r.head(L.v_offset()).cwiseAbs().maxCoeff() + q.head(L.v_offset()).norm();
  CHECK(r.tail(4 * L.elements).cwiseAbs().maxCoeff() <= 1e-10 * scale);

  // The production first-gradient Newton on the same steps.
  std::unique_ptr<Material> dem_fg = make_macro_material(scene);
  FemState st = make_fem_state(sp.base, *dem_fg);
  const DofMap dofs = make_dof_map(sp.base);
  NewtonSettings nfg = c.newton;
  TangentSettings ts = c.tangent;
  ts.operator_ = TangentStrategy::Cto;
  nfg.predictor = Predictor::Tangent;
  TangentState t = make_tangent_state(sp.base.mesh.gauss_count());
  for (int s = 0; s < kSteps; ++s) {
    StepSolution sol;
    const StepReport rep =
        newton_solve_step(sp.base, dofs, nfg, ts, t, *dem_fg, st, top_increment(sp.base, c), sol);
    REQUIRE(rep.converged);
    commit_step(sp.base, *dem_fg, st, sol);
    const double f_fg = axial_force(sp.base, st.residual);
    CAPTURE(s, f_sg[s], f_fg);
    // Both solve the same equations to FNORM/RNORM ≤ tol_force with VEs
    // whose answers depend on the path of the iterates: agreement to the
    // tolerance, not to round-off (measured: 0.02–0.14 %).
    CHECK(f_sg[s] == Approx(f_fg).epsilon(c.newton.tol_force));
    CHECK(f_sg[s] > 0);
  }
}
