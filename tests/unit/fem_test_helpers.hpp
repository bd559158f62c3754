#pragma once
// Shared inputs for the [fem] tests: a biaxial configuration for the
// closed-form materials, and a toy softening material to exercise the AEO.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/fem/linear_elastic.hpp"
#include "femxdem/fem/neo_hookean.hpp"

namespace fem_test {

using femxdem::Mat2;
using femxdem::Vec2;
namespace fem = femxdem::fem;

// Tight tolerances: the closed-form materials converge to round-off.
inline fem::BiaxialConfig tight_config(int nx, int ny, double target, double step) {
  fem::BiaxialConfig c;
  c.width = 1.0;
  c.height = 2.0;
  c.nx = nx;
  c.ny = ny;
  c.sigma3 = 1.0;
  c.axial_strain_target = target;
  c.load_step = step;
  c.newton.tol_force = 1e-10;
  c.newton.tol_disp = 1e-10;
  c.newton.max_iterations = 25;
  c.newton.max_cuts = 0;
  return c;
}

// The fixed DOFs' increment of one load step of c: the top moves down by
// load_step·height, the base and the anchor stay (order of fixed_dofs).
inline Eigen::VectorXd first_step_increment(const fem::BiaxialRun& run,
                                            const fem::BiaxialConfig& c) {
  Eigen::VectorXd du(run.problem.fixed_dofs.size());
  for (std::size_t k = 0; k < run.problem.fixed_dofs.size(); ++k) {
    const int d = run.problem.fixed_dofs[k];
    du(k) =
        (d % 2 == 1 && run.problem.mesh.x0[d / 2].y() == c.height) ? -c.load_step * c.height : 0.0;
  }
  return du;
}

// Advances the run to its end; the message of the SimulationError that
// stopped it, or "" if it finished. Clears run.on_attempt afterwards (the
// callbacks of the tests capture locals).
inline std::string run_to_end(fem::BiaxialRun& run, fem::Material& mat) {
  std::string failure;
  try {
    while (!fem::biaxial_finished(run)) fem::biaxial_advance(run, mat);
  } catch (const femxdem::SimulationError& e) {
    failure = e.what();
  }
  run.on_attempt = {};
  return failure;
}

// A neo-Hookean material whose elastic operator is `stiffer` times its true
// initial stiffness: the situation of an AEO frozen in the hardening regime
// and used on a material that has since softened.
class StiffOperatorNeoHookean final : public fem::Material {
 public:
  explicit StiffOperatorNeoHookean(double stiffer)
      : law_(fem::NeoHookeanParams{100.0, 0.3, 1.0}), k_(stiffer) {}
  std::string name() const override { return "stiff-operator neo-Hookean"; }
  void allocate(const std::vector<fem::PointInfo>& points) override { law_.allocate(points); }
  void trial(std::span<const fem::TrialRequest> r, std::span<Mat2> s) override { law_.trial(r, s); }
  void commit(std::span<const Mat2> dF) override { law_.commit(dF); }
  void committed_stress(std::span<Mat2> s) const override { law_.committed_stress(s); }
  bool has_elastic_operator() const override { return true; }
  void elastic_operator(std::span<fem::Tangent4> C) const override {
    law_.elastic_operator(C);
    for (fem::Tangent4& c : C) c *= k_;
  }

