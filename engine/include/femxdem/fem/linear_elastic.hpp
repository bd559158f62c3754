#pragma once
// Isotropic linear elasticity in plane strain, written as a hypoelastic law
// in the step increment (a reference material for tests and for checking the
// solver, not a model of the granular material):
//
//   σ = σ_n + λ·tr(ε)·I + 2μ·ε,   ε = ½(ΔF + ΔFᵀ),
//   λ = Eν / ((1 + ν)(1 − 2ν)),    μ = E / (2(1 + ν)),
//
// with σ_n the committed Cauchy stress and ΔF = ∂Δu/∂x_n. σ_n is not rotated
// with the step (no objective rate), so the law is exact only for steps with
// small rotations; in the small-strain limit it is Hooke's law. The initial
// stress is −p0·I (p0 = initial_pressure, compression positive), the state a
// prepared VE starts in. Weak points (imperfection) use E·weak_factor.
//
// Tangent ∂σ/∂ΔF = λ δ_ij δ_kl + μ(δ_ik δ_jl + δ_il δ_jk), constant: it is
// both the analytic tangent and the elastic operator.
#include <vector>

#include "femxdem/fem/material.hpp"

namespace femxdem::fem {

struct LinearElasticParams {
  double E = 1.0;                 // Young's modulus [Pa], > 0
  double nu = 0.25;               // Poisson's ratio, in (−1, 0.5)
  double initial_pressure = 0.0;  // p0 [Pa]: initial σ = −p0·I, any finite value
  double weak_factor = 1.0;       // E multiplier in the weak element, in (0, 1]
};

// Throws InputError naming the parameter and its range.
void validate(const LinearElasticParams& p);

// The constant tangent for given E, ν (plane strain).
Tangent4 linear_elastic_tangent(double E, double nu);

class LinearElastic final : public Material {
 public:
  explicit LinearElastic(const LinearElasticParams& p);

  std::string name() const override { return "linear_elastic"; }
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

 private:
  Mat2 stress_after(int point, const Mat2& dF) const;

  LinearElasticParams params_;
  std::vector<Mat2> sigma_;     // [points] committed Cauchy stress [Pa]
  std::vector<Tangent4> D_;     // [points] tangent (weak points differ)
};

}  // namespace femxdem::fem
