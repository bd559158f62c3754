#include "femxdem/fem/anderson.hpp"

#include <cmath>

namespace femxdem::fem {

Eigen::VectorXd AndersonMixer::correction(const Eigen::VectorXd& x, const Eigen::VectorXd& d) {
  if (x_prev_.size() == x.size()) {
    dx_.push_back(x - x_prev_);
    dd_.push_back(d - d_prev_);
    if (static_cast<int>(dx_.size()) > depth_) dx_.pop_front(), dd_.pop_front();
  }
  x_prev_ = x;
  d_prev_ = d;
  if (dx_.empty()) return d;
  const auto m = static_cast<Eigen::Index>(dx_.size());
  Eigen::MatrixXd DX(x.size(), m), DD(x.size(), m);
  for (Eigen::Index j = 0; j < m; ++j) DX.col(j) = dx_[j], DD.col(j) = dd_[j];
  // Rank-revealing: nearly parallel secant pairs (a stalled iteration) are
  // dropped by the QR's threshold instead of blowing γ up.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(DD);
  qr.setThreshold(1e-10);
  const Eigen::VectorXd gamma = qr.solve(d);
  if (!gamma.allFinite()) {
    dx_.clear(), dd_.clear();
    return d;
  }
  return d - (DX + DD) * gamma;
}

}  // namespace femxdem::fem
