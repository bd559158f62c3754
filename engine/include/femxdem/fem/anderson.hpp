#pragma once
// Anderson acceleration (type II, depth m) of the fixed-point iteration
// x ← x + d(x) that a frozen operator makes of Newton's method: d = K₀⁻¹R is
// the plain correction. The new correction is the plain one minus the part
// that the last m secant pairs (Δx_i, Δd_i) explain:
//   γ = argmin ‖d − ΔD·γ‖,   correction = d − (ΔX + ΔD)·γ.
// It is a multisecant quasi-Newton update (Eyert 1996; IQN-ILS in partitioned
// fluid–structure coupling): the m pairs learn how much softer than K₀ the
// material is along the directions the iteration actually moves in, with no
// extra material evaluation. Deterministic (dense QR on m columns).
#include <Eigen/Dense>
#include <deque>

namespace femxdem::fem {

class AndersonMixer {
 public:
  explicit AndersonMixer(int depth) : depth_(depth) {}
  // x: the iterate whose residual gave d. Returns the correction to add to x.
  Eigen::VectorXd correction(const Eigen::VectorXd& x, const Eigen::VectorXd& d);

 private:
  int depth_;
  std::deque<Eigen::VectorXd> dx_, dd_;  // newest last
  Eigen::VectorXd x_prev_, d_prev_;
};

}  // namespace femxdem::fem
