#pragma once
// A macro boundary-value problem (what does not change during a run) and the
// mutable state of its solution (MuJoCo's model/data split).
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "femxdem/fem/kinematics.hpp"
#include "femxdem/fem/mesh.hpp"
#include "femxdem/fem/second_gradient.hpp"

namespace femxdem::fem {

// The local second-gradient part of a problem (docs/second-gradient.md): its
// [u | v | λ] numbering and K_sg on x0, built once per run
// (make_second_gradient_part). Linear, so nothing in it changes.
struct SecondGradientPart {
  double modulus = 0;  // D [N]
  SgLayout layout;
  Eigen::SparseMatrix<double> K;
};
SecondGradientPart make_second_gradient_part(const Mesh& mesh, double modulus);

struct Problem {
  Mesh mesh;
  // DOFs with prescribed displacement (sorted, unique). Their increments are
  // given per step; every other DOF is free.
  std::vector<int> fixed_dofs;
  // Boundary edges loaded by a follower pressure on the current
  // configuration, in counter-clockwise order (outward normal (dy, −dx)).
  std::vector<Edge3> pressure_edges;
  double pressure = 0;  // [Pa], compression positive (traction −p·n), constant
  // Optional body force per unit volume of Ω_n at x_n, fixed within a step
  // (a dead load for manufactured-solution tests; 3×3 Gauss rule).
  std::function<Vec2(const Vec2&)> body_force;
  // Gauss points handed to the material as weak (imperfection), [points].
  std::vector<std::uint8_t> weak_points;
  // Optional (macro.regularisation "second_gradient"): the second-gradient
  // part. Shared: a problem is copied with its run and K_sg does not change.
  std::shared_ptr<const SecondGradientPart> second_gradient;
};

// The material-point descriptions the solver gives Material::allocate.
std::vector<PointInfo> point_infos(const Problem& problem);

// Index of every DOF among the free DOFs (−1 for fixed), and the count.
struct DofMap {
  std::vector<int> free_index;   // [dofs] position among free DOFs or −1
  std::vector<int> fixed_index;  // [dofs] position among fixed DOFs or −1
  int free_count = 0;
};
DofMap make_dof_map(const Problem& problem);

struct FemState {
  int step = 0;                   // converged steps so far
  std::vector<Vec2> x;            // [nodes] committed coordinates x_n [m]
  Eigen::VectorXd u;              // [dofs] total displacement since x0 [m]
  Eigen::VectorXd du_last;        // [dofs] displacement increment of the last step
  std::vector<Mat2> sigma;        // [points] committed Cauchy stress [Pa]
  std::vector<Mat2> dF_last;      // [points] ΔF of the last step (on its x_n)
  std::vector<Mat2> dsigma_last;  // [points] stress change over the last step
  // [dofs] f_int − f_ext at the committed state (reactions on fixed DOFs),
  // with the second gradient's u rows if the problem has that part.
  Eigen::VectorXd residual;
  // With Problem::second_gradient: the committed [v | λ] (SgLayout order
  // without its u block; the u block is `u`); empty otherwise.
  Eigen::VectorXd sg;
  PointGeometrySet geometry;  // geometry of x_n, recomputed at each commit
};

// Initial state: x = x0, zero displacement, the material's initial stress
// (allocates the material).
FemState make_fem_state(const Problem& problem, Material& material);

}  // namespace femxdem::fem
