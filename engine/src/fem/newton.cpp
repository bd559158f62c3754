#include "femxdem/fem/newton.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/fem/anderson.hpp"
#include "femxdem/fem/assembly.hpp"

namespace femxdem::fem {

const char* predictor_name(Predictor p) {
  return p == Predictor::PreviousStep ? "previous_step" : "tangent";
}

const char* disp_test_name(DispTest t) {
  return t == DispTest::EstimatedError ? "estimated_error" : "correction";
}

const char* stall_test_name(StallTest t) {
  return t == StallTest::Best ? "best" : "last";
}

const char* failure_kind_name(FailureKind k) {
  switch (k) {
    case FailureKind::None:
      return "";
    case FailureKind::SingularTangent:
      return "singular_tangent";
    case FailureKind::InvertedElement:
      return "inverted_element";
    case FailureKind::NonFiniteNorms:
      return "non_finite_norms";
    case FailureKind::MaterialError:
      return "material_error";
    case FailureKind::Diverging:
      return "diverging";
    case FailureKind::MaxIterations:
      return "max_iterations";
  }
  return "";
}

bool stalled_window(std::span<const double> force_ratios, StallTest test) {
  if (force_ratios.empty()) return false;
  const double bar = 0.9 * force_ratios.front();
  if (test == StallTest::Last) return force_ratios.back() > bar;
  for (std::size_t i = 1; i < force_ratios.size(); ++i)
    if (force_ratios[i] <= bar) return false;
  return true;
}

void validate(const NewtonSettings& s) {
  if (!(s.tol_force > 0 && s.tol_force < 1))
    throw InputError("newton.tol_force must be in (0, 1), got " + std::to_string(s.tol_force));
  if (!(s.tol_disp > 0 && s.tol_disp < 1))
    throw InputError("newton.tol_disp must be in (0, 1), got " + std::to_string(s.tol_disp));
  if (s.max_iterations < 1 || s.max_iterations > 1000)
    throw InputError("newton.max_iterations must be in [1, 1000], got " +
                     std::to_string(s.max_iterations));
  if (s.max_cuts < 0 || s.max_cuts > 30)
    throw InputError("newton.max_cuts must be in [0, 30], got " + std::to_string(s.max_cuts));
  if (!(s.divergence_factor >= 0))
    throw InputError("newton.divergence_factor must be >= 0, got " +
                     std::to_string(s.divergence_factor));
  if (!(s.accept_within >= 0 && s.accept_within <= 1e6))
    throw InputError("newton.accept_within must be in [0, 1e6], got " +
                     std::to_string(s.accept_within));
  if (!(s.aitken_max >= 1 && s.aitken_max <= 1e3))
    throw InputError("newton.aitken_max must be in [1, 1000], got " + std::to_string(s.aitken_max));
  if (!(s.accept_limit >= 0 && s.accept_limit <= 1e6))
    throw InputError("newton.accept_limit must be in [0, 1e6], got " +
                     std::to_string(s.accept_limit));
  if (s.anderson_depth < 0 || s.anderson_depth > 50)
    throw InputError("newton.anderson_depth must be in [0, 50], got " +
                     std::to_string(s.anderson_depth));
  if (s.final_restarts < 0 || s.final_restarts > 10)
    throw InputError("newton.final_restarts must be in [0, 10], got " +
                     std::to_string(s.final_restarts));
  if (s.refresh_on_stall < 0 || s.refresh_on_stall > 100)
    throw InputError("newton.refresh_on_stall must be in [0, 100], got " +
                     std::to_string(s.refresh_on_stall));
  if (s.anderson_depth > 0 && s.aitken)
    throw InputError("newton.anderson_depth = " + std::to_string(s.anderson_depth) +
                     " and newton.aitken = true: choose one acceleration (set aitken false or "
                     "anderson_depth 0)");
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Splits the full tangent into the free–free and free–fixed blocks.
void split_tangent(const std::vector<Triplet>& t, const DofMap& dofs, int nfixed, SpMat& Kff,
                   SpMat& Kfd) {
  std::vector<Triplet> ff, fd;
  ff.reserve(t.size());
  for (const Triplet& x : t) {
    const int r = dofs.free_index[x.row()];
    if (r < 0) continue;
    const int cf = dofs.free_index[x.col()];
    if (cf >= 0)
      ff.emplace_back(r, cf, x.value());
    else
      fd.emplace_back(r, dofs.fixed_index[x.col()], x.value());
  }
  Kff.resize(dofs.free_count, dofs.free_count);
  Kff.setFromTriplets(ff.begin(), ff.end());  // duplicates summed in triplet order
  Kfd.resize(dofs.free_count, nfixed);
  Kfd.setFromTriplets(fd.begin(), fd.end());
}

double ratio(double num, double den) {
  if (num == 0) return 0;
  return den > 0 ? num / den : std::numeric_limits<double>::infinity();
}

// Index of the first Gauss point whose F = I + ΔF has det ≤ 0, or −1.
int first_inverted(const std::vector<Mat2>& dF) {
  for (std::size_t p = 0; p < dF.size(); ++p)
    if (!((Mat2::Identity() + dF[p]).determinant() > 0)) return static_cast<int>(p);
  return -1;
}

bool frozen_operator(Operator op) {
  return op == Operator::Aeo || op == Operator::Elastic;
}

// Aitken's Δ² factor from the previous and current plain corrections.
double aitken_factor(double omega_prev, const Eigen::VectorXd& d_prev, const Eigen::VectorXd& d,
                     double max) {
  const Eigen::VectorXd diff = d - d_prev;
  const double den = diff.squaredNorm();
  if (!(den > 0)) return omega_prev;
  const double w = -omega_prev * d_prev.dot(diff) / den;
  if (!std::isfinite(w)) return omega_prev;
  return std::clamp(w, 1.0 / max, max);
}

// DispTest::EstimatedError: ρ/(1 − ρ)·UNORM/DNORM, ρ from the last two
// ratios of successive corrections (UNORM of each iteration so far), the
// first iterate (the whole predictor) excluded: from the third iteration on.
// Before, only a correction under 1 % of the tolerance (a Newton iteration
// confirming its solution) passes.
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

}  // namespace

StepReport newton_solve_step(const Problem& pb, const DofMap& dofs, const NewtonSettings& ns,
                             const TangentSettings& ts, TangentState& tangent, Material& material,
                             const FemState& state, const Eigen::VectorXd& du_fixed,
                             StepSolution& sol) {
  const int ndof = pb.mesh.dof_count(), np = pb.mesh.gauss_count();
  const int nfixed = static_cast<int>(pb.fixed_dofs.size());
  if (du_fixed.size() != nfixed)
    throw InputError("newton: du_fixed must have one entry per fixed DOF");

  StepReport rep;
  sol.du = Eigen::VectorXd::Zero(ndof);
  sol.dF.assign(np, Mat2::Zero());
  sol.sigma = state.sigma;
  sol.residual = state.residual;
  bool evaluated = false;  // sol.sigma is a trial at sol.dF (not the committed stress)
  double first_norm = 0;   // size of the first iteration's displacement
  std::vector<Tangent4> C, A(np);
  SpMat Kff, Kfd;
  Eigen::VectorXd d_prev;  // previous plain correction (Aitken)
  double omega = 1;
  AndersonMixer anderson(ns.anderson_depth);
  StepSolution best;  // the unconverged attempt's best iterate
  double best_ratio = std::numeric_limits<double>::infinity(), best_disp = 0;
  int best_iteration = 0;
  // An unconverged attempt hands back its best iterate, not its last.
  // An unconverged attempt, whatever ended it, hands back its best
  // evaluated iterate (the material can recompute it exactly), not its last.
  // A material whose trials continue holds only its last iterate, which is
  // then the one handed back.
  const bool continuing = material.continues_trials();
  auto keep_best = [&]() {
    if (best_iteration == 0 || continuing) return;
    sol = std::move(best);
    rep.force_ratio = best_ratio;
    rep.disp_ratio = best_disp;
    rep.usable = true;
    best_iteration = 0;
  };

  // NewtonSettings::predictor.
  Eigen::VectorXd predicted;
  bool predict = false;
  if (ns.predictor == Predictor::PreviousStep && state.step > 0 && state.du_last.size() == ndof) {
    double num = 0, den = 0;
    for (int j = 0; j < nfixed; ++j) {
      const double last = state.du_last(pb.fixed_dofs[j]);
      num += last * du_fixed(j);
      den += last * last;
    }
    if (den > 0) {
      predicted = state.du_last * (num / den);
      for (int j = 0; j < nfixed; ++j) predicted(pb.fixed_dofs[j]) = du_fixed(j);
      predict = predicted.allFinite();
    }
  }

  material.begin_attempt();
  std::vector<double> corrections;  // UNORM of each iteration (DispTest::EstimatedError)
  int restarts = 0;                 // NewtonSettings::final_restarts done so far
  bool restart_next = false;        // the next iteration re-runs sol.dF from the committed state
  std::vector<Tangent4> refreshed;  // NewtonSettings::refresh_on_stall: the CTO in use, if any
  int stall_from = 0;               // history index where the current stall window starts
  double refreshed_at = 0;          // FNORM/RNORM of the iterate the CTO was computed at
  bool refresh_off = false;         // a refreshed CTO diverged: the frozen operator only
  StepSolution at_refresh;          // the iterate the refreshed CTO was computed at
  IterationNorms norms_at_refresh;  // and its norms
  // What the attempt had learnt by then, restored with it: a taken-back
  // iterate must leave no trace (the corrections feed the estimated
  // displacement error, the best iterate the divergence test and keep_best).
  struct {
    std::size_t corrections = 0;
    double best_ratio = 0, best_disp = 0;
    int best_iteration = 0;
    StepSolution best;
  } before_refresh;
  // A refreshed CTO whose corrections diverged (a softening slope, where
  // Newton diverges) is taken back rather than the attempt being cut: the
  // attempt goes back to the iterate the CTO was computed at, VEs included
  // (Material::return_to_mark: a continued VE would otherwise keep the bonds
  // the diverging iterates broke, and the frozen operator would start again
  // from a residual ten to fifty times the stalled one), and goes on from
  // there with the frozen operator, which still contracts there.
  auto take_back = [&]() {
    refreshed.clear();
    refresh_off = true;
    material.return_to_mark();
    sol = at_refresh;
    evaluated = true;
    rep.force_ratio = norms_at_refresh.force_ratio;
    rep.disp_ratio = norms_at_refresh.disp_ratio;
    rep.disp_error = norms_at_refresh.disp_error;
    rep.op = norms_at_refresh.op;
    rep.usable = true;
    corrections.resize(before_refresh.corrections);
    best_ratio = before_refresh.best_ratio;
    best_disp = before_refresh.best_disp;
    best_iteration = before_refresh.best_iteration;
    if (!continuing) best = before_refresh.best;
    rep.history.back().returned = true;
  };
  try {
    for (int k = 1; k <= ns.max_iterations; ++k) {
      IterationNorms it;
      it.op = current_operator(ts, tangent);
      it.restart = restart_next;
      // refresh_on_stall: a frozen operator whose residual fell by less than
      // 10 % over the last refresh_on_stall iterations (newton.stall_test)
      // gets a CTO at the current iterate (kept for the rest of the attempt,
      // refreshed on the next stall).
      const int window = ns.refresh_on_stall;
      const int done = static_cast<int>(rep.history.size());
      bool stalled = window > 0 && !refresh_off && frozen_operator(it.op) && !restart_next &&
                     evaluated && done - stall_from >= window;
      if (stalled) {
        std::vector<double> ratios;
        for (int i = done - window; i < done; ++i) ratios.push_back(rep.history[i].force_ratio);
        stalled = stalled_window(ratios, ns.stall_test);
      }
      if (stalled) {
        // Remembered (VEs included) so that a CTO whose corrections diverge
        // can be taken back whole (below).
        material.mark_iterate();
        at_refresh = sol;
        norms_at_refresh = rep.history[done - 1];
        before_refresh.corrections = corrections.size();
        before_refresh.best_ratio = best_ratio;
        before_refresh.best_disp = best_disp;
        before_refresh.best_iteration = best_iteration;
        if (!continuing) before_refresh.best = best;
        perturbation_cto(material, sol.dF, std::span<const Mat2>(), ts.epsilon, refreshed);
        refreshed_at = norms_at_refresh.force_ratio;
        stall_from = done;
        it.refreshed = true;
      }
      if (!refreshed.empty()) it.op = Operator::Cto;
      Eigen::VectorXd delta(ndof);
      if (it.restart) {
        // The same ΔF again, from the committed VE: no correction. A
        // refreshed CTO (and its mark) belonged to VEs the re-run forgets:
        // the new descent starts with the frozen operator and its own stall
        // window, and may refresh again.
        delta.setZero();
        material.begin_attempt();
        restart_next = false;
        refreshed.clear();
        refresh_off = false;
        stall_from = done;
        it.op = current_operator(ts, tangent);
      } else if (k == 1 && predict) {
        // NewtonSettings::predictor: the last step's displacement increment,
        // scaled to this step's prescribed one, as the first iterate.
        delta = predicted;
      } else {
        // Continuing trials: the CTO's unperturbed evaluation is run beside
        // the perturbed ones (a zero correction from the iterate), so that the
        // further relaxation every continued trial gets is not read as stiffness.
        if (!refreshed.empty())
          C = refreshed;
        else
          compute_operator(
              ts, tangent, material, sol.dF,
              evaluated && !continuing ? std::span<const Mat2>(sol.sigma) : std::span<const Mat2>(),
              C);
        for (int p = 0; p < np; ++p)
          A[p] = first_piola_tangent(Mat2::Identity() + sol.dF[p], sol.sigma[p], C[p]);
        split_tangent(tangent_triplets(pb, state.geometry, A), dofs, nfixed, Kff, Kfd);

        Eigen::VectorXd rhs(dofs.free_count), delta_d = Eigen::VectorXd::Zero(nfixed);
        for (int d = 0; d < ndof; ++d)
          if (dofs.free_index[d] >= 0) rhs(dofs.free_index[d]) = -sol.residual(d);
        if (k == 1) {
          delta_d = du_fixed;
          rhs -= Kfd * delta_d;
        }
        Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu;
        lu.compute(Kff);
        if (lu.info() != Eigen::Success) {
          rep.failure = "the tangent matrix is singular (" + lu.lastErrorMessage() + ")";
          rep.failure_kind = FailureKind::SingularTangent;
          rep.usable = false;  // a CTO batch ran after the last residual evaluation
          keep_best();
          return rep;
        }
        const Eigen::VectorXd delta_f = lu.solve(rhs);
        for (int d = 0; d < ndof; ++d)
          delta(d) =
              dofs.free_index[d] >= 0 ? delta_f(dofs.free_index[d]) : delta_d(dofs.fixed_index[d]);
        if (k > 1 && ns.aitken && frozen_operator(it.op)) {
          // Free DOFs only move after the first iteration: d is the plain correction.
          if (d_prev.size() == delta.size())
            omega = aitken_factor(omega, d_prev, delta, ns.aitken_max);
          d_prev = delta;
          delta *= omega;
        } else if (k > 1 && ns.anderson_depth > 0 && frozen_operator(it.op)) {
          delta = anderson.correction(sol.du, delta);
        }
      }
      if (k == 1) {
        first_norm = delta.norm();
      } else if (ns.max_correction_ratio > 0 && !it.restart) {
        const double limit = ns.max_correction_ratio * first_norm, size = delta.norm();
        if (size > limit && size > 0) delta *= limit / size;
      }
      sol.du += delta;
      rep.iterations = k;
      rep.op = it.op;
      rep.usable = false;

      displacement_gradients(pb.mesh, state.geometry, sol.du, sol.dF);
      if (const int p = first_inverted(sol.dF); p >= 0 && !refreshed.empty()) {
        // A refreshed CTO's correction that inverts an element diverged too
        // (nothing was evaluated at it): the row shows it as infinite.
        it.force_ratio = it.disp_ratio = it.disp_error = std::numeric_limits<double>::infinity();
        rep.history.push_back(it);
        take_back();
        continue;
      } else if (p >= 0) {
        rep.failure = "det F <= 0 at Gauss point " + std::to_string(p % 4 + 1) + " of element " +
                      std::to_string(p / 4 + 1) + " (iteration " + std::to_string(k) + ")";
        rep.failure_kind = FailureKind::InvertedElement;
        keep_best();
        return rep;
      }
      material.advance(sol.dF, sol.sigma);
      evaluated = true;
      const Eigen::VectorXd fext = external_force(pb, state.x, sol.du);
      sol.residual = internal_force(pb, state.geometry, sol.dF, sol.sigma) - fext;

      double f2 = 0, r2 = 0;
      for (int d = 0; d < ndof; ++d)
        (dofs.free_index[d] >= 0 ? f2 : r2) += sol.residual(d) * sol.residual(d);
      it.fnorm = std::sqrt(f2);
      it.rnorm = std::sqrt(r2);
      it.unorm = delta.norm();
      it.dnorm = sol.du.norm();
      it.force_ratio = ratio(it.fnorm, it.rnorm > 0 ? it.rnorm : fext.norm());
      it.disp_ratio = ratio(it.unorm, it.dnorm);
      it.disp_error = it.disp_ratio;
      if (it.restart) corrections.clear();  // a new descent from the re-run
      if (ns.disp_test == DispTest::EstimatedError && !it.restart) {
        corrections.push_back(it.unorm);
        it.disp_error = estimated_disp_error(corrections, it.disp_ratio, ns.tol_disp);
      }
      rep.history.push_back(it);
      rep.force_ratio = it.force_ratio;
      rep.disp_ratio = it.disp_ratio;
      rep.disp_error = it.disp_error;
      const bool finite =
          std::isfinite(it.fnorm) && std::isfinite(it.dnorm) && std::isfinite(it.rnorm);
      if (!finite && !refreshed.empty()) {
        take_back();
        continue;
      }
      if (!finite) {
        rep.failure = "non-finite norms at iteration " + std::to_string(k);
        rep.failure_kind = FailureKind::NonFiniteNorms;
        keep_best();
        return rep;
      }
      rep.usable = true;
      // A refreshed CTO whose corrections blew the residual up fifty-fold, or
      // past the divergence test below (which only judges an iterate that is
      // not a new best), is taken back (take_back above). (After a DEM peak a
      // refreshed CTO's first corrections can raise FNORM/RNORM up to 19-fold
      // before it converges: docs/solver.md.)
      const bool diverging = ns.divergence_factor > 0 && it.force_ratio >= best_ratio &&
                             it.force_ratio > std::max(1.0, ns.divergence_factor * best_ratio);
      if (!refreshed.empty() && (it.force_ratio > 50 * refreshed_at || diverging)) {
        take_back();
        continue;
      }
      if (it.force_ratio <= ns.tol_force && it.disp_error <= ns.tol_disp) {
        // A converged continued iterate is re-run from the committed state
        // (final_restarts); a converged re-run itself needs no other.
        if (!continuing || it.restart || restarts >= ns.final_restarts) {
          rep.converged = true;
          return rep;
        }
        ++restarts;
        restart_next = true;
        best_ratio = std::numeric_limits<double>::infinity();  // the re-run starts a new descent
        continue;
      }
      if (it.force_ratio < best_ratio) {
        best_ratio = it.force_ratio;
        best_disp = it.disp_ratio;
        best_iteration = k;
        if (!continuing) best = sol;  // a continued attempt hands back its last iterate
      } else if (diverging) {
        std::ostringstream msg;
        msg << "diverging at iteration " << k << " (FNORM/RNORM = " << it.force_ratio << ", best "
            << best_ratio << " at iteration " << best_iteration << ")";
        rep.failure = msg.str();
        rep.failure_kind = FailureKind::Diverging;
        keep_best();
        return rep;
      }
    }
  } catch (const SimulationError& e) {
    rep.usable = false;
    rep.failure = e.what();
    rep.failure_kind = FailureKind::MaterialError;
    keep_best();
    return rep;
  }
  keep_best();
  rep.failure_kind = FailureKind::MaxIterations;
  std::ostringstream msg;
  msg << "no convergence in " << ns.max_iterations
      << " iterations (FNORM/RNORM = " << rep.force_ratio << " vs tol " << ns.tol_force
      << ", UNORM/DNORM = " << rep.disp_ratio;
  if (ns.disp_test == DispTest::EstimatedError)
    msg << ", estimated displacement error / DNORM = " << rep.disp_error;
  msg << " vs tol " << ns.tol_disp << ")";
  rep.failure = msg.str();
  return rep;
}

void commit_step(const Problem& pb, Material& material, FemState& state, const StepSolution& sol) {
  for (int n = 0; n < pb.mesh.node_count(); ++n)
    state.x[n] += Vec2(sol.du(2 * n), sol.du(2 * n + 1));
  state.u += sol.du;
  state.du_last = sol.du;
  state.dF_last = sol.dF;
  material.commit(sol.dF);
  std::vector<Mat2> sigma(state.sigma.size());
  material.committed_stress(sigma);
  for (std::size_t p = 0; p < sigma.size(); ++p) state.dsigma_last[p] = sigma[p] - state.sigma[p];
  state.sigma = std::move(sigma);
  state.geometry = point_geometry(pb.mesh, state.x);
  state.residual = residual_at_committed(pb, state);
  ++state.step;
}

}  // namespace femxdem::fem
