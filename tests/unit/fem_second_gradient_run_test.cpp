// The second gradient in the biaxial run (macro.regularisation
// "second_gradient", docs/second-gradient.md): the run-level patch test, the
// committed reactions with the second gradient's share, and checkpoint/resume
// with v and λ.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fem_test_helpers.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/linear_elastic.hpp"
#include "femxdem/run/checkpoint.hpp"

using namespace femxdem;
using namespace femxdem::fem;
namespace fs = std::filesystem;

namespace {

// √(D/E) = 0.2 m against elements of 0.33–0.5 m: the second gradient is
// far from negligible wherever ∇u varies.
constexpr double kE = 100.0, kD = 4.0;

BiaxialConfig regularised(BiaxialConfig c) {
  c.regularisation = Regularisation::SecondGradient;
  c.second_gradient.modulus = kD;
  return c;
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

double max_abs(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

// FNORM/RNORM of the committed residual: free rows against fixed rows.
double committed_force_ratio(const BiaxialRun& run) {
  double f = 0, r = 0;
  for (int d = 0; d < run.problem.mesh.dof_count(); ++d) {
    const double x = run.fem.residual(d);
    (run.dofs.free_index[d] >= 0 ? f : r) += x * x;
  }
  return std::sqrt(f) / std::sqrt(r);
}

}  // namespace

TEST_CASE("second gradient in the run: a homogeneous biaxial test is the classical one",
          "[second_gradient][second_gradient_run]") {
  // Smooth platens, uniform lateral pressure, linear elastic: ∇u is uniform,
  // so v = ∇u, ∇v = 0, the double stress and λ vanish and the regularised run
  // must reproduce the classical one (the patch test of §5 at the run level).
  const BiaxialConfig c = fem_test::tight_config(3, 6, 0.03, 0.01);
  LinearElastic a(LinearElasticParams{kE, 0.3, 1.0, 1.0});
  LinearElastic b(LinearElasticParams{kE, 0.3, 1.0, 1.0});
  BiaxialRun fg = biaxial_start(c, a);
  BiaxialRun sg = biaxial_start(regularised(c), b);
  REQUIRE(fg.fem.sg.size() == 0);
  REQUIRE(sg.problem.second_gradient);
  REQUIRE(sg.fem.sg.size() == sg.problem.second_gradient->layout.dof_count() -
                                  sg.problem.second_gradient->layout.v_offset());
  CHECK(fem_test::run_to_end(fg, a).empty());
  CHECK(fem_test::run_to_end(sg, b).empty());
  REQUIRE(fg.history.size() == sg.history.size());
  for (std::size_t k = 1; k < fg.history.size(); ++k) {
    CHECK(sg.history[k].converged);
    CHECK(sg.history[k].axial_force == Approx(fg.history[k].axial_force).epsilon(1e-8));
    CHECK(sg.history[k].eps_v == Approx(fg.history[k].eps_v).epsilon(1e-8));
  }
  CHECK(max_abs(sg.fem.u - fg.fem.u) <= 1e-9 * max_abs(fg.fem.u));
  // v is the uniform displacement gradient, λ is zero (to the tolerances).
  const SgLayout& l = sg.problem.second_gradient->layout;
  const Eigen::VectorXd v = sg.fem.sg.head(4 * l.corners);
  const Eigen::VectorXd lambda = sg.fem.sg.tail(4 * l.elements);
  const Mesh& m = sg.problem.mesh;
  // ∂u_y/∂y from the top displacement: the axial strain, compression negative.
  const double duy_dy = sg.fem.u(2 * m.top.front() + 1) / m.height;
  for (int corner = 0; corner < l.corners; ++corner)
    CHECK(v(4 * corner + 3) == Approx(duy_dy).epsilon(1e-8));
  CHECK(max_abs(lambda) <= 1e-8 * c.sigma3);
}

namespace {

// The values of a VTU DataArray named `name` (ascii), empty if absent.
std::vector<double> vtu_array(const std::filesystem::path& file, const std::string& name) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t at = s.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t begin = s.find('>', at) + 1, end = s.find("</DataArray>", begin);
  std::istringstream values(s.substr(begin, end - begin));
  std::vector<double> out;
  for (double x; values >> x;) out.push_back(x);
  return out;
}

}  // namespace

TEST_CASE("second gradient in the run: the VTK files hold v at the nodes and λ per element",
          "[second_gradient][second_gradient_run]") {
  // The homogeneous patch test again, written: v = ∇u at every node (the
  // midside nodes included), from the displacements of the sides, not from
  // the solver's v; λ = 0 per element. A classical run writes neither.
  const fs::path dir = fs::temp_directory_path() / ("femxdem_sg_vtk_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const BiaxialConfig c = fem_test::tight_config(2, 4, 0.02, 0.01);
  LinearElastic mat(LinearElasticParams{kE, 0.3, 1.0, 1.0});
  BiaxialRun run = biaxial_start(regularised(c), mat);
  biaxial_run(run, mat, (dir / "sg").string());
  const Mesh& m = run.problem.mesh;
  const double dux_dx = (run.fem.u(2 * m.right.front()) - run.fem.u(2 * m.left.front())) / m.width;
  const double duy_dy = run.fem.u(2 * m.top.front() + 1) / m.height;
  const std::vector<double> v =
      vtu_array(dir / "sg" / "vtk" / "mesh_000002.vtu", "microgradient_v");
  REQUIRE(v.size() == 4u * m.node_count());
  for (int n = 0; n < m.node_count(); ++n) {
    CAPTURE(n);
    CHECK(v[4 * n] == Approx(dux_dx).epsilon(1e-7));
    CHECK(std::abs(v[4 * n + 1]) < 1e-9);
    CHECK(std::abs(v[4 * n + 2]) < 1e-9);
    CHECK(v[4 * n + 3] == Approx(duy_dy).epsilon(1e-7));
  }
  const std::vector<double> lambda =
      vtu_array(dir / "sg" / "vtk" / "mesh_000002.vtu", "multiplier_lambda");
  REQUIRE(lambda.size() == 4u * m.element_count());
  for (double x : lambda) CHECK(std::abs(x) <= 1e-8 * c.sigma3);
  LinearElastic classical(LinearElasticParams{kE, 0.3, 1.0, 1.0});
  BiaxialRun fg = biaxial_start(c, classical);
  biaxial_run(fg, classical, (dir / "fg").string());
  CHECK(vtu_array(dir / "fg" / "vtk" / "mesh_000002.vtu", "microgradient_v").empty());
  CHECK(vtu_array(dir / "fg" / "vtk" / "mesh_000002.vtu", "multiplier_lambda").empty());
  fs::remove_all(dir);
}

TEST_CASE("second gradient in the run: the committed reactions include its share",
          "[second_gradient][second_gradient_run]") {
  // A rough platen makes ∇u vary, so λ ≠ 0 and the second gradient's u rows
  // carry force: the committed residual must balance on the free DOFs with
  // them (it would not with the first-gradient part alone).
  BiaxialConfig c = regularised(fem_test::tight_config(3, 6, 0.02, 0.01));
  c.top_platen = TopPlaten::Rough;
  LinearElastic mat(LinearElasticParams{kE, 0.3, 1.0, 1.0});
  BiaxialRun run = biaxial_start(c, mat);
  CHECK(fem_test::run_to_end(run, mat).empty());
  const SgLayout& l = run.problem.second_gradient->layout;
  REQUIRE(max_abs(run.fem.sg.tail(4 * l.elements)) > 1e-3 * c.sigma3);
  CHECK(committed_force_ratio(run) <= c.newton.tol_force);
}

TEST_CASE("second gradient in the run: checkpoint and resume are bit-identical",
          "[second_gradient][second_gradient_run][checkpoint]") {
  BiaxialConfig c = regularised(fem_test::tight_config(2, 4, 0.04, 0.01));
  c.top_platen = TopPlaten::Rough;
  c.weak_element = 3;
  LinearElastic a(LinearElasticParams{kE, 0.3, 1.0, 0.5});
  BiaxialRun ra = biaxial_start(c, a);
  biaxial_advance(ra, a);
  biaxial_advance(ra, a);
  REQUIRE(max_abs(ra.fem.sg) > 0);
  const std::string payload = checkpoint_payload("sg", ra, a);
  LinearElastic b(LinearElasticParams{kE, 0.3, 1.0, 0.5});
  BiaxialRun rb = biaxial_start(c, b);
  restore_checkpoint(CheckpointFile{"memory", 0, payload, "sg", 0}, rb, b);
  CHECK(same_bits(rb.fem.sg, ra.fem.sg));
  CHECK(checkpoint_payload("sg", rb, b) == payload);
  while (!biaxial_finished(ra)) biaxial_advance(ra, a);
  while (!biaxial_finished(rb)) biaxial_advance(rb, b);
  REQUIRE(ra.history.size() == rb.history.size());
  for (std::size_t k = 0; k < ra.history.size(); ++k) {
    CHECK(std::memcmp(&ra.history[k].axial_force, &rb.history[k].axial_force, sizeof(double)) == 0);
    CHECK(ra.history[k].newton_iterations == rb.history[k].newton_iterations);
  }
  CHECK(same_bits(ra.fem.u, rb.fem.u));
  CHECK(same_bits(ra.fem.sg, rb.fem.sg));
  CHECK(same_bits(ra.fem.residual, rb.fem.residual));

  // A classical run's checkpoint does not load into a regularised one.
  BiaxialConfig classical = c;
  classical.regularisation = Regularisation::None;
  LinearElastic d(LinearElasticParams{kE, 0.3, 1.0, 0.5});
  BiaxialRun rd = biaxial_start(classical, d);
  biaxial_advance(rd, d);
  LinearElastic e(LinearElasticParams{kE, 0.3, 1.0, 0.5});
  BiaxialRun re = biaxial_start(c, e);
  CHECK_THROWS_WITH(
      restore_checkpoint(CheckpointFile{"memory", 0, checkpoint_payload("sg", rd, d), "sg", 0}, re,
                         e),
      Catch::Contains("second-gradient"));
}

TEST_CASE("second gradient in the run: bad settings are refused naming the key",
          "[second_gradient][second_gradient_run]") {
  BiaxialConfig c = regularised(fem_test::tight_config(2, 4, 0.02, 0.01));
  c.second_gradient.modulus = 0;
  CHECK_THROWS_WITH(validate(c), Catch::Contains("second_gradient.modulus"));
  c.second_gradient.modulus = kD;
  // The presets' refresh_on_stall and accept_unconverged are supported.
  c.newton.refresh_on_stall = 5;
  c.newton.accept_unconverged = true;
  CHECK_NOTHROW(validate(c));
}

namespace {

// The v and λ rows of the whole model's residual K_sg·q at the committed
// state (the first-gradient stress has none): linear in q, so a Newton
// correction solved with the exact K_sg zeroes them whatever the σ operator.
double constraint_rows(const BiaxialRun& run) {
  const SecondGradientPart& part = *run.problem.second_gradient;
  Eigen::VectorXd q(part.layout.dof_count());
  q << run.fem.u, run.fem.sg;
  const Eigen::VectorXd r = part.K * q;
  return max_abs(r.tail(r.size() - run.problem.mesh.dof_count()));
}

}  // namespace

TEST_CASE("second gradient in the run: accept_unconverged commits the [u | v | λ] it reports",
          "[second_gradient][second_gradient_run]") {
  // An operator 0.4 times the true stiffness overshoots: the out-of-balance
  // force oscillates and grows, the attempt stops as diverging and hands back
  // its best iterate, not its last (fem_newton_test.cpp, first gradient).
  // Accepted, that iterate's whole [u | v | λ] is what must be committed: the
  // committed residual, rebuilt from the committed state with the second
  // gradient's u rows (commit_step), has exactly the FNORM/RNORM the step
  // reports, and the constraint rows stay at round-off. Committing the last
  // iterate's [Δv | Δλ], or none, breaks the first; a second step from that
  // state must start where the first ended.
  BiaxialConfig c = regularised(fem_test::tight_config(3, 6, 0.02, 0.01));
  c.sigma3 = 5.0;
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::Elastic;
  c.newton.tol_force = c.newton.tol_disp = 1e-12;
  c.newton.max_iterations = 50;
  c.newton.divergence_factor = 2;
  c.newton.accept_unconverged = true;
  c.newton.accept_limit = 0;  // the diverged norms are far out: only the hand-back is under test
  fem_test::StiffOperatorNeoHookean mat(0.4);
  BiaxialRun run = biaxial_start(c, mat);
  std::vector<StepReport> attempts;
  run.on_attempt = [&](const StepReport& rep, double, AttemptOutcome) { attempts.push_back(rep); };
  for (int s = 1; s <= 2; ++s) {
    biaxial_advance(run, mat);
    REQUIRE(attempts.size() == static_cast<std::size_t>(s));
    const StepReport& rep = attempts.back();
    CAPTURE(s, rep.failure);
    REQUIRE(rep.failure_kind == FailureKind::Diverging);
    CHECK_FALSE(run.history.back().converged);
    double best = 1e300;
    for (const IterationNorms& it : rep.history) best = std::min(best, it.force_ratio);
    CHECK(rep.force_ratio == best);
    CHECK(rep.history.back().force_ratio > 2 * best);  // the last iterate is not the best
    CHECK(committed_force_ratio(run) == Approx(best).epsilon(1e-6));
    CHECK(constraint_rows(run) < 1e-10 * max_abs(run.fem.residual));
  }
  CHECK(biaxial_finished(run));
  CHECK(max_abs(run.fem.sg) > 0);
  CHECK(constraint_rows(run) < 1e-10 * max_abs(run.fem.residual));
}

TEST_CASE("second gradient in the run: a cut load step ends where the uncut one does",
          "[second_gradient][second_gradient_run]") {
  // Neo-Hookean and the (linear) second gradient have no history: the
  // equilibrium at the end of a load step does not depend on how the step was
  // cut. Too few iterations for the whole step force cuts, whose sub-steps
  // must each start from the [u | v | λ] the previous one committed.
  BiaxialConfig c = regularised(fem_test::tight_config(3, 6, 0.15, 0.15));
  c.top_platen = TopPlaten::Rough;
  c.tangent.operator_ = TangentStrategy::Analytic;
  NeoHookean a(NeoHookeanParams{100.0, 0.3, 1.0});
  NeoHookean b(NeoHookeanParams{100.0, 0.3, 1.0});
  BiaxialRun whole = biaxial_start(c, a);
  CHECK(fem_test::run_to_end(whole, a).empty());
  REQUIRE(whole.history.size() == 2);
  // Three iterations to these tolerances are too few for the whole step: it must be
  // cut, and the sub-steps converge quadratically from where the last ended.
  BiaxialConfig cut = c;
  cut.newton.tol_force = 1e-8;
  cut.newton.tol_disp = 1e-5;
  cut.newton.max_iterations = 3;
  cut.newton.max_cuts = 6;
  BiaxialRun parts = biaxial_start(cut, b);
  const std::string failure = fem_test::run_to_end(parts, b);
  INFO("whole step: " << whole.history[1].newton_iterations << " iterations; " << failure);
  CHECK(failure.empty());
  REQUIRE(parts.history.size() > 2);
  CHECK(parts.history[1].cuts > 0);
  CHECK(max_abs(parts.fem.u - whole.fem.u) <= 1e-7 * max_abs(whole.fem.u));
  CHECK(max_abs(parts.fem.sg - whole.fem.sg) <= 1e-7 * max_abs(whole.fem.sg));
  CHECK(parts.history.back().axial_force == Approx(whole.history.back().axial_force).epsilon(1e-7));
}
