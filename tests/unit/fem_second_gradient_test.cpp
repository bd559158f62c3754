// The local second-gradient element (fem/second_gradient*.hpp) against
// references that do not come from it: the exact affine field of a patch
// test and the production first-gradient Newton on the same problem; the
// divergence theorem for the multiplier constraint; and the closed-form
// width of a localised zone in a softening shear layer
// (docs/second-gradient.md §4), which the classical element cannot keep.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "fem_shear_softening_toy.hpp"
#include "fem_test_helpers.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/linear_elastic.hpp"
#include "femxdem/fem/neo_hookean.hpp"
#include "femxdem/fem/newton.hpp"
#include "femxdem/fem/second_gradient.hpp"
#include "femxdem/fem/second_gradient_solver.hpp"

using namespace femxdem;
using namespace femxdem::fem;

namespace {

// The patch with every boundary DOF fixed.
Problem boundary_fixed_problem() {
  return fem_test::boundary_fixed_patch();
}

template <class Field>
Eigen::VectorXd fixed_values(const Problem& pb, Field u) {
  Eigen::VectorXd d(pb.fixed_dofs.size());
  for (std::size_t k = 0; k < pb.fixed_dofs.size(); ++k) {
    const int dof = pb.fixed_dofs[k];
    d(k) = u(pb.mesh.x0[dof / 2])(dof % 2);
  }
  return d;
}

// A material seen without its analytic tangent, so that the driver takes
// its perturbation-CTO path (the one a DEM Volume Element needs).
class WithoutAnalyticTangent final : public Material {
 public:
  explicit WithoutAnalyticTangent(Material& m) : m_(m) {}
  std::string name() const override { return m_.name(); }
  void allocate(const std::vector<PointInfo>& points) override { m_.allocate(points); }
  void trial(std::span<const TrialRequest> r, std::span<Mat2> sigma) override {
    m_.trial(r, sigma);
  }
  void commit(std::span<const Mat2> dF) override { m_.commit(dF); }
  void committed_stress(std::span<Mat2> sigma) const override { m_.committed_stress(sigma); }

 private:
  Material& m_;
};

}  // namespace

TEST_CASE("second gradient: a homogeneous deformation passes the patch test",
          "[fem][second_gradient]") {
  Mat2 G;
  G << 1e-3, 4e-4, -2e-4, -6e-4;
  const auto affine = [&](const Vec2& x) -> Vec2 { return G * x; };
  const LinearElasticParams lp{100.0, 0.3, 0.0, 1.0};

  SECTION("the second-gradient and constraint residual of u = G·x, v = G, λ = 0 is zero") {
    const Mesh mesh = fem_test::distorted_patch();
    const SgLayout L = make_sg_layout(mesh);
    const double D = 7.0;
    const Eigen::SparseMatrix<double> K = second_gradient_matrix(mesh, L, D);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(L.dof_count());
    for (int n = 0; n < mesh.node_count(); ++n) q.segment<2>(2 * n) = G * mesh.x0[n];
    for (int c = 0; c < L.corners; ++c)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) q(L.v_dof(c, i, j)) = G(i, j);
    const Eigen::VectorXd r = K * q;
    // Scale: the size of each term before they cancel.
    const double scale = (K.cwiseAbs() * q.cwiseAbs()).maxCoeff();
    CAPTURE(r.cwiseAbs().maxCoeff(), scale);
    CHECK(r.cwiseAbs().maxCoeff() <= 1e-13 * scale);
    // Not a trivial zero: a v that is not ∇u leaves a residual.
    q(L.v_dof(0, 0, 1)) += 1e-4;
    CHECK((K * q).cwiseAbs().maxCoeff() > 1e-3 * scale);
  }

  SECTION("the solved fields are the affine ones and the first-gradient solution, for D > 0") {
    for (const double D : {1e-3, 1.0, 1e3}) {
      CAPTURE(D);
      SecondGradientProblem sp;
      sp.base = boundary_fixed_problem();
      sp.modulus = D;
      LinearElastic mat(lp);
      SecondGradientSolver solver(sp, mat);
      const SgStepReport rep = solver.step(fixed_values(sp.base, affine));
      CAPTURE(rep.failure, rep.iterations);
      REQUIRE(rep.converged);
      const SecondGradientState& s = solver.state();

      // The production first-gradient Newton on the same problem.
      LinearElastic mat_fg(lp);
      FemState fg = make_fem_state(sp.base, mat_fg);
      NewtonSettings ns;
      ns.tol_force = 1e-12;
      ns.tol_disp = 1e-12;
      TangentSettings ts;
      ts.operator_ = TangentStrategy::Analytic;
      TangentState t = make_tangent_state(sp.base.mesh.gauss_count());
      StepSolution sol;
      REQUIRE(newton_solve_step(sp.base, make_dof_map(sp.base), ns, ts, t, mat_fg, fg,
                                fixed_values(sp.base, affine), sol)
                  .converged);
      commit_step(sp.base, mat_fg, fg, sol);

      const double uscale = (G * Vec2(1, 1)).norm();
      double err_exact = 0, err_fg = 0;
      for (int n = 0; n < sp.base.mesh.node_count(); ++n) {
        const Vec2 u(s.fem.u(2 * n), s.fem.u(2 * n + 1));
        err_exact = std::max(err_exact, (u - G * sp.base.mesh.x0[n]).norm());
        err_fg = std::max(err_fg, (u - Vec2(fg.u(2 * n), fg.u(2 * n + 1))).norm());
      }
      CHECK(err_exact <= 1e-10 * uscale);
      CHECK(err_fg <= 1e-10 * uscale);
      double smax = 0, sdiff = 0, vdiff = 0, lmax = 0;
      for (int p = 0; p < sp.base.mesh.gauss_count(); ++p) {
        smax = std::max(smax, fg.sigma[p].norm());
        sdiff = std::max(sdiff, (s.fem.sigma[p] - fg.sigma[p]).norm());
      }
      for (int c = 0; c < solver.layout().corners; ++c)
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j)
            vdiff = std::max(vdiff, std::abs(s.v(4 * c + 2 * i + j) - G(i, j)));
      lmax = s.lambda.cwiseAbs().maxCoeff();
      CAPTURE(err_exact, err_fg, sdiff, smax, vdiff, lmax);
      CHECK(sdiff <= 1e-10 * smax);
      CHECK(vdiff <= 1e-10 * G.norm());
      CHECK(lmax <= 1e-10 * smax);  // λ is a stress: the second gradient carries nothing
    }
  }
}

