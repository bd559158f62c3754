// Contact detection over the neighbour list and force accumulation: the hot
// loop of the DEM. Specialised at compile time on what the scene models, so
// switched-off rolling resistance and bonds cost nothing.
#include <cmath>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/ve_forces.hpp"

namespace femxdem {
namespace {

template <bool Rolling, bool Bonds>
void accumulate_forces(const VeModel& model, VeState& st, bool with_increments) {
  DiscArrays& d = st.discs;
  ContactArrays& c = st.contacts;
  BondArrays& b = st.bonds;
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i) d.fx[i] = d.fy[i] = d.torque[i] = 0.0;

  const double h00 = st.h(0, 0), h01 = st.h(0, 1), h10 = st.h(1, 0), h11 = st.h(1, 1);
  const ContactParams& p = model.contact;
  const double strength_scale = p.strength_scale;
  const double overlap_limit = model.max_overlap_ratio;
  double sxx = 0, sxy = 0, syx = 0, syy = 0, kxx = 0, kyy = 0, kxy = 0;
  std::int64_t runaway = -1;

  const std::size_t nc = c.size();
  for (std::size_t k = 0; k < nc; ++k) {
    const std::int32_t i = c.i[k], j = c.j[k];
    const double dsx = d.sx[j] + c.shx[k] - d.sx[i];
    const double dsy = d.sy[j] + c.shy[k] - d.sy[i];
    const double bx = h00 * dsx + h01 * dsy;
    const double by = h10 * dsx + h11 * dsy;
    const double dbx = bx - c.bx[k], dby = by - c.by[k];
    c.bx[k] = bx;
    c.by[k] = by;
    const double ri = d.r[i], rj = d.r[j];
    const double rsum = ri + rj;
    const double dist2 = bx * bx + by * by;
    const std::int32_t bond = Bonds ? c.bond[k] : -1;
    if (bond < 0 && dist2 >= rsum * rsum) {
      if (c.active[k]) {
        c.active[k] = 0;
        c.ft[k] = c.m[k] = c.fn[k] = 0.0;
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
    if (with_increments && c.active[k]) {
      dut = (nx * dby - ny * dbx) - (ai * d.dtheta[i] + aj * d.dtheta[j]);
      if constexpr (Rolling) dtheta_r = d.dtheta[j] - d.dtheta[i];
    }
    ContactHistory hist{c.ft[k], c.m[k]};
    const double strength = bond >= 0 ? b.pstar[bond] * strength_scale : -1.0;
    const ContactOutcome out = contact_update<Rolling>(p, overlap, dut, dtheta_r, strength, hist);
    if constexpr (Bonds) {
      if (out.broke) {
        b.broken[bond] = 1;
        b.broken_step[bond] = static_cast<std::int32_t>(st.step);
        c.bond[k] = -1;
        if (overlap <= 0) {
          c.active[k] = 0;
          c.ft[k] = c.m[k] = c.fn[k] = 0.0;
          continue;
        }
      }
    }
    c.active[k] = 1;
    c.ft[k] = hist.ft;
    c.m[k] = hist.m;
    c.fn[k] = out.fn;
    // Force on i: −fn·n + ft·t with t = (−ny, nx); j gets the opposite.
    const double fix = -out.fn * nx - hist.ft * ny;
    const double fiy = -out.fn * ny + hist.ft * nx;
    d.fx[i] += fix;
    d.fy[i] += fiy;
    d.fx[j] -= fix;
    d.fy[j] -= fiy;
    d.torque[i] += ai * hist.ft + hist.m;
    d.torque[j] += aj * hist.ft - hist.m;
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
  const double inv_area = 1.0 / st.area();
  // Love–Weber: σ = (1/A) Σ F_i ⊗ ℓ with F_i the force on i and ℓ from i to j;
  // compression comes out negative (tension-positive convention).
  st.stress << sxx * inv_area, sxy * inv_area, syx * inv_area, syy * inv_area;
  st.affine_stiffness << p.kn * kxx * inv_area, p.kn * kxy * inv_area, 0.0, p.kn * kyy * inv_area;
}

}  // namespace

void compute_forces(const VeModel& model, VeState& state, bool with_increments) {
  const bool rolling = model.contact.rolling, bonds = model.contact.bonds;
  if (rolling && bonds) accumulate_forces<true, true>(model, state, with_increments);
  else if (rolling) accumulate_forces<true, false>(model, state, with_increments);
  else if (bonds) accumulate_forces<false, true>(model, state, with_increments);
  else accumulate_forces<false, false>(model, state, with_increments);
}

}  // namespace femxdem
