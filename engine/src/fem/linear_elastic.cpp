#include "femxdem/fem/linear_elastic.hpp"

#include <cmath>
#include <string>

#include "femxdem/error.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem::fem {

void validate(const LinearElasticParams& p) {
  if (!(p.E > 0) || !std::isfinite(p.E))
    throw InputError("linear_elastic E must be finite and > 0, got " + std::to_string(p.E));
  if (!(p.nu > -1.0 && p.nu < 0.5))
    throw InputError("linear_elastic nu must be in (-1, 0.5), got " + std::to_string(p.nu));
  if (!std::isfinite(p.initial_pressure))
    throw InputError("linear_elastic initial_pressure must be finite");
  if (!(p.weak_factor > 0 && p.weak_factor <= 1))
    throw InputError("linear_elastic weak_factor must be in (0, 1], got " +
                     std::to_string(p.weak_factor));
}

Tangent4 linear_elastic_tangent(double E, double nu) {
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  const double mu = E / (2 * (1 + nu));
  Tangent4 C = Tangent4::Zero();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l)
          C(pair_index(i, j), pair_index(k, l)) =
              lambda * (i == j) * (k == l) + mu * ((i == k) * (j == l) + (i == l) * (j == k));
  return C;
}

LinearElastic::LinearElastic(const LinearElasticParams& p) : params_(p) {
  validate(p);
}

void LinearElastic::allocate(const std::vector<PointInfo>& points) {
  sigma_.assign(points.size(), -params_.initial_pressure * Mat2::Identity());
  D_.resize(points.size());
  for (std::size_t p = 0; p < points.size(); ++p)
    D_[p] = linear_elastic_tangent(params_.E * (points[p].weak ? params_.weak_factor : 1.0),
                                   params_.nu);
}

Mat2 LinearElastic::stress_after(int point, const Mat2& dF) const {
  const Mat2 eps = 0.5 * (dF + dF.transpose());
  const Eigen::Vector4d e(eps(0, 0), eps(0, 1), eps(1, 0), eps(1, 1));
  const Eigen::Vector4d ds = D_[point] * e;
  Mat2 s = sigma_[point];
  s(0, 0) += ds(0);
  s(0, 1) += ds(1);
  s(1, 0) += ds(2);
  s(1, 1) += ds(3);
  return s;
}

void LinearElastic::trial(std::span<const TrialRequest> requests, std::span<Mat2> sigma) {
  const long n = static_cast<long>(requests.size());
#pragma omp parallel for schedule( \
    static) if (n >= 64)  // tiny batches: threads cost more than they save
  for (long r = 0; r < n; ++r) sigma[r] = stress_after(requests[r].point, requests[r].dF);
}

void LinearElastic::commit(std::span<const Mat2> dF) {
  for (std::size_t p = 0; p < sigma_.size(); ++p)
    sigma_[p] = stress_after(static_cast<int>(p), dF[p]);
}

void LinearElastic::committed_stress(std::span<Mat2> sigma) const {
  for (std::size_t p = 0; p < sigma_.size(); ++p) sigma[p] = sigma_[p];
}

void LinearElastic::analytic_tangent(std::span<const TrialRequest> requests,
                                     std::span<Tangent4> C) {
  for (std::size_t r = 0; r < requests.size(); ++r) C[r] = D_[requests[r].point];
}

void LinearElastic::elastic_operator(std::span<Tangent4> C) const {
  for (std::size_t p = 0; p < D_.size(); ++p) C[p] = D_[p];
}

void LinearElastic::save(CheckpointWriter& w) const {
  w.section("LINE");
  w.matrices(sigma_);
}

void LinearElastic::load(CheckpointReader& r) {
  r.section("LINE");
  std::vector<Mat2> v;
  r.matrices(v);
  if (v.size() != sigma_.size())
    r.fail("holds " + std::to_string(v.size()) + " Gauss points, the scene has " +
           std::to_string(sigma_.size()));
  sigma_ = std::move(v);
}

}  // namespace femxdem::fem
