#include "femxdem/fem/second_gradient_solver.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <cmath>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/kinematics.hpp"
#include "femxdem/fem/tangent.hpp"

namespace femxdem::fem {

namespace {

using SpMat = Eigen::SparseMatrix<double>;

void validate(const SecondGradientProblem& pb, const SgLayout& layout) {
  if (!(pb.modulus > 0) || !std::isfinite(pb.modulus)) {
    std::ostringstream msg;
    msg << "second_gradient.modulus must be > 0 and finite [N], got " << pb.modulus;
    throw InputError(msg.str());
  }
  int previous = -1;
  for (const int d : pb.fixed_v_dofs) {
    if (d < layout.v_offset() || d >= layout.lambda_offset() || d <= previous)
      throw InputError(
          "second-gradient fixed_v_dofs must be sorted, unique v DOFs of the layout, in [" +
          std::to_string(layout.v_offset()) + ", " + std::to_string(layout.lambda_offset()) + ")");
    previous = d;
  }
}

void validate(const SgNewtonSettings& s) {
  if (!(s.tol_force > 0 && s.tol_force < 1))
    throw InputError("second-gradient tol_force must be in (0, 1)");
  if (!(s.tol_disp > 0 && s.tol_disp < 1))
    throw InputError("second-gradient tol_disp must be in (0, 1)");
  if (s.max_iterations < 1 || s.max_iterations > 1000)
    throw InputError("second-gradient max_iterations must be in [1, 1000]");
  if (!(s.cto_epsilon > 0 && s.cto_epsilon <= 0.01))
    throw InputError("second-gradient cto_epsilon must be in (0, 0.01]");
}

double norm_over(const Eigen::VectorXd& r, const std::vector<int>& index, bool free) {
  double s = 0;
  for (int d = 0; d < static_cast<int>(index.size()); ++d)
    if ((index[d] >= 0) == free) s += r(d) * r(d);
  return std::sqrt(s);
}

}  // namespace

SecondGradientSolver::SecondGradientSolver(SecondGradientProblem problem, Material& material,
                                           SgNewtonSettings settings)
    : problem_(std::move(problem)), material_(material), settings_(settings) {
  layout_ = make_sg_layout(problem_.base.mesh);
  validate(problem_, layout_);
  validate(settings_);
  const DofMap u_dofs = make_dof_map(problem_.base);  // validates the fixed u DOFs
  (void)u_dofs;
  Ksg_ = second_gradient_matrix(problem_.base.mesh, layout_, problem_.modulus);

  fixed_ = problem_.base.fixed_dofs;
  fixed_.insert(fixed_.end(), problem_.fixed_v_dofs.begin(), problem_.fixed_v_dofs.end());
  const int n = layout_.dof_count();
  free_index_.assign(n, -1);
  fixed_index_.assign(n, -1);
  for (std::size_t k = 0; k < fixed_.size(); ++k) fixed_index_[fixed_[k]] = static_cast<int>(k);
  for (int d = 0; d < n; ++d)
    if (fixed_index_[d] < 0) free_index_[d] = free_count_++;

  state_.fem = make_fem_state(problem_.base, material_);
  state_.v = Eigen::VectorXd::Zero(4 * layout_.corners);
  state_.lambda = Eigen::VectorXd::Zero(4 * layout_.elements);
}

Eigen::VectorXd SecondGradientSolver::committed_unknowns() const {
  Eigen::VectorXd q(layout_.dof_count());
  q << state_.fem.u, state_.v, state_.lambda;
  return q;
}

SgStepReport SecondGradientSolver::step(const Eigen::VectorXd& du_fixed,
                                        const Eigen::VectorXd& dv_fixed) {
  const Problem& pb = problem_.base;
  const Mesh& mesh = pb.mesh;
  const int nu = mesh.dof_count(), np = mesh.gauss_count(), n = layout_.dof_count();
  const int nfu = static_cast<int>(pb.fixed_dofs.size());
  const int nfv = static_cast<int>(problem_.fixed_v_dofs.size());
  if (du_fixed.size() != nfu)
    throw InputError("second-gradient step: du_fixed needs one entry per fixed u DOF");
  if (dv_fixed.size() != 0 && dv_fixed.size() != nfv)
    throw InputError("second-gradient step: dv_fixed needs one entry per fixed v DOF (or none)");
  Eigen::VectorXd delta_d = Eigen::VectorXd::Zero(nfu + nfv);
  delta_d.head(nfu) = du_fixed;
  if (dv_fixed.size() != 0) delta_d.tail(nfv) = dv_fixed;

  std::vector<int> u_free(free_index_.begin(), free_index_.begin() + nu);
  const Eigen::VectorXd q_n = committed_unknowns();
  const PointGeometrySet& geom = state_.fem.geometry;

  Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
  std::vector<Mat2> dF(np, Mat2::Zero()), sigma = state_.fem.sigma;
  Eigen::VectorXd fext;
  const auto residual = [&]() {
    Eigen::VectorXd R = Ksg_ * (q_n + dq);
    const Eigen::VectorXd du = dq.head(nu);
    fext = external_force(pb, state_.fem.x, du);
    R.head(nu) += internal_force(pb, geom, dF, sigma) - fext;
    return R;
  };

  SgStepReport rep;
  material_.begin_attempt();
  Eigen::VectorXd R = residual();
  std::vector<Tangent4> C(np), A(np);
  Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu;
  for (int it = 1; it <= settings_.max_iterations; ++it) {
    // Tangent: first-gradient part at the iterate + the constant K_sg.
    if (material_.has_analytic_tangent())
      material_.analytic_tangent(point_requests(dF), C);
    else
      perturbation_cto(material_, dF, sigma, settings_.cto_epsilon, C);
    for (int p = 0; p < np; ++p)
      A[p] = first_piola_tangent(Mat2::Identity() + dF[p], sigma[p], C[p]);
    std::vector<Triplet> t = tangent_triplets(pb, geom, A);
    for (int k = 0; k < Ksg_.outerSize(); ++k)
      for (SpMat::InnerIterator x(Ksg_, k); x; ++x) t.emplace_back(x.row(), x.col(), x.value());
    std::vector<Triplet> ff, fd;
    ff.reserve(t.size());
    for (const Triplet& x : t) {
      const int r = free_index_[x.row()];
      if (r < 0) continue;
      const int c = free_index_[x.col()];
      if (c >= 0)
        ff.emplace_back(r, c, x.value());
      else
        fd.emplace_back(r, fixed_index_[x.col()], x.value());
    }
    SpMat Kff(free_count_, free_count_), Kfd(free_count_, nfu + nfv);
    Kff.setFromTriplets(ff.begin(), ff.end());
    Kfd.setFromTriplets(fd.begin(), fd.end());

    Eigen::VectorXd rhs(free_count_);
    for (int d = 0; d < n; ++d)
      if (free_index_[d] >= 0) rhs(free_index_[d]) = -R(d);
    if (it == 1) rhs -= Kfd * delta_d;
    lu.compute(Kff);
    if (lu.info() != Eigen::Success) {
      rep.failure = "singular second-gradient tangent: " + lu.lastErrorMessage();
      return rep;
    }
    const Eigen::VectorXd delta_f = lu.solve(rhs);
    Eigen::VectorXd delta(n);
    for (int d = 0; d < n; ++d)
      delta(d) = free_index_[d] >= 0 ? delta_f(free_index_[d])
                                     : (it == 1 ? delta_d(fixed_index_[d]) : 0.0);
    dq += delta;
    rep.iterations = it;

    const Eigen::VectorXd du = dq.head(nu);
    displacement_gradients(mesh, geom, du, dF);
    try {
      material_.advance(dF, sigma);
    } catch (const SimulationError& e) {
      rep.failure = std::string("material: ") + e.what();
      return rep;
    }
    R = residual();
    if (!R.allFinite()) {
      rep.failure = "non-finite residual";
      return rep;
    }
    const Eigen::VectorXd Ru = R.head(nu);
    const double fnorm = norm_over(Ru, u_free, true);
    double rnorm = norm_over(Ru, u_free, false);
    if (rnorm == 0) rnorm = fext.norm();
    const double unorm = delta.head(nu).norm(), dnorm = du.norm();
    rep.force_ratio = rnorm > 0 ? fnorm / rnorm : fnorm;
    rep.disp_ratio = dnorm > 0 ? unorm / dnorm : unorm;
    if (rep.force_ratio <= settings_.tol_force && rep.disp_ratio <= settings_.tol_disp) {
      rep.converged = true;
      break;
    }
  }
  if (!rep.converged) {
    std::ostringstream msg;
    msg << "not converged in " << settings_.max_iterations
        << " iterations (FNORM/RNORM = " << rep.force_ratio << ", UNORM/DNORM = " << rep.disp_ratio
        << ")";
    rep.failure = msg.str();
    return rep;
  }

  // Commit: the material, then the fields (the same order as commit_step).
  material_.commit(dF);
  FemState& s = state_.fem;
  std::vector<Mat2> sigma_n = s.sigma;
  for (int node = 0; node < mesh.node_count(); ++node)
    s.x[node] += Vec2(dq(2 * node), dq(2 * node + 1));
  s.du_last = dq.head(nu);
  s.u += s.du_last;
  s.sigma = sigma;
  for (int p = 0; p < np; ++p) s.dsigma_last[p] = sigma[p] - sigma_n[p];
  s.dF_last = dF;
  s.geometry = point_geometry(mesh, s.x);
  s.residual = R.head(nu);
  ++s.step;
  state_.v += dq.segment(layout_.v_offset(), 4 * layout_.corners);
  state_.lambda += dq.tail(4 * layout_.elements);
  return rep;
}

}  // namespace femxdem::fem
