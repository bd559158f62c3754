#include "femxdem/fem/problem.hpp"

#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"

namespace femxdem::fem {

std::vector<PointInfo> point_infos(const Problem& problem) {
  const int n = problem.mesh.gauss_count();
  if (!problem.weak_points.empty() && static_cast<int>(problem.weak_points.size()) != n)
    throw InputError("problem weak_points must be empty or have one entry per Gauss point");
  const PointGeometrySet g = point_geometry(problem.mesh, problem.mesh.x0);
  std::vector<PointInfo> info(n);
  for (int p = 0; p < n; ++p) {
    info[p].element = p / 4;
    info[p].gp = p % 4;
    info[p].x0 = g.x[p];
    info[p].weak = !problem.weak_points.empty() && problem.weak_points[p] != 0;
  }
  return info;
}

DofMap make_dof_map(const Problem& problem) {
  const int ndof = problem.mesh.dof_count();
  DofMap m;
  m.free_index.assign(ndof, -1);
  m.fixed_index.assign(ndof, -1);
  int previous = -1;
  for (std::size_t k = 0; k < problem.fixed_dofs.size(); ++k) {
    const int d = problem.fixed_dofs[k];
    if (d < 0 || d >= ndof || d <= previous)
      throw InputError("problem fixed_dofs must be sorted, unique and in [0, dofs)");
    previous = d;
    m.fixed_index[d] = static_cast<int>(k);
  }
  for (int d = 0; d < ndof; ++d)
    if (m.fixed_index[d] < 0) m.free_index[d] = m.free_count++;
  return m;
}

FemState make_fem_state(const Problem& problem, Material& material) {
  FemState s;
  const int np = problem.mesh.gauss_count(), ndof = problem.mesh.dof_count();
  material.allocate(point_infos(problem));
  s.x = problem.mesh.x0;
  s.u = Eigen::VectorXd::Zero(ndof);
  s.du_last = Eigen::VectorXd::Zero(ndof);
  s.sigma.resize(np);
  material.committed_stress(s.sigma);
  s.dF_last.assign(np, Mat2::Zero());
  s.dsigma_last.assign(np, Mat2::Zero());
  s.geometry = point_geometry(problem.mesh, s.x);
  s.residual = residual_at_committed(problem, s);
  // v = 0 and λ = 0: the second gradient's share of the residual is zero.
  if (problem.second_gradient) {
    const SgLayout& l = problem.second_gradient->layout;
    s.sg = Eigen::VectorXd::Zero(l.dof_count() - l.v_offset());
  }
  return s;
}

SecondGradientPart make_second_gradient_part(const Mesh& mesh, double modulus) {
  if (!(modulus > 0))
    throw InputError("macro.second_gradient.modulus must be > 0, got " + std::to_string(modulus));
  SecondGradientPart part;
  part.modulus = modulus;
  part.layout = make_sg_layout(mesh);
  part.K = second_gradient_matrix(mesh, part.layout, modulus);
  return part;
}

}  // namespace femxdem::fem
