#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

void DiscArrays::resize(std::size_t n) {
  for (auto* v : {&sx, &sy, &vx, &vy, &omega, &theta, &dtheta, &r, &inv_mass, &inv_inertia, &fx,
                  &fy, &torque}) {
    v->resize(n, 0.0);
  }
  cluster.resize(n, -1);
}

void BondArrays::push(std::int32_t a, std::int32_t b, double p, bool is_strong) {
  i.push_back(a);
  j.push_back(b);
  pstar.push_back(p);
  strong.push_back(is_strong ? 1 : 0);
  broken.push_back(0);
  broken_step.push_back(-1);
}

void ContactArrays::resize(std::size_t n) {
  for (auto* v : {&i, &j, &shx, &shy, &bond}) v->resize(n, 0);
  active.resize(n, 0);
  for (auto* v : {&ft, &m, &fn, &bx, &by}) v->resize(n, 0.0);
}

}  // namespace femxdem::dem