TEST_CASE(
    "second gradient: a uniform finite strain with the perturbation CTO passes the patch test",
    "[fem][second_gradient]") {
  // A material without an analytic tangent takes the driver's CTO path. The
  // second-gradient terms are on x0 in the total displacement, so a uniform
  // F = I + G still has v = G, Σ = 0 and λ = 0 exactly, whatever the size of G.
  Mat2 G;
  G << 0.08, 0.05, -0.03, -0.10;
  SecondGradientProblem sp;
  sp.base = boundary_fixed_problem();
  sp.modulus = 2.0;
  NeoHookean neo(NeoHookeanParams{100.0, 0.3, 1.0});
  WithoutAnalyticTangent mat(neo);
  SgNewtonSettings ns;
  ns.cto_epsilon = 1e-7;
  SecondGradientSolver solver(sp, mat, ns);
  REQUIRE_FALSE(mat.has_analytic_tangent());
  const SgStepReport rep =
      solver.step(fixed_values(sp.base, [&](const Vec2& x) -> Vec2 { return G * x; }));
  CAPTURE(rep.failure, rep.iterations);
  REQUIRE(rep.converged);
  const SecondGradientState& s = solver.state();
  double err = 0, vdiff = 0, smax = 0, sdev = 0;
  for (int n = 0; n < sp.base.mesh.node_count(); ++n)
    err = std::max(err, (Vec2(s.fem.u(2 * n), s.fem.u(2 * n + 1)) - G * sp.base.mesh.x0[n]).norm());
  for (int c = 0; c < solver.layout().corners; ++c)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        vdiff = std::max(vdiff, std::abs(s.v(4 * c + 2 * i + j) - G(i, j)));
  for (const Mat2& sig : s.fem.sigma) {
    smax = std::max(smax, sig.norm());
    sdev = std::max(sdev, (sig - s.fem.sigma[0]).norm());
  }
  CAPTURE(err, vdiff, sdev, smax);
  CHECK(err <= 1e-10 * G.norm());
  CHECK(vdiff <= 1e-10 * G.norm());
  CHECK(sdev <= 1e-10 * smax);
  CHECK(s.lambda.cwiseAbs().maxCoeff() <= 1e-10 * smax);
}

