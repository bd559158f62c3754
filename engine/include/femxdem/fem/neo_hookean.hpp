#pragma once
// Compressible neo-Hookean hyperelasticity in plane strain (F33 = 1), the
// non-linear reference material with an exact tangent for Newton tests:
//
//   σ = (μ/J)(b − I) + (λ ln J / J) I,   b = F Fᵀ,  J = det F,
//
// with F = (I + ΔF)·F_n the total deformation gradient and F_n the committed
// one (I initially, so the initial stress is zero). μ, λ are the plane-strain
// Lamé constants from E and ν (as in linear_elastic.hpp), so the law reduces
// to the linear one for small strains. Weak points use μ, λ scaled by
// weak_factor. trial() throws SimulationError when J ≤ 0.
//
// Analytic tangent, with F_pq the total gradient and chain rule
// ∂F_pq/∂ΔF_kl = δ_pk F_n,lq:
//   ∂σ_ij/∂F_pq = −(μ/J)(b_ij − δ_ij) F⁻¹_qp + (μ/J)(δ_ip F_jq + F_iq δ_jp)
//                 + λ (1 − ln J)/J · δ_ij F⁻¹_qp.
// The elastic operator is this tangent at ΔF = 0 (from the committed state).
// Output scalar: "J", det of the committed total deformation gradient.
#include <vector>

#include "femxdem/fem/material.hpp"

namespace femxdem::fem {

struct NeoHookeanParams {
  double E = 1.0;            // small-strain Young's modulus [Pa], > 0
  double nu = 0.25;          // small-strain Poisson's ratio, in (−1, 0.5)
  double weak_factor = 1.0;  // μ, λ multiplier in the weak element, in (0, 1]
};

void validate(const NeoHookeanParams& p);

// Cauchy stress and ∂σ/∂F at a total gradient F for Lamé constants mu, lambda.
Mat2 neo_hookean_stress(const Mat2& F, double mu, double lambda);
Tangent4 neo_hookean_dsigma_dF(const Mat2& F, double mu, double lambda);

class NeoHookean final : public Material {
 public:
  explicit NeoHookean(const NeoHookeanParams& p);

  std::string name() const override { return "neo_hookean"; }
  void allocate(const std::vector<PointInfo>& points) override;
  void trial(std::span<const TrialRequest> requests, std::span<Mat2> sigma) override;
  void commit(std::span<const Mat2> dF) override;
  void committed_stress(std::span<Mat2> sigma) const override;
  bool has_analytic_tangent() const override { return true; }
  void analytic_tangent(std::span<const TrialRequest> requests, std::span<Tangent4> C) override;
  bool has_elastic_operator() const override { return true; }
  void elastic_operator(std::span<Tangent4> C) const override;
  void save(CheckpointWriter& w) const override;  // the committed state, bit-exact
  void load(CheckpointReader& r) override;
  std::vector<std::string> scalar_names() const override { return {"J"}; }
  void committed_scalars(int point, std::span<double> out) const override;

 private:
  Mat2 total_gradient(int point, const Mat2& dF) const;
  Tangent4 tangent_at(int point, const Mat2& dF) const;

  NeoHookeanParams params_;
  double mu_ = 0, lambda_ = 0;   // nominal Lamé constants [Pa]
  std::vector<Mat2> F_;          // [points] committed total deformation gradient
  std::vector<double> scale_;    // [points] 1, or weak_factor in the weak element
};

}  // namespace femxdem::fem
