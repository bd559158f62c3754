#pragma once
// A closed-form test material for shear localisation: small-strain isotropic
// elasticity (Lamé λ, shear modulus G) in which the in-plane shear stress
// τ = σ_xy follows a one-dimensional elastoplastic law with linear softening,
//   τ = G (γ − γ_pl),   |τ| ≤ τ_y = τ_p + H_p κ,   κ = accumulated |Δγ_pl|,
// γ = 2 ε_xy the engineering shear strain, H_p < 0 the plastic softening
// modulus, unloading elastic. On loading the tangent is
//   H = G H_p / (G + H_p)   (negative: the softening modulus of the closed
// form, docs/second-gradient.md), so the τ–γ curve is bilinear: slope G up
// to γ_p = τ_p / G, slope H after. Weak points have τ_p·weak_factor. The
// yield stress does not go below 0 (a test that drives it there throws).
// Strains are additive, ε = ε_n + sym(ΔF): the law is meant for the small
// strains of the verification problems (γ ~ 10⁻³).
#include <cmath>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/fem/material.hpp"

namespace fem_test {

struct ShearSofteningParams {
  double G = 1e6;            // shear modulus [Pa]
  double lame = 1e6;         // Lamé λ [Pa]
  double tau_p = 1e3;        // peak shear stress [Pa]
  double H_p = -1e4;         // plastic softening modulus [Pa], in (−G, 0)
  double weak_factor = 1.0;  // τ_p multiplier at weak points
};

class ShearSofteningToy final : public femxdem::fem::Material {
 public:
  explicit ShearSofteningToy(const ShearSofteningParams& p) : p_(p) {}
  std::string name() const override { return "shear_softening_toy"; }
  // The softening tangent H of the bilinear curve.
  double softening_modulus() const { return p_.G * p_.H_p / (p_.G + p_.H_p); }

  void allocate(const std::vector<femxdem::fem::PointInfo>& points) override {
    const std::size_t n = points.size();
    eps_.assign(n, femxdem::Mat2::Zero());
    gpl_.assign(n, 0.0);
    kappa_.assign(n, 0.0);
    tau_p_.resize(n);
    for (std::size_t q = 0; q < n; ++q)
      tau_p_[q] = p_.tau_p * (points[q].weak ? p_.weak_factor : 1.0);
  }
  void trial(std::span<const femxdem::fem::TrialRequest> req,
             std::span<femxdem::Mat2> sigma) override {
    for (std::size_t r = 0; r < req.size(); ++r) sigma[r] = evaluate(req[r].point, req[r].dF).sigma;
  }
  void commit(std::span<const femxdem::Mat2> dF) override {
    for (std::size_t q = 0; q < eps_.size(); ++q) {
      const Result r = evaluate(static_cast<int>(q), dF[q]);
      eps_[q] = r.eps;
      gpl_[q] = r.gpl;
      kappa_[q] = r.kappa;
    }
  }
  void committed_stress(std::span<femxdem::Mat2> sigma) const override {
    for (std::size_t q = 0; q < eps_.size(); ++q)
      sigma[q] = evaluate(static_cast<int>(q), femxdem::Mat2::Zero()).sigma;
  }
  bool has_analytic_tangent() const override { return true; }
  void analytic_tangent(std::span<const femxdem::fem::TrialRequest> req,
                        std::span<femxdem::fem::Tangent4> C) override {
    using femxdem::fem::pair_index;
    for (std::size_t r = 0; r < req.size(); ++r) {
      // A point that has yielded and sits on its yield stress is taken as
      // loading on: the tangent at the committed state then predicts the
      // zone that goes on softening, where the elastic one would send every
      // point of the layer past its peak at the next iterate.
      const Result res = evaluate(req[r].point, req[r].dF);
      const double Gt = res.loading || res.on_yield ? softening_modulus() : p_.G;
      femxdem::fem::Tangent4& c = C[r];
      c.setZero();
      c(pair_index(0, 0), pair_index(0, 0)) = c(pair_index(1, 1), pair_index(1, 1)) =
          p_.lame + 2 * p_.G;
      c(pair_index(0, 0), pair_index(1, 1)) = c(pair_index(1, 1), pair_index(0, 0)) = p_.lame;
      // τ depends on γ = ΔF_01 + ΔF_10.
      for (int a : {pair_index(0, 1), pair_index(1, 0)})
        for (int b : {pair_index(0, 1), pair_index(1, 0)}) c(a, b) = Gt;
    }
  }

 private:
  struct Result {
    femxdem::Mat2 sigma, eps;
    double gpl = 0, kappa = 0;
    bool loading = false;
    bool on_yield = false;  // yielded before and at the yield stress (no increment)
  };
  Result evaluate(int q, const femxdem::Mat2& dF) const {
    Result r;
    r.eps = eps_[q] + 0.5 * (dF + dF.transpose());
    r.gpl = gpl_[q];
    r.kappa = kappa_[q];
    const double gamma = 2 * r.eps(0, 1);
    const double tau_trial = p_.G * (gamma - r.gpl);
    const double tau_y = tau_p_[q] + p_.H_p * r.kappa;
    double tau = tau_trial;
    if (std::abs(tau_trial) > tau_y) {
      const double dk = (std::abs(tau_trial) - tau_y) / (p_.G + p_.H_p);
      if (tau_p_[q] + p_.H_p * (r.kappa + dk) < 0)
        throw femxdem::SimulationError("shear_softening_toy: the yield stress reached zero");
      const double s = tau_trial > 0 ? 1.0 : -1.0;
      r.kappa += dk;
      r.gpl += s * dk;
      tau = tau_trial - s * p_.G * dk;
      r.loading = true;
    } else if (r.kappa > 0 && std::abs(tau_trial) >= tau_y * (1 - 1e-12)) {
      r.on_yield = true;
    }
    const double tr = r.eps(0, 0) + r.eps(1, 1);
    r.sigma << p_.lame * tr + 2 * p_.G * r.eps(0, 0), tau, tau,
        p_.lame * tr + 2 * p_.G * r.eps(1, 1);
    return r;
  }

  ShearSofteningParams p_;
  std::vector<femxdem::Mat2> eps_;  // [points] committed small strain
  std::vector<double> gpl_, kappa_, tau_p_;
};

}  // namespace fem_test