TEST_CASE("second gradient: bad input is refused with the key and its range",
          "[fem][second_gradient]") {
  LinearElastic mat(LinearElasticParams{100.0, 0.3, 0.0, 1.0});
  SecondGradientProblem sp;
  sp.base = boundary_fixed_problem();
  for (const double D : {0.0, -1.0, std::nan("")}) {
    sp.modulus = D;
    CHECK_THROWS_WITH(SecondGradientSolver(sp, mat),
                      Catch::Contains("second_gradient.modulus must be > 0"));
  }
  sp.modulus = 1.0;
  sp.fixed_v_dofs = {0};  // a u DOF, not a v one
  CHECK_THROWS_AS(SecondGradientSolver(sp, mat), InputError);

  // The production Newton: a coupling of another mesh, and the options not
  // verified with a second gradient, are refused before any iteration.
  const Problem& pb = sp.base;
  const SgLayout L = make_sg_layout(pb.mesh);
  const Eigen::SparseMatrix<double> K = second_gradient_matrix(pb.mesh, L, 1.0);
  FemState st = make_fem_state(pb, mat);
  TangentSettings ts;
  ts.operator_ = TangentStrategy::Analytic;
  TangentState t = make_tangent_state(pb.mesh.gauss_count());
  const Eigen::VectorXd du = Eigen::VectorXd::Zero(pb.fixed_dofs.size());
  SgCoupling c;
  c.layout = &L;
  c.K = &K;
  c.committed = Eigen::VectorXd::Zero(L.dof_count() - 1);
  StepSolution sol;
  NewtonSettings ns;
  CHECK_THROWS_WITH(newton_solve_step(pb, make_dof_map(pb), ns, ts, t, mat, st, du, sol, &c),
                    Catch::Contains("does not match the problem"));
  c.committed = Eigen::VectorXd::Zero(L.dof_count());
  CHECK(newton_solve_step(pb, make_dof_map(pb), ns, ts, t, mat, st, du, sol, &c).converged);
}

TEST_CASE("second gradient: the multipliers make v equal ∇u in the mean of every element",
          "[fem][second_gradient]") {
  // A non-homogeneous boundary displacement, so that v varies and differs
  // from ∇u pointwise; the means are compared with the divergence theorem,
  // ∫_e ∂u_i/∂x_j dV = ∮_∂e u_i n_j ds (3-point rule per quadratic edge),
  // and ∫_e v dV by a 3×3 rule: neither is the element's 2×2 rule.
  SecondGradientProblem sp;
  sp.base = boundary_fixed_problem();
  sp.modulus = 0.05;
  const auto field = [](const Vec2& x) -> Vec2 {
    return 1e-3 * Vec2(x.x() * x.y() + 0.3 * x.y() * x.y(), -0.5 * x.x() * x.x() + 0.2 * x.x());
  };
  LinearElastic mat(LinearElasticParams{100.0, 0.3, 0.0, 1.0});
  SecondGradientSolver solver(sp, mat);
  const SgStepReport rep = solver.step(fixed_values(sp.base, field));
  CAPTURE(rep.failure);
  REQUIRE(rep.converged);
  const Mesh& mesh = sp.base.mesh;
  const SgLayout& L = solver.layout();
  const SecondGradientState& s = solver.state();

  double worst = 0, scale = 0, v_spread = 0;
  const int edges[4][3] = {{0, 4, 1}, {1, 5, 2}, {2, 6, 3}, {3, 7, 0}};  // counter-clockwise
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Element& el = mesh.elements[e];
    Mat2 grad_u = Mat2::Zero();
    for (const auto& edge : edges)
      for (const auto& [sg, w] : kGaussLine3) {
        const auto N = edge3_shape(sg);
        const auto dN = edge3_shape_grads(sg);
        Vec2 u = Vec2::Zero(), t = Vec2::Zero();
        for (int k = 0; k < 3; ++k) {
          const int node = el[edge[k]];
          u += N[k] * Vec2(s.fem.u(2 * node), s.fem.u(2 * node + 1));
          t += dN[k] * mesh.x0[node];
        }
        grad_u += w * u * Vec2(t.y(), -t.x()).transpose();  // outward n·ds = (dy, −dx)
      }
    Mat2 v_int = Mat2::Zero();
    const NodeCoords xe = element_coordinates(mesh.x0, el);
    for (const GaussPoint& gp : kGauss3x3) {
      const PointGeometry g = q8_geometry(xe, gp.xi, gp.eta);
      const Eigen::Vector4d M = bilinear_shape(gp.xi, gp.eta);
      for (int b = 0; b < 4; ++b) {
        const int c = L.corner_of_node[el[b]];
        Mat2 vb;
        vb << s.v(4 * c), s.v(4 * c + 1), s.v(4 * c + 2), s.v(4 * c + 3);
        v_int += gp.weight * g.detJ * M(b) * vb;
      }
    }
    worst = std::max(worst, (v_int - grad_u).norm());
    scale = std::max(scale, grad_u.norm());
  }
  for (int c = 1; c < L.corners; ++c)
    v_spread = std::max(v_spread, (s.v.segment<4>(4 * c) - s.v.segment<4>(0)).norm());
  CAPTURE(worst, scale, v_spread);
  CHECK(worst <= 1e-10 * scale);
  CHECK(v_spread > 1e-4);  // v is far from uniform: the check is not of a homogeneous field
}

