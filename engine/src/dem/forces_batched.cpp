// The pair-force loop in three passes, bit-identical to the one-pass
// reference (forces.cpp) and several times faster:
//   1. gather  (scalar): each pair's disc data into contiguous per-pair rows;
//   2. law     (vector): geometry, contact law and failure criterion for every
//              pair at once, branch-free (a switched-off pair is a select, not
//              a jump), so the compiler vectorises it, square root and
//              division included;
//   3. scatter (scalar): forces to discs and the stress sums in pair order,
//              exactly as the reference adds them.
// Only the order of additions can change a floating-point result; the
// additions that meet across pairs all happen in pass 3, in the reference's
// order, and every per-pair operation is the reference's expression. This file
// is compiled with -ffp-contract=off (no fused multiply-add: the baseline
// reference has none), -fno-math-errno (so sqrt vectorises; dist² ≥ 0) and
// -fno-trapping-math (so a division in a lane whose result is not selected may
// be computed; no FP exception is trapped anywhere in femxdem). None of these
// changes a computed value.
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "dem/forces.hpp"
#include "femxdem/error.hpp"

// One clone of each hot function per instruction set, chosen when the program
// loads (GCC's ifunc). Elsewhere (the browser build, other compilers) the
// plain function is compiled for the target as given.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__EMSCRIPTEN__)
#define FEMXDEM_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#define FEMXDEM_INLINE inline __attribute__((always_inline))
#else
#define FEMXDEM_CLONES
#define FEMXDEM_INLINE inline
#endif

