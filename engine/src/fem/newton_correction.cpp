#include "fem/newton_correction.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>

#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/kinematics.hpp"

namespace femxdem::fem::newton {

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

// −R at the free u DOFs (rhs sized by the caller: any rows after them are its own).
void fill_free_rhs(const DofMap& dofs, const Eigen::VectorXd& residual, Eigen::VectorXd& rhs) {
  for (std::size_t d = 0; d < dofs.free_index.size(); ++d)
    if (dofs.free_index[d] >= 0) rhs(dofs.free_index[d]) = -residual(static_cast<Eigen::Index>(d));
}

}  // namespace

std::optional<Eigen::VectorXd> predicted_increment(const NewtonSettings& ns, const Problem& pb,
                                                   const FemState& state,
                                                   const Eigen::VectorXd& du_fixed) {
  if (ns.predictor != Predictor::PreviousStep || state.step <= 0 ||
      state.du_last.size() != pb.mesh.dof_count())
    return std::nullopt;
  const int nfixed = static_cast<int>(pb.fixed_dofs.size());
  double num = 0, den = 0;
  for (int j = 0; j < nfixed; ++j) {
    const double last = state.du_last(pb.fixed_dofs[j]);
    num += last * du_fixed(j);
    den += last * last;
  }
  if (!(den > 0)) return std::nullopt;
  Eigen::VectorXd predicted = state.du_last * (num / den);
  for (int j = 0; j < nfixed; ++j) predicted(pb.fixed_dofs[j]) = du_fixed(j);
  if (!predicted.allFinite()) return std::nullopt;
  return predicted;
}

bool LinearizedSystem::solve(const Problem& pb, const DofMap& dofs, const FemState& state,
                             const StepSolution& sol, const std::vector<Tangent4>& C,
                             const Eigen::VectorXd* du_fixed, Eigen::VectorXd& delta,
                             const SgCoupling* sg, Eigen::VectorXd& delta_sg) {
  const int np = pb.mesh.gauss_count();
  const int nfixed = static_cast<int>(pb.fixed_dofs.size());
  for (int p = 0; p < np; ++p)
    A_[p] = first_piola_tangent(Mat2::Identity() + sol.dF[p], sol.sigma[p], C[p]);
  if (sg) return solve_second_gradient(pb, dofs, state, sol, du_fixed, delta, *sg, delta_sg);
  split_tangent(tangent_triplets(pb, state.geometry, A_), dofs, nfixed, Kff_, Kfd_);
  Eigen::VectorXd rhs(dofs.free_count), delta_f;
  fill_free_rhs(dofs, sol.residual, rhs);
  return solve_free(dofs, du_fixed, rhs, delta, delta_f);
}

// K_ff δ_f = rhs − K_fd δ_d by SparseLU (COLAMD; the operator is not
// symmetric, newton.hpp), δ_d the prescribed du_fixed (zero without); δ's u
// DOFs from δ_f and δ_d. False with error() set if K_ff is singular.
bool LinearizedSystem::solve_free(const DofMap& dofs, const Eigen::VectorXd* du_fixed,
                                  Eigen::VectorXd& rhs, Eigen::VectorXd& delta,
                                  Eigen::VectorXd& delta_f) {
  Eigen::VectorXd delta_d = Eigen::VectorXd::Zero(Kfd_.cols());
  if (du_fixed) {
    delta_d = *du_fixed;
    rhs -= Kfd_ * delta_d;
  }
  Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(Kff_);
  if (lu.info() != Eigen::Success) {
    error_ = lu.lastErrorMessage();
    return false;
  }
  delta_f = lu.solve(rhs);
  for (std::size_t d = 0; d < dofs.free_index.size(); ++d) {
    const auto i = static_cast<Eigen::Index>(d);
    delta(i) = dofs.free_index[d] >= 0 ? delta_f(dofs.free_index[d]) : delta_d(dofs.fixed_index[d]);
  }
  return true;
}

// The [u | v | λ] system: the extended DOF map (free u DOFs as dofs numbers
// them, then every v and λ DOF), the first-gradient triplets plus K_sg's,
// the same free/fixed split, and the v and λ rows of the second-gradient
// residual on the right-hand side (the u rows are in sol.residual already).
bool LinearizedSystem::solve_second_gradient(const Problem& pb, const DofMap& dofs,
                                             const FemState& state, const StepSolution& sol,
                                             const Eigen::VectorXd* du_fixed,
                                             Eigen::VectorXd& delta, const SgCoupling& sg,
                                             Eigen::VectorXd& delta_sg) {
  const int ndof = pb.mesh.dof_count(), nfixed = static_cast<int>(pb.fixed_dofs.size());
  const int n = sg.layout->dof_count(), nsg = n - ndof;
  DofMap ext;
  ext.free_index.assign(n, -1);
  ext.fixed_index.assign(n, -1);
  for (int d = 0; d < ndof; ++d) {
    ext.free_index[d] = dofs.free_index[d];
    ext.fixed_index[d] = dofs.fixed_index[d];
  }
  for (int d = ndof; d < n; ++d) ext.free_index[d] = dofs.free_count + (d - ndof);
  ext.free_count = dofs.free_count + nsg;

  std::vector<Triplet> t = tangent_triplets(pb, state.geometry, A_);
  for (int k = 0; k < sg.K->outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator x(*sg.K, k); x; ++x)
      t.emplace_back(x.row(), x.col(), x.value());
  split_tangent(t, ext, nfixed, Kff_, Kfd_);

  const Eigen::VectorXd r_sg = sg.residual(sol.du, sol.dsg);
  Eigen::VectorXd rhs(ext.free_count), delta_f;
  fill_free_rhs(dofs, sol.residual, rhs);
  for (int d = ndof; d < n; ++d) rhs(ext.free_index[d]) = -r_sg(d);
  if (!solve_free(dofs, du_fixed, rhs, delta, delta_f)) return false;
  delta_sg = delta_f.tail(nsg);
  return true;
}

}  // namespace femxdem::fem::newton