namespace {

// The softening shear layer of docs/second-gradient.md §4: a strip W × L
// (x across, y through the layer) on nx = 1 × ny elements, u_y = 0 at every
// node, u_x = 0 at the base and u_x = U at the top, so the solution is the
// one-dimensional u_x(y) of an infinite layer; the weak Gauss points of the
// element row ny/2 (τ_p lowered by 1 %) start the localisation.
constexpr double kL = 1.0, kW = 0.05;

Problem layer_problem(int ny, int nx = 1) {
  Problem pb;
  pb.mesh = make_structured_mesh(kW, kL, nx, ny);
  std::vector<char> fix_x(pb.mesh.node_count(), 0);
  for (int n : pb.mesh.base) fix_x[n] = 1;
  for (int n : pb.mesh.top) fix_x[n] = 1;
  for (int n = 0; n < pb.mesh.node_count(); ++n) {
    if (fix_x[n]) pb.fixed_dofs.push_back(2 * n);
    pb.fixed_dofs.push_back(2 * n + 1);
  }
  pb.weak_points.assign(pb.mesh.gauss_count(), 0);
  for (int i = 0; i < nx; ++i)
    for (int g = 0; g < 4; ++g) pb.weak_points[4 * mesh_element_index(pb.mesh, i, ny / 2) + g] = 1;
  return pb;
}

// The prescribed increments: ΔU at the top's u_x, 0 elsewhere.
Eigen::VectorXd layer_increment(const Problem& pb, double dU) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(pb.fixed_dofs.size());
  for (std::size_t k = 0; k < pb.fixed_dofs.size(); ++k) {
    const int dof = pb.fixed_dofs[k];
    if (dof % 2 == 0 && pb.mesh.x0[dof / 2].y() == kL) d(k) = dU;
  }
  return d;
}

// The shear traction the top carries, T = Σ reactions_x / W.
double top_traction(const Problem& pb, const Eigen::VectorXd& residual) {
  double f = 0;
  for (int n : pb.mesh.top) f += residual(2 * n);
  return f / kW;
}

// Width of the loading zone of the last step from a profile (y, Δγ) of the
// shear-strain increment through the layer: the distance between the zero
// crossings either side of its maximum (linear interpolation between
// samples). In the closed-form solution the increment is positive inside
// the zone, negative (elastic unloading) outside, and crosses zero with a
// continuous slope at the zone's edges.
double loading_zone_width(std::vector<std::pair<double, double>> prof) {
  std::sort(prof.begin(), prof.end());
  std::size_t m = 0;
  for (std::size_t i = 1; i < prof.size(); ++i)
    if (prof[i].second > prof[m].second) m = i;
  const auto crossing = [&](std::size_t a, std::size_t b) {  // a inside (> 0), b outside (≤ 0)
    const double ya = prof[a].first, yb = prof[b].first, fa = prof[a].second, fb = prof[b].second;
    return ya + (yb - ya) * fa / (fa - fb);
  };
  std::size_t hi = m, lo = m;
  while (hi + 1 < prof.size() && prof[hi + 1].second > 0) ++hi;
  while (lo > 0 && prof[lo - 1].second > 0) --lo;
  REQUIRE(hi + 1 < prof.size());  // the zone is inside the layer
  REQUIRE(lo > 0);
  return crossing(hi, hi + 1) - crossing(lo, lo - 1);
}

// The classical element's profile: Δγ = ΔF_xy + ΔF_yx at the Gauss points,
// the two of one level averaged.
std::vector<std::pair<double, double>> gauss_profile(const Problem& pb,
                                                     const std::vector<Mat2>& dF_last) {
  const PointGeometrySet g0 = point_geometry(pb.mesh, pb.mesh.x0);
  std::vector<std::pair<double, double>> prof;
  for (int e = 0; e < pb.mesh.element_count(); ++e)
    for (int level = 0; level < 2; ++level) {
      double y = 0, dg = 0;
      for (int k = 0; k < 2; ++k) {
        const int p = 4 * e + 2 * level + k;
        y += 0.5 * g0.x[p].y();
        dg += 0.5 * (dF_last[p](0, 1) + dF_last[p](1, 0));
      }
      prof.emplace_back(y, dg);
    }
  return prof;
}

// The second-gradient element's profile: the increment of v_xy (the
// continuous microkinematic gradient, = ∂u_x/∂y in the mean of every
// element) at the corners, the two of one level averaged. Its Gauss-point
// ΔF is constant per element here (u_x quadratic, the midside slope mode
// balanced by τ alone), a staircase that would blur the edges by h.
std::vector<std::pair<double, double>> v_profile(const Problem& pb, const SgLayout& L,
                                                 const Eigen::VectorXd& dv) {
  std::vector<std::pair<double, double>> prof;
  for (int r = 0; r <= 2 * pb.mesh.ny; r += 2) {
    const int left = L.corner_of_node[mesh_node_index(pb.mesh, r, 0)];
    const int right = L.corner_of_node[mesh_node_index(pb.mesh, r, 2)];
    prof.emplace_back(pb.mesh.x0[mesh_node_index(pb.mesh, r, 0)].y(),
                      0.5 * (dv(4 * left + 1) + dv(4 * right + 1)));
  }
  return prof;
}