 private:
  fem::NeoHookean law_;
  double k_;
};

// Linear elastic in total small strain ε = sym(F − I) (F the total gradient,
// kept per point), with an axial law on top: σ = −p0·I + D:ε + t(e)·(e_y ⊗ e_y),
// e = −ε_yy the compressive axial strain, t given by the derived toy. With
// the lateral stress fixed (σ_xx = −p0 = −σ3) the axial compressive stress is
// p0 + E'·e − t(e), E' = E/(1 − ν²): the closed form of a homogeneous biaxial test.
class AxialLawToy : public fem::Material {
 public:
  AxialLawToy(double E, double nu, double p0)
      : D_(fem::linear_elastic_tangent(E, nu)), Ep_(E / (1 - nu * nu)), p0_(p0) {}
  void allocate(const std::vector<fem::PointInfo>& points) override {
    F_.assign(points.size(), Mat2::Identity());
  }
  void trial(std::span<const fem::TrialRequest> req, std::span<Mat2> sigma) override {
    for (std::size_t r = 0; r < req.size(); ++r)
      sigma[r] = stress((Mat2::Identity() + req[r].dF) * F_[req[r].point]);
  }
  void commit(std::span<const Mat2> dF) override {
    for (std::size_t p = 0; p < F_.size(); ++p) F_[p] = (Mat2::Identity() + dF[p]) * F_[p];
  }
  void committed_stress(std::span<Mat2> sigma) const override {
    for (std::size_t p = 0; p < F_.size(); ++p) sigma[p] = stress(F_[p]);
  }
  const fem::Tangent4& elastic() const { return D_; }

 protected:
  virtual double axial_term(double e) const = 0;  // t(e)
  fem::Tangent4 D_;
  double Ep_, p0_;

 private:
  Mat2 stress(const Mat2& F) const {
    const Mat2 H = F - Mat2::Identity();
    const Mat2 eps = 0.5 * (H + H.transpose());
    const Eigen::Vector4d e(eps(0, 0), eps(0, 1), eps(1, 0), eps(1, 1));
    const Eigen::Vector4d s = D_ * e;
    Mat2 sig;
    sig << s(0) - p0_, s(1), s(2), s(3) - p0_;
    sig(1, 1) += axial_term(-eps(1, 1));
    return sig;
  }
  std::vector<Mat2> F_;
};

// The axial stress softening past e_p: t(e) = (E' + k)(e − e_p) for e > e_p,
// else 0, so the axial compressive stress falls with slope k after e_p.
class SofteningToy final : public AxialLawToy {
 public:
  SofteningToy(double E, double nu, double p0, double e_p, double k)
      : AxialLawToy(E, nu, p0), ep_(e_p), k_(k) {}
  std::string name() const override { return "softening_toy"; }

 private:
  double axial_term(double e) const override { return e > ep_ ? (Ep_ + k_) * (e - ep_) : 0.0; }
  double ep_, k_;
};

// 3 × 3 elements on the unit square with the 4 interior corner nodes moved
// (straight edges, midside nodes at the middle): the patch tests' mesh.
inline fem::Mesh distorted_patch() {
  using femxdem::Vec2;
  fem::Mesh m = fem::make_structured_mesh(1.0, 1.0, 3, 3);
  const Vec2 shift[4] = {Vec2(0.07, -0.05), Vec2(-0.06, 0.04), Vec2(0.05, 0.08),
                         Vec2(-0.04, -0.07)};
  int k = 0;
  for (int r : {2, 4})
    for (int i : {2, 4}) m.x0[fem::mesh_node_index(m, r, i)] += shift[k++];
  const int edges[4][3] = {{0, 4, 1}, {1, 5, 2}, {2, 6, 3}, {3, 7, 0}};
  for (const fem::Element& el : m.elements)
    for (const auto& e : edges) m.x0[el[e[1]]] = 0.5 * (m.x0[el[e[0]]] + m.x0[el[e[2]]]);
  return m;
}

// The distorted patch with both DOFs of every boundary node fixed (in node
// order): the first- and second-gradient patch tests' problem.
inline fem::Problem boundary_fixed_patch() {
  fem::Problem pb;
  pb.mesh = distorted_patch();
  std::vector<int> boundary;
  for (const auto* set : {&pb.mesh.base, &pb.mesh.top, &pb.mesh.left, &pb.mesh.right})
    boundary.insert(boundary.end(), set->begin(), set->end());
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  for (int n : boundary) {
    pb.fixed_dofs.push_back(2 * n);
    pb.fixed_dofs.push_back(2 * n + 1);
  }
  return pb;
}

}  // namespace fem_test
