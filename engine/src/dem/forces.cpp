// Contact detection over the neighbour list and force accumulation: the hot
// loop of the DEM, here in its one-pass reference form (the batched form,
// forces_batched.cpp, gives the same bits faster). Specialised at compile
// time on what the scene models, so switched-off rolling resistance and bonds
// cost nothing.
#include "dem/forces.hpp"

#include <cmath>
#include <sstream>

#include "femxdem/dem/kernel.hpp"
#include "femxdem/error.hpp"

namespace femxdem::dem {
namespace {

template <bool Rolling, bool Bonds>
void accumulate_forces(const VeModel& model, VeState& st, bool with_increments, StressSums sums) {
  DiscArrays& d = st.discs;
  ContactArrays& c = st.contacts;
  BondArrays& b = st.bonds;
  const std::size_t n = d.size();
  // Raw restrict pointers: the vectors cannot alias each other, and saying
  // so lets the compiler keep their addresses in registers.
  const double* __restrict sx = d.sx.data();
  const double* __restrict sy = d.sy.data();
  const double* __restrict rad = d.r.data();
  const double* __restrict dtheta = d.dtheta.data();
  double* __restrict fx = d.fx.data();
  double* __restrict fy = d.fy.data();
  double* __restrict torque = d.torque.data();
  const std::int32_t* __restrict ci = c.i.data();
  const std::int32_t* __restrict cj = c.j.data();
  const std::int32_t* __restrict shx = c.shx.data();
  const std::int32_t* __restrict shy = c.shy.data();
  std::int32_t* __restrict cbond = c.bond.data();
  std::uint8_t* __restrict active = c.active.data();
  double* __restrict cft = c.ft.data();
  double* __restrict cm = c.m.data();
  double* __restrict cfn = c.fn.data();
  double* __restrict cbx = c.bx.data();
  double* __restrict cby = c.by.data();
  const double* __restrict pstar = b.pstar.data();
  for (std::size_t i = 0; i < n; ++i) fx[i] = fy[i] = torque[i] = 0.0;

  const double h00 = st.h(0, 0), h01 = st.h(0, 1), h10 = st.h(1, 0), h11 = st.h(1, 1);
  const ContactParams& p = model.contact;
  const double strength_scale = p.strength_scale;
  const double overlap_limit = model.max_overlap_ratio;
  double sxx = 0, sxy = 0, syx = 0, syy = 0, kxx = 0, kyy = 0, kxy = 0;
  std::int64_t runaway = -1;

  const std::size_t nc = c.size();
  for (std::size_t k = 0; k < nc; ++k) {
    const std::int32_t i = ci[k], j = cj[k];
    const double dsx = sx[j] + shx[k] - sx[i];
    const double dsy = sy[j] + shy[k] - sy[i];
    const double bx = h00 * dsx + h01 * dsy;
    const double by = h10 * dsx + h11 * dsy;
    const double dbx = bx - cbx[k], dby = by - cby[k];
    cbx[k] = bx;
    cby[k] = by;
    const double ri = rad[i], rj = rad[j];
    const double rsum = ri + rj;
    const double dist2 = bx * bx + by * by;
    const std::int32_t bond = Bonds ? cbond[k] : -1;
    if (bond < 0 && dist2 >= rsum * rsum) {
      if (active[k]) {
        active[k] = 0;
        cft[k] = cm[k] = cfn[k] = 0.0;
      }
      continue;
    }
    const double dist = std::sqrt(dist2);
    const double inv = 1.0 / dist;
    const double nx = bx * inv, ny = by * inv;
    const double overlap = rsum - dist;
    if (overlap > overlap_limit * (ri < rj ? ri : rj)) runaway = static_cast<std::int64_t>(k);
    // Lever arms to the middle of the overlap: with them a rigid rotation of
    // the pair produces exactly zero tangential slip.
    const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
    double dut = 0.0, dtheta_r = 0.0;
    if (with_increments && active[k]) {
      dut = (nx * dby - ny * dbx) - (ai * dtheta[i] + aj * dtheta[j]);
      if constexpr (Rolling) dtheta_r = dtheta[j] - dtheta[i];
    }
    ContactHistory hist{cft[k], cm[k]};
    const double strength = bond >= 0 ? pstar[bond] * strength_scale : -1.0;
    const ContactOutcome out = contact_update<Rolling>(p, overlap, dut, dtheta_r, strength, hist);
    if constexpr (Bonds) {
      if (out.broke) {
        b.broken[static_cast<std::size_t>(bond)] = 1;
        b.broken_step[static_cast<std::size_t>(bond)] = static_cast<std::int32_t>(st.step);
        cbond[k] = -1;
        if (overlap <= 0) {
          active[k] = 0;
          cft[k] = cm[k] = cfn[k] = 0.0;
          continue;
        }
      }
    }
    active[k] = 1;
    cft[k] = hist.ft;
    cm[k] = hist.m;
    cfn[k] = out.fn;
    // Force on i: −fn·n + ft·t with t = (−ny, nx); j gets the opposite.
    const double fix = -out.fn * nx - hist.ft * ny;
    const double fiy = -out.fn * ny + hist.ft * nx;
    fx[i] += fix;
    fy[i] += fiy;
    fx[j] -= fix;
    fy[j] -= fiy;
    torque[i] += ai * hist.ft + hist.m;
    torque[j] += aj * hist.ft - hist.m;
    sxx += fix * bx;
    sxy += fix * by;
    syx += fiy * bx;
    syy += fiy * by;
    kxx += nx * nx * bx * bx;
    kyy += ny * ny * by * by;
    kxy += nx * nx * by * by;
  }

  if (runaway >= 0) {
    const auto k = static_cast<std::size_t>(runaway);
    std::ostringstream msg;
    msg << "runaway overlap at DEM step " << st.step << ": contact " << k << " between discs "
        << c.i[k] << " and " << c.j[k] << " overlaps by more than " << overlap_limit
        << " of the smaller radius (time step too large or loading too fast)";
    throw SimulationError(msg.str());
  }
  // The reference sums them always (its speed is not the point); only what it
  // stores follows `sums`, so both kernels leave the same state.
  if (sums == StressSums::Skip) return;
  const double inv_area = 1.0 / st.area();
  // Love–Weber: σ = (1/A) Σ F_i ⊗ ℓ with F_i the force on i and ℓ from i to j;
  // compression comes out negative (tension-positive convention).
  st.stress << sxx * inv_area, sxy * inv_area, syx * inv_area, syy * inv_area;
  st.affine_stiffness << p.kn * kxx * inv_area, p.kn * kxy * inv_area, 0.0, p.kn * kyy * inv_area;
}

}  // namespace

void compute_forces(const VeModel& model, VeState& state, bool with_increments, StressSums sums) {
  if (force_kernel() == ForceKernel::Batched && batched_law_covers(model.contact))
    compute_forces_batched(model, state, with_increments, sums);
  else
    compute_forces_scalar(model, state, with_increments, sums);
}

void compute_forces_scalar(const VeModel& model, VeState& state, bool with_increments,
                           StressSums sums) {
  const bool rolling = model.contact.rolling, bonds = model.contact.bonds;
  if (rolling && bonds)
    accumulate_forces<true, true>(model, state, with_increments, sums);
  else if (rolling)
    accumulate_forces<true, false>(model, state, with_increments, sums);
  else if (bonds)
    accumulate_forces<false, true>(model, state, with_increments, sums);
  else
    accumulate_forces<false, false>(model, state, with_increments, sums);
}

}  // namespace femxdem::dem