// Loading: one elastic step to 0.9 of the peak displacement U_p = γ_p·L,
// steps of 0.005·U_p until the top's traction T has fallen 1 % of τ_p below
// its maximum (the
// weak row peaks, the zone forms and the rest starts unloading: a larger
// step would take the whole layer past its peak at once, onto the
// homogeneous softening branch), then steps of 0.1·U_p until it has fallen
// 12 % (or kMaxSteps, a failure).
constexpr double kDropTarget = 0.12;
constexpr int kMaxSteps = 600;
double next_increment(double Up, double drop) {
  return (drop < 0.01 ? 0.005 : 0.1) * Up;
}

struct LayerResult {
  double width = 0;  // loading-zone width of the last step [m]
  double drop = 0;   // (max T − T)/τ_p at the end
  int steps = 0;
};

// One load step of the layer with the second-gradient driver, halved (up to
// 6 times) where Newton does not converge: with a bilinear law a point at
// the zone's edge can switch between loading and unloading from one iterate
// to the next, and a smaller step moves the edge less. Returns the failure
// of the smallest step, or "".
std::string layer_step(SecondGradientSolver& solver, double dU, int cuts_left = 6) {
  const SgStepReport rep = solver.step(layer_increment(solver.problem().base, dU));
  if (rep.converged) return "";
  if (cuts_left == 0) return rep.failure;
  const std::string first = layer_step(solver, 0.5 * dU, cuts_left - 1);
  return first.empty() ? layer_step(solver, 0.5 * dU, cuts_left - 1) : first;
}

LayerResult run_layer_second_gradient(int ny, const fem_test::ShearSofteningParams& mp, double D) {
  SecondGradientProblem sp;
  sp.base = layer_problem(ny);
  sp.modulus = D;
  fem_test::ShearSofteningToy mat(mp);
  SecondGradientSolver solver(sp, mat);
  const double Up = mp.tau_p / mp.G * kL;
  LayerResult r;
  double dU = 0.9 * Up, T_max = 0;
  Eigen::VectorXd v_before;
  for (r.steps = 1; r.steps <= kMaxSteps; ++r.steps) {
    v_before = solver.state().v;
    const std::string failure = layer_step(solver, dU);
    INFO("ny = " << ny << ", step " << r.steps << ": " << failure);
    REQUIRE(failure.empty());
    const double T = top_traction(sp.base, solver.state().fem.residual);
    T_max = std::max(T_max, T);
    r.drop = (T_max - T) / mp.tau_p;
    if (r.drop >= kDropTarget) break;
    dU = next_increment(Up, r.drop);
  }
  REQUIRE(r.drop >= kDropTarget);
  r.width = loading_zone_width(v_profile(sp.base, solver.layout(), solver.state().v - v_before));
  return r;
}

LayerResult run_layer_classical(int ny, const fem_test::ShearSofteningParams& mp) {
  const Problem pb = layer_problem(ny);
  fem_test::ShearSofteningToy mat(mp);
  FemState st = make_fem_state(pb, mat);
  const DofMap dofs = make_dof_map(pb);
  NewtonSettings ns;
  ns.tol_force = 1e-10;
  ns.tol_disp = 1e-10;
  ns.max_iterations = 40;
  ns.divergence_factor = 0;
  TangentSettings ts;
  ts.operator_ = TangentStrategy::Analytic;
  TangentState t = make_tangent_state(pb.mesh.gauss_count());
  const double Up = mp.tau_p / mp.G * kL;
  LayerResult r;
  double dU = 0.9 * Up, T_max = 0;
  for (r.steps = 1; r.steps <= kMaxSteps; ++r.steps) {
    StepSolution sol;
    const StepReport rep =
        newton_solve_step(pb, dofs, ns, ts, t, mat, st, layer_increment(pb, dU), sol);
    INFO("classical ny = " << ny << ", step " << r.steps << ": " << rep.failure);
    REQUIRE(rep.converged);
    commit_step(pb, mat, st, sol);
    const double T = top_traction(pb, st.residual);
    T_max = std::max(T_max, T);
    r.drop = (T_max - T) / mp.tau_p;
    if (r.drop >= kDropTarget) break;
    dU = next_increment(Up, r.drop);
  }
  REQUIRE(r.drop >= kDropTarget);
  r.width = loading_zone_width(gauss_profile(pb, st.dF_last));
  return r;
}

