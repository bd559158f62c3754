// The integration pass vectorised: the reference loop (step.cpp,
// integrate_scalar) disc by disc with its branches as selects, compiled once
// per instruction set (see forces_batched.cpp) with -ffp-contract=off. No sum
// crosses discs; the largest displacement is a maximum, whose value does not
// depend on the order it is taken in; so the result is the reference's, bit
// for bit.
#include <Eigen/Dense>
#include <cfloat>
#include <cmath>

#include "dem/integrate.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__EMSCRIPTEN__)
#define FEMXDEM_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FEMXDEM_CLONES
#endif

namespace femxdem::dem {
namespace {

struct IntegrateArgs {
  std::size_t n;
  double* sx;
  double* sy;
  double* vx;
  double* vy;
  double* omega;
  double* dtheta;
  double* theta;
  const double* fx;
  const double* fy;
  const double* torque;
  const double* inv_mass;
  const double* inv_inertia;
  const double* ref_sx;
  const double* ref_sy;
  double dt, damping, spin;
  double g00, g01, g10, g11;  // h_new⁻¹
  double h00, h01, h10, h11;  // h_new
};

FEMXDEM_CLONES IntegrationPass integrate_pass(const IntegrateArgs& a) {
  double* __restrict px = a.sx;
  double* __restrict py = a.sy;
  double* __restrict pvx = a.vx;
  double* __restrict pvy = a.vy;
  double* __restrict pw = a.omega;
  double* __restrict pdth = a.dtheta;
  double* __restrict pth = a.theta;
  const double* __restrict pfx = a.fx;
  const double* __restrict pfy = a.fy;
  const double* __restrict ptq = a.torque;
  const double* __restrict pim = a.inv_mass;
  const double* __restrict pii = a.inv_inertia;
  const double* __restrict ref_sx = a.ref_sx;
  const double* __restrict ref_sy = a.ref_sy;
  const double dt = a.dt, damping = a.damping, spin = a.spin;
  const double g00 = a.g00, g01 = a.g01, g10 = a.g10, g11 = a.g11;
  const double h00 = a.h00, h01 = a.h01, h10 = a.h10, h11 = a.h11;
  double max_d2 = 0;
  int bad = 0;
#pragma omp simd reduction(max : max_d2) reduction(| : bad)
  for (std::size_t i = 0; i < a.n; ++i) {
    double vx = pvx[i], vy = pvy[i], w = pw[i];
    // sign_of(v) = (v > 0) − (v < 0), as the reference computes it.
    const double sgx = static_cast<double>((vx > 0) - (vx < 0));
    const double sgy = static_cast<double>((vy > 0) - (vy < 0));
    const double sgw = static_cast<double>((w > 0) - (w < 0));
    const double fx = pfx[i] - damping * std::fabs(pfx[i]) * sgx;
    const double fy = pfy[i] - damping * std::fabs(pfy[i]) * sgy;
    const double t = ptq[i] - damping * std::fabs(ptq[i]) * sgw;
    vx += dt * fx * pim[i];
    vy += dt * fy * pim[i];
    w += dt * t * pii[i];
    pvx[i] = vx;
    pvy[i] = vy;
    pw[i] = w;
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
    bad |= std::fabs(sx + sy + w) <= DBL_MAX ? 0 : 1;
  }
  return IntegrationPass{max_d2, bad == 0};
}

}  // namespace

IntegrationPass integrate_batched(const VeModel& model, VeState& st, const Mat2& h_new,
                                  double spin) {
  DiscArrays& d = st.discs;
  // The cell's inverse outside the clones: the same code as the reference's.
  const Mat2 g = h_new.inverse();
  const IntegrateArgs args{d.size(),
                           d.sx.data(),
                           d.sy.data(),
                           d.vx.data(),
                           d.vy.data(),
                           d.omega.data(),
                           d.dtheta.data(),
                           d.theta.data(),
                           d.fx.data(),
                           d.fy.data(),
                           d.torque.data(),
                           d.inv_mass.data(),
                           d.inv_inertia.data(),
                           st.neighbor_ref.sx.data(),
                           st.neighbor_ref.sy.data(),
                           model.dt,
                           model.damping,
                           spin,
                           g(0, 0),
                           g(0, 1),
                           g(1, 0),
                           g(1, 1),
                           h_new(0, 0),
                           h_new(0, 1),
                           h_new(1, 0),
                           h_new(1, 1)};
  return integrate_pass(args);
}

}  // namespace femxdem::dem