namespace femxdem::dem {
namespace {

// Per-pair rows of the batched passes, one contiguous array each.
enum Row : int {
  // gathered (pass 1)
  kStrength,  // p*·ā·σ3 of an intact bond, −1 without one
  kBonded,    // 1 if the pair has an intact bond (the touch test's "bond ≥ 0")
  kActive,    // the pair's active flag before this step
  // produced (pass 2)
  kFix,
  kFiy,
  kTi,
  kTj,
  kSxx,
  kSxy,
  kSyx,
  kSyy,
  kKxx,
  kKyy,
  kKxy,
  kCode,  // bit 0: contributes a force; bit 1: the bond broke; bit 2: runaway overlap
  kRows
};

constexpr int kContributes = 1, kBroke = 2, kRunaway = 4;

// The scratch rows of the thread's VE: a VE call runs on one OpenMP thread, so
// a buffer per thread keeps the step free of allocation without widening the
// step's API.
std::vector<double>& scratch_rows(std::size_t pairs) {
  thread_local std::vector<double> rows;
  const std::size_t need = pairs * kRows;
  if (rows.size() < need) rows.resize(need);
  return rows;
}

// |x|^λ for the exponents the batched pass covers, as abs_pow computes them.
template <int Lambda>
FEMXDEM_INLINE double abs_pow_fixed(double x) {
  x = std::fabs(x);
  if constexpr (Lambda == 2) return x * x;
  if constexpr (Lambda == 1) return x;
  if constexpr (Lambda == 3) return x * x * x;
}

struct LawPassArgs {
  std::size_t nc;
  double* rows;  // kRows rows of stride nc
  const double* sx;
  const double* sy;
  const double* r;
  const double* dtheta;
  const std::int32_t* ci;
  const std::int32_t* cj;
  const std::int32_t* shx;
  const std::int32_t* shy;
  double* cbx;
  double* cby;
  double* cft;
  double* cm;
  double* cfn;
  double h00, h01, h10, h11;
  ContactParams p;
  double overlap_limit;
  bool with_increments;
};

// Pass 2 for one law variant: every pair, no branch. Each expression is the
// reference's (forces.cpp accumulate_forces and contact_law.hpp), with the
// reference's `if`s turned into selects over values computed for every pair
// (and `&`, `|` for `&&`, `||`: a short circuit is a branch, which keeps the
// loop from vectorising).
template <bool Rolling, bool Bonds, int Lambda>
FEMXDEM_INLINE void law_pass(const LawPassArgs& a) {
  const std::size_t nc = a.nc;
  double* __restrict R = a.rows;
  const double* __restrict sx = a.sx;
  const double* __restrict sy = a.sy;
  const double* __restrict rad = a.r;
  const double* __restrict dtheta = a.dtheta;
  const std::int32_t* __restrict ci = a.ci;
  const std::int32_t* __restrict cj = a.cj;
  const double* __restrict strength_row = R + kStrength * nc;
  const double* __restrict bonded_row = R + kBonded * nc;
  const double* __restrict active_row = R + kActive * nc;
  double* __restrict ofix = R + kFix * nc;
  double* __restrict ofiy = R + kFiy * nc;
  double* __restrict oti = R + kTi * nc;
  double* __restrict otj = R + kTj * nc;
  double* __restrict osxx = R + kSxx * nc;
  double* __restrict osxy = R + kSxy * nc;
  double* __restrict osyx = R + kSyx * nc;
  double* __restrict osyy = R + kSyy * nc;
  double* __restrict okxx = R + kKxx * nc;
  double* __restrict okyy = R + kKyy * nc;
  double* __restrict okxy = R + kKxy * nc;
  double* __restrict ocode = R + kCode * nc;
  const std::int32_t* __restrict shx = a.shx;
  const std::int32_t* __restrict shy = a.shy;
  double* __restrict cbx = a.cbx;
  double* __restrict cby = a.cby;
  double* __restrict cft = a.cft;
  double* __restrict cm = a.cm;
  double* __restrict cfn = a.cfn;
  const double h00 = a.h00, h01 = a.h01, h10 = a.h10, h11 = a.h11;
  const double kn = a.p.kn, kt = a.p.kt, kr = a.p.kr, mu = a.p.mu, mu_r = a.p.mu_r;
  const double alpha = a.p.alpha, overlap_limit = a.overlap_limit;
  const double inc_on = a.with_increments ? 1.0 : 0.0;
  [[maybe_unused]] const double inf = std::numeric_limits<double>::infinity();
#pragma omp simd
  for (std::size_t k = 0; k < nc; ++k) {
    const std::int32_t i = ci[k], j = cj[k];
    const double dthi = dtheta[i], dthj = dtheta[j];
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
    const bool was_active = active_row[k] != 0.0;
    // The reference's `continue` for an unbonded pair out of touch.
    const bool unbonded = Bonds ? bonded_row[k] == 0.0 : true;
    const bool apart = unbonded & (dist2 >= rsum * rsum);
    const double dist = std::sqrt(dist2);
    const double inv = 1.0 / dist;
    const double nx = bx * inv, ny = by * inv;
    const double overlap = rsum - dist;
    const bool runaway = !apart & (overlap > overlap_limit * (ri < rj ? ri : rj));
    const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
    const bool incremental = (inc_on != 0.0) & was_active;
    // Each arm of a select is computed for every pair: an operation inside
    // an arm is a branch to the compiler.
    const double dut_any = (nx * dby - ny * dbx) - (ai * dthi + aj * dthj);
    const double dut = incremental ? dut_any : 0.0;
    // contact_update: the elastic predictor.
    const double fn = kn * overlap;
    double ft = cft[k] + kt * dut;
    double m = cm[k];
    if constexpr (Rolling) {
      const double dtheta_any = dthj - dthi;
      const double dtheta_r = incremental ? dtheta_any : 0.0;
      m = m + kr * dtheta_r;
    }
    bool intact = false, broke = false;
    if constexpr (Bonds) {
      const double strength = strength_row[k];
      const bool bonded_law = strength >= 0;
      // bond_zeta, for every pair (the selects keep it where it applies).
      const double ft0 = alpha * strength;
      const double m0 = mu_r * strength;
      double zeta = -fn / strength + abs_pow_fixed<Lambda>(ft / ft0) - 1.0;
      if constexpr (Rolling) {
        const double m_pow = abs_pow_fixed<Lambda>(m / m0);
        const double m_term = m0 > 0 ? m_pow : inf;
        const double zeta_m = zeta + m_term;
        zeta = m != 0.0 ? zeta_m : zeta;
      }
      // bond_zeta's ζ = ∞ without strength, as a mask (a select of ∞ would be
      // folded into a select of masks, which GCC cannot vectorise).
      intact = (strength > 0) & (zeta < 0);
      broke = bonded_law & !intact;
    }
    // A pair out of touch, or whose bond broke in tension, carries nothing.
    const bool dead = apart | (broke & (overlap <= 0));
    // apply_friction_limits, for a frictional pair in compression.
    const double ft_max = mu * fn;
    const double ft_limited = std::fabs(ft) > ft_max ? std::copysign(ft_max, ft) : ft;
    double m_limited = 0.0;
    if constexpr (Rolling) {
      const double m_max = mu_r * fn;
      m_limited = std::fabs(m) > m_max ? std::copysign(m_max, m) : m;
    }
    const bool frictional = !intact;
    ft = frictional ? ft_limited : ft;
    m = frictional ? m_limited : m;
    // History: zeroed by death (kept as it was by an inactive pair still apart).
    const bool keep_old = apart & !was_active;
    cft[k] = dead ? (keep_old ? cft[k] : 0.0) : ft;
    cm[k] = dead ? (keep_old ? cm[k] : 0.0) : m;
    cfn[k] = dead ? (keep_old ? cfn[k] : 0.0) : fn;
    // Force on i: −fn·n + ft·t with t = (−ny, nx); j gets the opposite.
    // A pair that carries nothing contributes zeros (pass 3 adds them).
    const double fix = -fn * nx - ft * ny;
    const double fiy = -fn * ny + ft * nx;
    const double ti = ai * ft + m, tj = aj * ft - m;
    const double sxx = fix * bx, sxy = fix * by, syx = fiy * bx, syy = fiy * by;
    const double kxx = nx * nx * bx * bx, kyy = ny * ny * by * by, kxy = nx * nx * by * by;
    ofix[k] = dead ? 0.0 : fix;
    ofiy[k] = dead ? 0.0 : fiy;
    oti[k] = dead ? 0.0 : ti;
    otj[k] = dead ? 0.0 : tj;
    osxx[k] = dead ? 0.0 : sxx;
    osxy[k] = dead ? 0.0 : sxy;
    osyx[k] = dead ? 0.0 : syx;
    osyy[k] = dead ? 0.0 : syy;
    okxx[k] = dead ? 0.0 : kxx;
    okyy[k] = dead ? 0.0 : kyy;
    okxy[k] = dead ? 0.0 : kxy;
    ocode[k] = (dead ? 0.0 : double(kContributes)) + (broke ? double(kBroke) : 0.0) +
               (runaway ? double(kRunaway) : 0.0);
  }
}

// Variant index: rolling · 8 + bonds · 4 + (λ − 1) (λ only with bonds).
FEMXDEM_CLONES void law_pass_dispatch(const LawPassArgs& a, int variant) {
  switch (variant) {
    case 0:
      law_pass<false, false, 1>(a);
      return;
    case 4:
      law_pass<false, true, 1>(a);
      return;
    case 5:
      law_pass<false, true, 2>(a);
      return;
    case 6:
      law_pass<false, true, 3>(a);
      return;
    case 8:
      law_pass<true, false, 1>(a);
      return;
    case 12:
      law_pass<true, true, 1>(a);
      return;
    case 13:
      law_pass<true, true, 2>(a);
      return;
    case 14:
      law_pass<true, true, 3>(a);
      return;
    default:
      return;
  }
}

}  // namespace

bool batched_law_covers(const ContactParams& p) {
  return !p.bonds || p.lambda == 1.0 || p.lambda == 2.0 || p.lambda == 3.0;
}

void compute_forces_batched(const VeModel& model, VeState& st, bool with_increments) {
  DiscArrays& d = st.discs;
  ContactArrays& c = st.contacts;
  BondArrays& b = st.bonds;
  const ContactParams& p = model.contact;
  const std::size_t n = d.size(), nc = c.size();
  std::vector<double>& buffer = scratch_rows(nc);
  double* __restrict R = buffer.data();

  // Pass 1: gather.
  {
    const double* __restrict pstar = b.pstar.data();
    const std::int32_t* __restrict cbond = c.bond.data();
    const std::uint8_t* __restrict active = c.active.data();
    double* __restrict gstrength = R + kStrength * nc;
    double* __restrict gbonded = R + kBonded * nc;
    double* __restrict gactive = R + kActive * nc;
    const double strength_scale = p.strength_scale;
    const bool bonds = p.bonds;
    for (std::size_t k = 0; k < nc; ++k) {
      const std::int32_t bond = bonds ? cbond[k] : -1;
      gstrength[k] = bond >= 0 ? pstar[bond] * strength_scale : -1.0;
      gbonded[k] = bond >= 0 ? 1.0 : 0.0;
      gactive[k] = active[k] ? 1.0 : 0.0;
    }
  }

  // Pass 2: the law, vectorised.
  LawPassArgs args{nc,
                   R,
                   d.sx.data(),
                   d.sy.data(),
                   d.r.data(),
                   d.dtheta.data(),
                   c.i.data(),
                   c.j.data(),
                   c.shx.data(),
                   c.shy.data(),
                   c.bx.data(),
                   c.by.data(),
                   c.ft.data(),
                   c.m.data(),
                   c.fn.data(),
                   st.h(0, 0),
                   st.h(0, 1),
                   st.h(1, 0),
                   st.h(1, 1),
                   p,
                   model.max_overlap_ratio,
                   with_increments};
  const int lambda_code = p.bonds ? static_cast<int>(p.lambda) - 1 : 0;
  law_pass_dispatch(args, (p.rolling ? 8 : 0) + (p.bonds ? 4 : 0) + lambda_code);

  // Pass 3: scatter and sums, in pair order as the reference adds them.
  double* __restrict fx = d.fx.data();
  double* __restrict fy = d.fy.data();
  double* __restrict torque = d.torque.data();
  for (std::size_t i = 0; i < n; ++i) fx[i] = fy[i] = torque[i] = 0.0;
  const std::int32_t* __restrict ci = c.i.data();
  const std::int32_t* __restrict cj = c.j.data();
  std::int32_t* __restrict cbond = c.bond.data();
  std::uint8_t* __restrict active = c.active.data();
  const double* __restrict rfix = R + kFix * nc;
  const double* __restrict rfiy = R + kFiy * nc;
  const double* __restrict rti = R + kTi * nc;
  const double* __restrict rtj = R + kTj * nc;
  const double* __restrict rsxx = R + kSxx * nc;
  const double* __restrict rsxy = R + kSxy * nc;
  const double* __restrict rsyx = R + kSyx * nc;
  const double* __restrict rsyy = R + kSyy * nc;
  const double* __restrict rkxx = R + kKxx * nc;
  const double* __restrict rkyy = R + kKyy * nc;
  const double* __restrict rkxy = R + kKxy * nc;
  const double* __restrict rcode = R + kCode * nc;
  double sxx = 0, sxy = 0, syx = 0, syy = 0, kxx = 0, kyy = 0, kxy = 0;
  std::int64_t runaway = -1;
  // The list is sorted by i, so disc i's resultant is carried in registers
  // over its run of pairs and stored once: the same additions in the same
  // order as the reference's, without a store-to-load chain through memory
  // per pair. A pair that carries nothing adds zeros (pass 2 zeroes them),
  // which leaves every sum's bits as they are: a sum that starts at +0 is
  // never −0, and x + 0 = x for every other x.
  std::int32_t cur = -1;
  double ax = 0, ay = 0, at = 0;
  for (std::size_t k = 0; k < nc; ++k) {
    const int code = static_cast<int>(rcode[k]);
    if (code & kRunaway) runaway = static_cast<std::int64_t>(k);
    if (code & kBroke) [[unlikely]] {
      const auto bond = static_cast<std::size_t>(cbond[k]);
      b.broken[bond] = 1;
      b.broken_step[bond] = static_cast<std::int32_t>(st.step);
      cbond[k] = -1;
    }
    active[k] = static_cast<std::uint8_t>(code & kContributes);
    const std::int32_t i = ci[k], j = cj[k];
    if (i != cur) {
      if (cur >= 0) {
        fx[cur] = ax;
        fy[cur] = ay;
        torque[cur] = at;
      }
      cur = i;
      ax = fx[i];
      ay = fy[i];
      at = torque[i];
    }
    ax += rfix[k];
    ay += rfiy[k];
    at += rti[k];
    if (j != cur) [[likely]] {
      fx[j] -= rfix[k];
      fy[j] -= rfiy[k];
      torque[j] += rtj[k];
    } else {  // not in a list with i < j; kept exact all the same
      ax -= rfix[k];
      ay -= rfiy[k];
      at += rtj[k];
    }
    sxx += rsxx[k];
    sxy += rsxy[k];
    syx += rsyx[k];
    syy += rsyy[k];
    kxx += rkxx[k];
    kyy += rkyy[k];
    kxy += rkxy[k];
  }
  if (cur >= 0) {
    fx[cur] = ax;
    fy[cur] = ay;
    torque[cur] = at;
  }

  if (runaway >= 0) {
    const auto k = static_cast<std::size_t>(runaway);
    std::ostringstream msg;
    msg << "runaway overlap at DEM step " << st.step << ": contact " << k << " between discs "
        << c.i[k] << " and " << c.j[k] << " overlaps by more than " << model.max_overlap_ratio
        << " of the smaller radius (time step too large or loading too fast)";
    throw SimulationError(msg.str());
  }
  const double inv_area = 1.0 / st.area();
  st.stress << sxx * inv_area, sxy * inv_area, syx * inv_area, syy * inv_area;
  st.affine_stiffness << p.kn * kxx * inv_area, p.kn * kxy * inv_area, 0.0, p.kn * kyy * inv_area;
}

}  // namespace femxdem::dem
