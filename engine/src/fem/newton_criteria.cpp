#include "fem/newton_criteria.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace femxdem::fem::newton {

double norm_ratio(double num, double den) {
  if (num == 0) return 0;
  return den > 0 ? num / den : std::numeric_limits<double>::infinity();
}

bool frozen_operator(Operator op) {
  return op == Operator::Aeo || op == Operator::Elastic;
}

int first_inverted(const std::vector<Mat2>& dF) {
  for (std::size_t p = 0; p < dF.size(); ++p)
    if (!((Mat2::Identity() + dF[p]).determinant() > 0)) return static_cast<int>(p);
  return -1;
}

void measure(const DofMap& dofs, const Eigen::VectorXd& residual, const Eigen::VectorXd& fext,
             const Eigen::VectorXd& delta, const Eigen::VectorXd& du, IterationNorms& it) {
  double f2 = 0, r2 = 0;
  for (int d = 0; d < residual.size(); ++d)
    (dofs.free_index[d] >= 0 ? f2 : r2) += residual(d) * residual(d);
  it.fnorm = std::sqrt(f2);
  it.rnorm = std::sqrt(r2);
  it.unorm = delta.norm();
  it.dnorm = du.norm();
  it.force_ratio = norm_ratio(it.fnorm, it.rnorm > 0 ? it.rnorm : fext.norm());
  it.disp_ratio = norm_ratio(it.unorm, it.dnorm);
  it.disp_error = it.disp_ratio;
}

bool finite_norms(const IterationNorms& it) {
  return std::isfinite(it.fnorm) && std::isfinite(it.dnorm) && std::isfinite(it.rnorm);
}

double estimated_disp_error(const std::vector<double>& corrections, double disp_ratio,
                            double tol_disp) {
  if (disp_ratio <= 0.01 * tol_disp) return disp_ratio;
  const std::size_t n = corrections.size();
  double rho = std::numeric_limits<double>::infinity();
  if (n >= 4 && corrections[n - 3] > 0)
    rho = std::sqrt(corrections[n - 1] / corrections[n - 3]);
  else if (n == 3 && corrections[1] > 0)
    rho = corrections[2] / corrections[1];
  return rho < 1 ? rho / (1 - rho) * disp_ratio : std::numeric_limits<double>::infinity();
}

bool converged(const IterationNorms& it, const NewtonSettings& ns) {
  return it.force_ratio <= ns.tol_force && it.disp_error <= ns.tol_disp;
}

bool diverging(double force_ratio, double best_ratio, const NewtonSettings& ns) {
  return ns.divergence_factor > 0 && force_ratio >= best_ratio &&
         force_ratio > std::max(1.0, ns.divergence_factor * best_ratio);
}

}  // namespace femxdem::fem::newton