// The closed form (docs/second-gradient.md §4): w = 2 √(D/|H|) (π − arctan √(|H|/G)).
double closed_form_width(double D, double G, double H) {
  const double a = std::abs(H);
  return 2 * std::sqrt(D / a) * (M_PI - std::atan(std::sqrt(a / G)));
}

}  // namespace

TEST_CASE(
    "second gradient: a softening shear layer localises in the closed-form width, whatever the "
    "mesh",
    "[fem][second_gradient]") {
  fem_test::ShearSofteningParams mp;
  mp.G = 1e6;
  mp.lame = 1e6;
  mp.tau_p = 1e3;
  const double H = -0.01 * mp.G;   // softening slope of the τ–γ curve
  mp.H_p = mp.G * H / (mp.G - H);  // the plastic modulus that gives it
  mp.weak_factor = 0.99;
  const double D = 33.0;  // [N]: w ≈ 0.35 m, 35 % of the layer
  const double w = closed_form_width(D, mp.G, H);
  REQUIRE(fem_test::ShearSofteningToy(mp).softening_modulus() == Approx(H).epsilon(1e-12));

  std::vector<double> sg, cl;
  for (const int ny : {10, 20, 40}) {
    const LayerResult r = run_layer_second_gradient(ny, mp, D);
    const LayerResult c = run_layer_classical(ny, mp);
    sg.push_back(r.width);
    cl.push_back(c.width);
  }
  // `femxdem_unit_tests "[second_gradient]" -s` prints the widths.
  CAPTURE(w, sg[0], sg[1], sg[2], cl[0], cl[1], cl[2]);
  // With the second gradient the zone is the material's: its width tends
  // to the closed form as the mesh is refined (the error falls) and is
  // within 5 % of it on the fine mesh, where it spans ~14 elements.
  CHECK(std::abs(sg[2] - w) <= 0.05 * w);
  CHECK(std::abs(sg[1] - w) < std::abs(sg[0] - w));
  CHECK(std::abs(sg[2] - w) < std::abs(sg[1] - w));
  // In elements it grows with the refinement (×2 per halving, within 25 %).
  CHECK(sg[1] / sg[0] * 2 == Approx(2.0).epsilon(0.25));
  CHECK(sg[2] / sg[1] * 2 == Approx(2.0).epsilon(0.25));
  // Without it the zone is the element's: its width halves with the element.
  CHECK(cl[0] / cl[1] == Approx(2.0).epsilon(0.25));
  CHECK(cl[1] / cl[2] == Approx(2.0).epsilon(0.25));
  CHECK(cl[2] < 0.25 * w);

  // The width is set by D and H: twice the softening modulus, a narrower
  // zone, again within 5 % of its closed form on the 40-element mesh.
  fem_test::ShearSofteningParams mp2 = mp;
  const double H2 = 2 * H;
  mp2.H_p = mp2.G * H2 / (mp2.G - H2);
  const double w2 = closed_form_width(D, mp2.G, H2);
  const LayerResult r2 = run_layer_second_gradient(40, mp2, D);
  CAPTURE(w2, r2.width);
  CHECK(std::abs(r2.width - w2) <= 0.05 * w2);
  CHECK(w2 < 0.8 * w);
}

TEST_CASE("second gradient: the layer's solution is bit-identical for 1 and 2 threads",
          "[fem][second_gradient]") {
  // 2 × 40 elements: above the 64 elements from which the first-gradient
  // kernels run in parallel (assembly.cpp).
  const auto run = [](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    fem_test::ShearSofteningParams mp;
    mp.H_p = mp.G * (-0.01 * mp.G) / (1.01 * mp.G);
    mp.weak_factor = 0.99;
    SecondGradientProblem sp;
    sp.base = layer_problem(40, 2);
    sp.modulus = 33.0;
    fem_test::ShearSofteningToy mat(mp);
    SecondGradientSolver solver(sp, mat);
    const double Up = mp.tau_p / mp.G * kL;
    for (const double dU : {0.9 * Up, 0.095 * Up, 0.01 * Up, 0.01 * Up})
      REQUIRE(layer_step(solver, dU).empty());
    omp_set_num_threads(saved);
    return solver.committed_unknowns();
  };
  const Eigen::VectorXd one = run(1), two = run(2);
  REQUIRE(one.size() == two.size());
  CHECK(one.cwiseNotEqual(two).count() == 0);
}

