#pragma once
// The norms of an iterate and the tests an attempt judges it by (paper
// §2.1, newton.hpp): convergence, divergence, an inverted element, and the
// estimated displacement error of DispTest::EstimatedError. Pure functions
// of the numbers, so that each test reads, and changes, in one place.
#include <limits>
#include <vector>

#include "femxdem/fem/newton.hpp"

namespace femxdem::fem::newton {

// The iterate with the smallest FNORM/RNORM so far: the divergence test
// measures against it, and an unconverged attempt hands it back (the
// material can evaluate it again exactly). A material whose trials continue
// holds only its last iterate, so then only the numbers are kept (sol stays
// empty) and the last iterate is handed back.
struct BestIterate {
  double ratio = std::numeric_limits<double>::infinity();  // its FNORM/RNORM
  double disp = 0;                                         // its UNORM/DNORM
  int iteration = 0;                                       // 0: none yet
  StepSolution sol;
};

// num/den for norms: 0 if num is 0 (nothing to compare), ∞ if only den is 0.
double norm_ratio(double num, double den);

// Whether op is a frozen operator (AEO, elastic): one computed before the
// attempt, not at its iterates. Only such operators stall and are refreshed.
bool frozen_operator(Operator op);

// Index of the first Gauss point whose F = I + ΔF has det ≤ 0, or −1: such
// an iterate cannot be given to the material.
int first_inverted(const std::vector<Mat2>& dF);

// FNORM (free DOFs), RNORM (fixed DOFs, or ‖f_ext‖ if the reactions are 0),
// UNORM = ‖δu‖, DNORM = ‖Δu‖ and their ratios into it, from the residual
// and the external force at the iterate du reached by the correction delta.
// disp_error is set to disp_ratio (DispTest::Correction).
void measure(const DofMap& dofs, const Eigen::VectorXd& residual, const Eigen::VectorXd& fext,
             const Eigen::VectorXd& delta, const Eigen::VectorXd& du, IterationNorms& it);

// FNORM, RNORM and DNORM are finite: the iterate can be judged at all.
bool finite_norms(const IterationNorms& it);

// DispTest::EstimatedError: ρ/(1 − ρ)·UNORM/DNORM, ρ from the last two
// ratios of successive corrections (UNORM of each iteration so far), the
// first iterate (the whole predictor) excluded: from the third iteration on.
// Before, only a correction under 1 % of the tolerance (a Newton iteration
// confirming its solution) passes.
double estimated_disp_error(const std::vector<double>& corrections, double disp_ratio,
                            double tol_disp);

// Both tests pass: FNORM/RNORM ≤ tol_force and the displacement test
// (NewtonSettings::disp_test, in it.disp_error) ≤ tol_disp.
bool converged(const IterationNorms& it, const NewtonSettings& ns);

// NewtonSettings::divergence_factor: FNORM/RNORM is no new best and above
// max(1, divergence_factor × the best so far). Stopping there saves the
// remaining iterations (a full round of VE calls each) of an attempt the
// cutter will retry anyway.
bool diverging(double force_ratio, double best_ratio, const NewtonSettings& ns);

}  // namespace femxdem::fem::newton
