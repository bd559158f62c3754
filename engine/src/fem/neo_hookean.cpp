#include "femxdem/fem/neo_hookean.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <string>

#include "femxdem/error.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem::fem {

void validate(const NeoHookeanParams& p) {
  if (!(p.E > 0) || !std::isfinite(p.E))
    throw InputError("neo_hookean E must be finite and > 0, got " + std::to_string(p.E));
  if (!(p.nu > -1.0 && p.nu < 0.5))
    throw InputError("neo_hookean nu must be in (-1, 0.5), got " + std::to_string(p.nu));
  if (!(p.weak_factor > 0 && p.weak_factor <= 1))
    throw InputError("neo_hookean weak_factor must be in (0, 1], got " +
                     std::to_string(p.weak_factor));
}

namespace {

double checked_det(const Mat2& F) {
  const double J = F.determinant();
  if (!(J > 0)) {
    std::ostringstream msg;
    msg << "neo_hookean: det F = " << J << " <= 0 (the element is inverted)";
    throw SimulationError(msg.str());
  }
  return J;
}

}  // namespace

Mat2 neo_hookean_stress(const Mat2& F, double mu, double lambda) {
  const double J = checked_det(F);
  const Mat2 b = F * F.transpose();
  return (mu / J) * (b - Mat2::Identity()) + (lambda * std::log(J) / J) * Mat2::Identity();
}

Tangent4 neo_hookean_dsigma_dF(const Mat2& F, double mu, double lambda) {
  const double J = checked_det(F);
  const Mat2 b = F * F.transpose();
  const Mat2 Fi = F.inverse();
  const double c = lambda * (1 - std::log(J)) / J;
  Tangent4 T;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q)
          T(pair_index(i, j), pair_index(p, q)) =
              -(mu / J) * (b(i, j) - (i == j)) * Fi(q, p) +
              (mu / J) * ((i == p) * F(j, q) + F(i, q) * (j == p)) + c * (i == j) * Fi(q, p);
  return T;
}

NeoHookean::NeoHookean(const NeoHookeanParams& p) : params_(p) {
  validate(p);
  lambda_ = p.E * p.nu / ((1 + p.nu) * (1 - 2 * p.nu));
  mu_ = p.E / (2 * (1 + p.nu));
}

void NeoHookean::allocate(const std::vector<PointInfo>& points) {
  F_.assign(points.size(), Mat2::Identity());
  scale_.resize(points.size());
  for (std::size_t p = 0; p < points.size(); ++p)
    scale_[p] = points[p].weak ? params_.weak_factor : 1.0;
}

Mat2 NeoHookean::total_gradient(int point, const Mat2& dF) const {
  return (Mat2::Identity() + dF) * F_[point];
}

void NeoHookean::trial(std::span<const TrialRequest> requests, std::span<Mat2> sigma) {
  const long n = static_cast<long>(requests.size());
  // Exceptions must not leave an OpenMP region: record and rethrow after.
  std::vector<std::string> errors(requests.size());
#pragma omp parallel for schedule( \
    static) if (n >= 64)  // tiny batches: threads cost more than they save
  for (long r = 0; r < n; ++r) {
    const int p = requests[r].point;
    try {
      sigma[r] = neo_hookean_stress(total_gradient(p, requests[r].dF), scale_[p] * mu_,
                                    scale_[p] * lambda_);
    } catch (const SimulationError& e) {
      errors[r] = e.what();
    }
  }
  for (std::size_t r = 0; r < errors.size(); ++r)
    if (!errors[r].empty())
      throw SimulationError(errors[r] + " at Gauss point " + std::to_string(requests[r].point));
}

Tangent4 NeoHookean::tangent_at(int point, const Mat2& dF) const {
  const Tangent4 T = neo_hookean_dsigma_dF(total_gradient(point, dF), scale_[point] * mu_,
                                           scale_[point] * lambda_);
  // C_ijkl = Σ_q ∂σ_ij/∂F_kq · F_n,lq
  const Mat2& Fn = F_[point];
  Tangent4 C = Tangent4::Zero();
  for (int ij = 0; ij < 4; ++ij)
    for (int k = 0; k < 2; ++k)
      for (int l = 0; l < 2; ++l)
        for (int q = 0; q < 2; ++q) C(ij, pair_index(k, l)) += T(ij, pair_index(k, q)) * Fn(l, q);
  return C;
}

void NeoHookean::analytic_tangent(std::span<const TrialRequest> requests, std::span<Tangent4> C) {
  for (std::size_t r = 0; r < requests.size(); ++r)
    C[r] = tangent_at(requests[r].point, requests[r].dF);
}

void NeoHookean::elastic_operator(std::span<Tangent4> C) const {
  for (std::size_t p = 0; p < F_.size(); ++p) C[p] = tangent_at(static_cast<int>(p), Mat2::Zero());
}

void NeoHookean::commit(std::span<const Mat2> dF) {
  for (std::size_t p = 0; p < F_.size(); ++p) F_[p] = total_gradient(static_cast<int>(p), dF[p]);
}

void NeoHookean::committed_stress(std::span<Mat2> sigma) const {
  for (std::size_t p = 0; p < F_.size(); ++p)
    sigma[p] = neo_hookean_stress(F_[p], scale_[p] * mu_, scale_[p] * lambda_);
}

void NeoHookean::committed_scalars(int point, std::span<double> out) const {
  out[0] = F_[point].determinant();
}

void NeoHookean::save(CheckpointWriter& w) const {
  w.section("NEOH");
  w.matrices(F_);
}

void NeoHookean::load(CheckpointReader& r) {
  r.section("NEOH");
  std::vector<Mat2> v;
  r.matrices(v);
  if (v.size() != F_.size())
    r.fail("holds " + std::to_string(v.size()) + " Gauss points, the scene has " +
           std::to_string(F_.size()));
  F_ = std::move(v);
}

}  // namespace femxdem::fem