TEST_CASE(
    "second gradient: an elastic layer with v = 0 at its base has the closed-form boundary layer",
    "[fem][second_gradient]") {
  // The shear layer of the softening test, linear elastic, with v_xy = 0
  // prescribed at the base (a double-stress "clamp"; the top is free: Σn = 0).
  // G γ − D γ'' = T with γ(0) = 0, γ'(L) = 0:
  //   γ(y) = (T/G) (1 − cosh((L − y)/ℓ) / cosh(L/ℓ)),   ℓ = √(D/G),
  //   U = ∫ γ dy = (T/G) (L − ℓ tanh(L/ℓ)),
  // a boundary layer of length ℓ and a layer stiffer than G/L by L/(L − ℓ tanh(L/ℓ)).
  const double E = 2.5e6, nu = 0.25, G = E / (2 * (1 + nu)), ell = 0.05, D = G * ell * ell;
  const double U = 1e-3;
  const double T_exact = G * U / (kL - ell * std::tanh(kL / ell));
  const auto gamma_exact = [&](double y) {
    return T_exact / G * (1 - std::cosh((kL - y) / ell) / std::cosh(kL / ell));
  };
  std::vector<double> err;
  for (const int ny : {20, 40, 80}) {
    SecondGradientProblem sp;
    sp.base = layer_problem(ny);
    sp.base.weak_points.clear();
    sp.modulus = D;
    const SgLayout L = make_sg_layout(sp.base.mesh);
    for (int n : sp.base.mesh.base)
      if (L.corner_of_node[n] >= 0) sp.fixed_v_dofs.push_back(L.v_dof(L.corner_of_node[n], 0, 1));
    std::sort(sp.fixed_v_dofs.begin(), sp.fixed_v_dofs.end());
    LinearElastic mat(LinearElasticParams{E, nu, 0.0, 1.0});
    SecondGradientSolver solver(sp, mat);
    const SgStepReport rep = solver.step(layer_increment(sp.base, U));
    CAPTURE(ny, rep.failure);
    REQUIRE(rep.converged);
    const auto prof = v_profile(sp.base, solver.layout(), solver.state().v);
    double e = 0;
    for (const auto& [y, g] : prof) e = std::max(e, std::abs(g - gamma_exact(y)));
    err.push_back(e / (T_exact / G));
    const double T = top_traction(sp.base, solver.state().fem.residual);
    CAPTURE(T, T_exact, err.back());
    CHECK(T == Approx(T_exact).epsilon(1e-5));
    CHECK(T > 1.04 * G * U / kL);  // the boundary layer stiffens the layer (by 5.3 % here)
  }
  CAPTURE(err[0], err[1], err[2]);
  // v at the corners converges to the closed form at second order (the
  // error falls ~4-fold per halving of h), within 0.5 % of γ∞ with 4
  // elements per ℓ.
  CHECK(err[1] < 0.3 * err[0]);
  CHECK(err[2] < 0.3 * err[1]);
  CHECK(err[2] < 0.005);
}

