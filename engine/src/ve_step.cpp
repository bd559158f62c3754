// Time integration of a VE: explicit leapfrog for the fluctuating motion on
// top of the affine motion of the periodic cell, with Cundall's local damping.
#include "femxdem/ve_step.hpp"

#include <cmath>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/ve_forces.hpp"

namespace femxdem {
namespace {

inline double sign_of(double v) { return static_cast<double>((v > 0) - (v < 0)); }

[[noreturn]] void report_non_finite(const VeState& st, std::size_t i) {
  std::ostringstream msg;
  msg << "non-finite state at DEM step " << st.step << ": disc " << i << " (force "
      << st.discs.fx[i] << ", " << st.discs.fy[i] << "; velocity " << st.discs.vx[i] << ", "
      << st.discs.vy[i] << ")";
  throw SimulationError(msg.str());
}

// The list stays valid while no pair can have closed the skin: relative
// motion is bounded by twice the largest fluctuating displacement plus the
// affine stretch of the longest listed branch vector (2·r_max + skin).
bool neighbor_list_expired(const VeModel& model, const VeState& st) {
  const NeighborReference& ref = st.neighbor_ref;
  if (ref.sx.size() != st.discs.size()) return true;
  const double h00 = st.h(0, 0), h01 = st.h(0, 1), h10 = st.h(1, 0), h11 = st.h(1, 1);
  double max_d2 = 0;
  for (std::size_t i = 0; i < st.discs.size(); ++i) {
    const double dsx = st.discs.sx[i] - ref.sx[i], dsy = st.discs.sy[i] - ref.sy[i];
    const double ux = h00 * dsx + h01 * dsy, uy = h10 * dsx + h11 * dsy;
    const double d2 = ux * ux + uy * uy;
    max_d2 = d2 > max_d2 ? d2 : max_d2;
  }
  const double stretch = (st.h * ref.h.inverse() - Mat2::Identity()).norm();
  return 2.0 * std::sqrt(max_d2) + stretch * (2.0 * model.r_max + ref.skin) >= ref.skin;
}

}  // namespace

void ve_evaluate_forces(const VeModel& model, VeState& state) {
  if (neighbor_list_expired(model, state)) {
    VeWorkspace ws;
    rebuild_neighbors(model, state, ws);
  }
  compute_forces(model, state, false);
}

void ve_step(const VeModel& model, VeState& st, VeWorkspace& ws, const CellMotion& motion) {
  if (neighbor_list_expired(model, st)) rebuild_neighbors(model, st, ws);
  compute_forces(model, st, true);

  DiscArrays& d = st.discs;
  const double dt = model.dt, damping = model.damping;
  const Mat2 h_new = motion.E * st.h;
  const Mat2 g = h_new.inverse();
  const double g00 = g(0, 0), g01 = g(0, 1), g10 = g(1, 0), g11 = g(1, 1);
  bool finite = true;
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i) {
    double vx = d.vx[i], vy = d.vy[i], w = d.omega[i];
    const double fx = d.fx[i] - damping * std::fabs(d.fx[i]) * sign_of(vx);
    const double fy = d.fy[i] - damping * std::fabs(d.fy[i]) * sign_of(vy);
    const double t = d.torque[i] - damping * std::fabs(d.torque[i]) * sign_of(w);
    vx += dt * fx * d.inv_mass[i];
    vy += dt * fy * d.inv_mass[i];
    w += dt * t * d.inv_inertia[i];
    d.vx[i] = vx;
    d.vy[i] = vy;
    d.omega[i] = w;
    // x_new = E·x + dt·v, hence s_new = s + dt·h_new⁻¹·v.
    d.sx[i] += dt * (g00 * vx + g01 * vy);
    d.sy[i] += dt * (g10 * vx + g11 * vy);
    const double dth = dt * w + motion.spin;
    d.dtheta[i] = dth;
    d.theta[i] += dth;
    finite &= std::isfinite(d.sx[i] + d.sy[i] + w);
  }
  st.h = h_new;
  ++st.step;
  if (!finite) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(d.sx[i] + d.sy[i] + d.omega[i])) report_non_finite(st, i);
    }
  }
}

double unbalanced_force_ratio(const VeState& st) {
  const DiscArrays& d = st.discs;
  double sum_f = 0;
  for (std::size_t i = 0; i < d.size(); ++i) sum_f += std::hypot(d.fx[i], d.fy[i]);
  double sum_c = 0;
  std::size_t nc = 0;
  for (std::size_t k = 0; k < st.contacts.size(); ++k) {
    if (!st.contacts.active[k]) continue;
    sum_c += std::fabs(st.contacts.fn[k]);
    ++nc;
  }
  if (nc == 0 || sum_c == 0) return 0.0;
  return (sum_f / static_cast<double>(d.size())) / (sum_c / static_cast<double>(nc));
}

}  // namespace femxdem
