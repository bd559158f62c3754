// Time integration of a VE: explicit leapfrog for the fluctuating motion on
// top of the affine motion of the periodic cell, with Cundall's local damping.
#include "femxdem/dem/step.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem/forces.hpp"
#include "dem/integrate.hpp"
#include "femxdem/dem/kernel.hpp"
#include "femxdem/error.hpp"

namespace femxdem::dem {
namespace {

inline double sign_of(double v) {
  return static_cast<double>((v > 0) - (v < 0));
}

[[noreturn]] void report_non_finite(const VeState& st, std::size_t i) {
  std::ostringstream msg;
  msg << "non-finite state at DEM step " << st.step << ": disc " << i << " (force "
      << st.discs.fx[i] << ", " << st.discs.fy[i] << "; velocity " << st.discs.vx[i] << ", "
      << st.discs.vy[i] << ")";
  throw SimulationError(msg.str());
}

// The list stays valid while no pair can have closed the skin: relative
// motion is bounded by twice the largest fluctuating displacement since the
// build plus the affine stretch of the longest listed branch (2·r_max + skin).
bool skin_exhausted(const VeModel& model, const VeState& st, double max_displacement2) {
  const NeighborReference& ref = st.neighbor_ref;
  const double stretch = (st.h * ref.h.inverse() - Mat2::Identity()).norm();
  return 2.0 * std::sqrt(max_displacement2) + stretch * (2.0 * model.r_max + ref.skin) >= ref.skin;
}

double max_displacement2_since_build(const VeState& st) {
  const NeighborReference& ref = st.neighbor_ref;
  const double h00 = st.h(0, 0), h01 = st.h(0, 1), h10 = st.h(1, 0), h11 = st.h(1, 1);
  double max_d2 = 0;
  for (std::size_t i = 0; i < st.discs.size(); ++i) {
    const double dsx = st.discs.sx[i] - ref.sx[i], dsy = st.discs.sy[i] - ref.sy[i];
    const double ux = h00 * dsx + h01 * dsy, uy = h10 * dsx + h11 * dsy;
    max_d2 = std::max(max_d2, ux * ux + uy * uy);
  }
  return max_d2;
}

bool neighbor_list_expired(const VeModel& model, const VeState& st) {
  if (st.neighbor_ref.sx.size() != st.discs.size()) return true;
  return skin_exhausted(model, st, max_displacement2_since_build(st));
}

}  // namespace

IntegrationPass integrate_scalar(const VeModel& model, VeState& st, const Mat2& h_new,
                                 double spin) {
  DiscArrays& d = st.discs;
  const double dt = model.dt, damping = model.damping;
  double* __restrict px = d.sx.data();
  double* __restrict py = d.sy.data();
  double* __restrict pvx = d.vx.data();
  double* __restrict pvy = d.vy.data();
  double* __restrict pw = d.omega.data();
  double* __restrict pdth = d.dtheta.data();
  double* __restrict pth = d.theta.data();
  const double* __restrict pfx = d.fx.data();
  const double* __restrict pfy = d.fy.data();
  const double* __restrict ptq = d.torque.data();
  const double* __restrict pim = d.inv_mass.data();
  const double* __restrict pii = d.inv_inertia.data();
  const Mat2 g = h_new.inverse();
  const double g00 = g(0, 0), g01 = g(0, 1), g10 = g(1, 0), g11 = g(1, 1);
  const double h00 = h_new(0, 0), h01 = h_new(0, 1), h10 = h_new(1, 0), h11 = h_new(1, 1);
  const double* __restrict ref_sx = st.neighbor_ref.sx.data();
  const double* __restrict ref_sy = st.neighbor_ref.sy.data();
  double max_d2 = 0;
  bool finite = true;
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i) {
    double vx = pvx[i], vy = pvy[i], w = pw[i];
    const double fx = pfx[i] - damping * std::fabs(pfx[i]) * sign_of(vx);
    const double fy = pfy[i] - damping * std::fabs(pfy[i]) * sign_of(vy);
    const double t = ptq[i] - damping * std::fabs(ptq[i]) * sign_of(w);
    vx += dt * fx * pim[i];
    vy += dt * fy * pim[i];
    w += dt * t * pii[i];
    pvx[i] = vx;
    pvy[i] = vy;
    pw[i] = w;
    // x_new = E·x + dt·v, hence s_new = s + dt·h_new⁻¹·v.
    const double sx = px[i] + dt * (g00 * vx + g01 * vy);
    const double sy = py[i] + dt * (g10 * vx + g11 * vy);
    px[i] = sx;
    py[i] = sy;
    const double dsx = sx - ref_sx[i], dsy = sy - ref_sy[i];
    const double ux = h00 * dsx + h01 * dsy, uy = h10 * dsx + h11 * dsy;
    const double d2 = ux * ux + uy * uy;
    max_d2 = d2 > max_d2 ? d2 : max_d2;
    const double dth = dt * w + spin;
    pdth[i] = dth;
    pth[i] += dth;
    finite &= std::isfinite(sx + sy + w);
  }
  return IntegrationPass{max_d2, finite};
}

void ve_evaluate_forces(const VeModel& model, VeState& state) {
  // Evaluated on a copy: the force pass also updates the increment bases
  // (branch vectors), limits and bonds, and observing a run must not change it.
  VeState probe = state;
  if (neighbor_list_expired(model, probe)) {
    VeWorkspace ws;
    rebuild_neighbors(model, probe, ws);
  }
  compute_forces(model, probe, false);
  state.discs.fx = probe.discs.fx;
  state.discs.fy = probe.discs.fy;
  state.discs.torque = probe.discs.torque;
  state.stress = probe.stress;
  state.affine_stiffness = probe.affine_stiffness;
  if (probe.contacts.size() == state.contacts.size()) {
    for (std::size_t k = 0; k < state.contacts.size(); ++k) {
      if (state.contacts.active[k] && probe.contacts.active[k])
        state.contacts.fn[k] = probe.contacts.fn[k];
    }
  }
}

void ve_step(const VeModel& model, VeState& st, VeWorkspace& ws, const CellMotion& motion,
             StressSums sums) {
  // A state that never had a list (new, loaded, resized) gets one; after
  // that the list is checked at the end of each step, in the same pass that
  // moves the discs.
  if (st.neighbor_ref.sx.size() != st.discs.size()) rebuild_neighbors(model, st, ws);
  compute_forces(model, st, true, sums);

  const Mat2 h_new = motion.E * st.h;
  const IntegrationPass pass = force_kernel() == ForceKernel::Batched
                                   ? integrate_batched(model, st, h_new, motion.spin)
                                   : integrate_scalar(model, st, h_new, motion.spin);
  const DiscArrays& d = st.discs;
  const std::size_t n = d.size();
  const double max_d2 = pass.max_displacement2;
  const bool finite = pass.finite;
  st.h = h_new;
  ++st.step;
  if (!finite) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(d.sx[i] + d.sy[i] + d.omega[i])) report_non_finite(st, i);
    }
  }
  if (skin_exhausted(model, st, max_d2)) rebuild_neighbors(model, st, ws);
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

}  // namespace femxdem::dem