TEST_CASE("second gradient: the production Newton solves the [u | v | λ] system as the driver does",
          "[fem][second_gradient]") {
  // The softening layer on 20 elements, past its peak, once with the
  // verification driver and once with newton_solve_step and an SgCoupling
  // (the same equations, tangent and tests: divergence stop off, as the
  // driver has none).
  fem_test::ShearSofteningParams mp;
  const double H = -0.01 * mp.G;
  mp.H_p = mp.G * H / (mp.G - H);
  mp.weak_factor = 0.99;
  const double D = 33.0, Up = mp.tau_p / mp.G * kL;
  constexpr int ny = 20;
  std::vector<double> increments{0.9 * Up};
  for (int k = 0; k < 30; ++k) increments.push_back(0.005 * Up);
  for (int k = 0; k < 10; ++k) increments.push_back(0.1 * Up);

  SecondGradientProblem sp;
  sp.base = layer_problem(ny);
  sp.modulus = D;
  fem_test::ShearSofteningToy mat_driver(mp);
  SecondGradientSolver solver(sp, mat_driver);
  int iterations_driver = 0, iterations = 0;
  for (const double dU : increments) {
    const SgStepReport rep = solver.step(layer_increment(sp.base, dU));
    REQUIRE(rep.converged);
    iterations_driver += rep.iterations;
  }

  const Problem& pb = sp.base;
  const SgLayout L = make_sg_layout(pb.mesh);
  const Eigen::SparseMatrix<double> K = second_gradient_matrix(pb.mesh, L, D);
  fem_test::ShearSofteningToy mat(mp);
  FemState st = make_fem_state(pb, mat);
  const DofMap dofs = make_dof_map(pb);
  NewtonSettings ns;
  ns.tol_force = 1e-10;
  ns.tol_disp = 1e-10;
  ns.max_iterations = 25;
  ns.divergence_factor = 0;
  TangentSettings ts;
  ts.operator_ = TangentStrategy::Analytic;
  TangentState t = make_tangent_state(pb.mesh.gauss_count());
  Eigen::VectorXd v_lambda = Eigen::VectorXd::Zero(L.dof_count() - L.v_offset());
  const auto production_step = [&](double dU) {
    SgCoupling c;
    c.layout = &L;
    c.K = &K;
    c.committed.resize(L.dof_count());
    c.committed << st.u, v_lambda;
    StepSolution sol;
    const StepReport rep =
        newton_solve_step(pb, dofs, ns, ts, t, mat, st, layer_increment(pb, dU), sol, &c);
    REQUIRE(rep.converged);
    iterations += rep.iterations;
    commit_step(pb, mat, st, sol);
    v_lambda += sol.dsg;
  };
  for (const double dU : increments) production_step(dU);

  Eigen::VectorXd q(L.dof_count());
  q << st.u, v_lambda;
  const Eigen::VectorXd q_driver = solver.committed_unknowns();
  const double du = (q.head(L.v_offset()) - q_driver.head(L.v_offset())).cwiseAbs().maxCoeff();
  const double dv =
      (q.segment(L.v_offset(), 4 * L.corners) - q_driver.segment(L.v_offset(), 4 * L.corners))
          .cwiseAbs()
          .maxCoeff();
  const double dl = (q.tail(4 * L.elements) - q_driver.tail(4 * L.elements)).cwiseAbs().maxCoeff();
  const double u_scale = q_driver.head(L.v_offset()).cwiseAbs().maxCoeff();
  const double v_scale = q_driver.segment(L.v_offset(), 4 * L.corners).cwiseAbs().maxCoeff();
  const double l_scale = q_driver.tail(4 * L.elements).cwiseAbs().maxCoeff();
  CAPTURE(iterations, iterations_driver, du, u_scale, dv, v_scale, dl, l_scale);
  // The same path, iteration by iteration (a first linearisation without
  // the second gradient's committed u rows, say, would take more).
  CHECK(iterations == iterations_driver);
  CHECK(l_scale > 0);  // past the peak the second gradient carries stress
  CHECK(du <= 1e-8 * u_scale);
  CHECK(dv <= 1e-8 * v_scale);
  CHECK(dl <= 1e-6 * l_scale);
}

TEST_CASE("second gradient: the point fields of linear u and v are their closed forms",
          "[fem][second_gradient]") {
  // u = A·x and v = B + G·x (v_ij = B_ij + G_ijk x_k) are reproduced
  // exactly by the Q8 and bilinear interpolations on any mesh of
  // parallelograms: at every Gauss point |Σ| = D |G| and
  // |v − ∇u| = |B + G·x − A| at the point's own position.
  const Mesh mesh = make_structured_mesh(1.0, 2.0, 2, 3);
  const SgLayout L = make_sg_layout(mesh);
  Mat2 A, B;
  A << 0.01, 0.02, -0.005, -0.03;
  B << 0.012, 0.018, -0.004, -0.026;
  double G[2][2][2] = {{{0.003, -0.001}, {0.0, 0.002}}, {{-0.004, 0.0}, {0.001, 0.005}}};
  const double D = 250.0;
  Eigen::VectorXd u(mesh.dof_count()), sg = Eigen::VectorXd::Zero(L.dof_count() - L.v_offset());
  for (int n = 0; n < mesh.node_count(); ++n) u.segment<2>(2 * n) = A * mesh.x0[n];
  for (int c = 0; c < L.corners; ++c) {
    const Vec2 x = mesh.x0[L.node_of_corner[c]];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        sg(L.v_dof(c, i, j) - L.v_offset()) = B(i, j) + G[i][j][0] * x.x() + G[i][j][1] * x.y();
  }
  double G2 = 0;
  for (const auto& gi : G)
    for (const auto& gij : gi)
      for (double g : gij) G2 += g * g;
  const SgPointFields f = second_gradient_point_fields(mesh, L, D, u, sg);
  const PointGeometrySet geo = point_geometry(mesh, mesh.x0);
  REQUIRE(f.double_stress.size() == static_cast<std::size_t>(mesh.gauss_count()));
  for (int p = 0; p < mesh.gauss_count(); ++p) {
    CAPTURE(p);
    CHECK(f.double_stress[p] == Approx(D * std::sqrt(G2)).epsilon(1e-12));
    const Vec2 x = geo.x[p];
    double gap2 = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const double d = B(i, j) + G[i][j][0] * x.x() + G[i][j][1] * x.y() - A(i, j);
        gap2 += d * d;
      }
    CHECK(f.gradient_gap[p] == Approx(std::sqrt(gap2)).epsilon(1e-10));
  }
  CHECK_THROWS_AS(second_gradient_point_fields(mesh, L, D, u, sg.head(sg.size() - 1)),
                  SimulationError);
}
