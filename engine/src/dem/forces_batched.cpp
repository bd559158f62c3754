// The pair-force loop in three passes, bit-identical to the one-pass
// reference (forces.cpp) and several times faster:
//   1. rows    (vector): each pair's bond strength and active flag as rows;
//   2. law     (vector): geometry, contact law and failure criterion for every
//              pair at once, branch-free (a switched-off pair is a select, not
//              a jump), so the compiler vectorises it, square root and
//              division included;
//   3. sums    (scalar): each disc's resultant gathered over its own pairs
//              (dem/disc_incidence.hpp) and, on a step that asks for them
//              (StressSums, dem/step.hpp), the stress sums, both in pair
//              order, exactly as the reference adds them; broken bonds.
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

#include "dem/disc_incidence.hpp"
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
  kStrength,      // p*·ā·σ3 ≥ 0 of an intact bond, −1 without one (so "bond ≥ 0" is
                  // "strength ≥ 0": p* ≥ 0 is validated wherever it is read)
  kStrengthRead,  // p*·ā·σ3 as read in every lane (see pair_rows_in)
  kActive,        // the pair's active flag before this step (a row of doubles: read as
                  // bytes, it keeps the law pass from vectorising beyond 16-byte vectors)
  // produced (pass 2); each disc-side pair of rows is adjacent, so that one
  // index in [0, 2C) reaches either side (dem/disc_incidence.hpp)
  kFix,  // force on i
  kFjx,  // force on j, −kFix
  kFiy,
  kFjy,
  kTi,  // torque on i
  kTj,  // torque on j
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
// Sums: the pair's stress and stiffness terms are written for pass 3's sums
// (a step that skips them, StressSums::Skip, leaves their rows as they were).
template <bool Rolling, bool Bonds, int Lambda, bool Sums>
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
  const double* __restrict active_row = R + kActive * nc;
  double* __restrict ofix = R + kFix * nc;
  double* __restrict ofjx = R + kFjx * nc;
  double* __restrict ofiy = R + kFiy * nc;
  double* __restrict ofjy = R + kFjy * nc;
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
    const bool unbonded = Bonds ? strength_row[k] < 0 : true;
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
    ofjx[k] = dead ? 0.0 : -fix;
    ofiy[k] = dead ? 0.0 : fiy;
    ofjy[k] = dead ? 0.0 : -fiy;
    oti[k] = dead ? 0.0 : ti;
    otj[k] = dead ? 0.0 : tj;
    if constexpr (Sums) {
      osxx[k] = dead ? 0.0 : sxx;
      osxy[k] = dead ? 0.0 : sxy;
      osyx[k] = dead ? 0.0 : syx;
      osyy[k] = dead ? 0.0 : syy;
      okxx[k] = dead ? 0.0 : kxx;
      okyy[k] = dead ? 0.0 : kyy;
      okxy[k] = dead ? 0.0 : kxy;
    }
    ocode[k] = (dead ? 0.0 : double(kContributes)) + (broke ? double(kBroke) : 0.0) +
               (runaway ? double(kRunaway) : 0.0);
  }
}

// Variant index: rolling · 8 + bonds · 4 + (λ − 1) (λ only with bonds).
template <bool Sums>
FEMXDEM_INLINE void law_pass_variant(const LawPassArgs& a, int variant) {
  switch (variant) {
    case 0:
      law_pass<false, false, 1, Sums>(a);
      return;
    case 4:
      law_pass<false, true, 1, Sums>(a);
      return;
    case 5:
      law_pass<false, true, 2, Sums>(a);
      return;
    case 6:
      law_pass<false, true, 3, Sums>(a);
      return;
    case 8:
      law_pass<true, false, 1, Sums>(a);
      return;
    case 12:
      law_pass<true, true, 1, Sums>(a);
      return;
    case 13:
      law_pass<true, true, 2, Sums>(a);
      return;
    case 14:
      law_pass<true, true, 3, Sums>(a);
      return;
    default:
      return;
  }
}

FEMXDEM_CLONES void law_pass_dispatch(const LawPassArgs& a, int variant, bool sums) {
  if (sums)
    law_pass_variant<true>(a, variant);
  else
    law_pass_variant<false>(a, variant);
}

// Pass 1: each pair's bond strength and active flag as rows of doubles,
// branch-free (the bond read through an index valid in every lane, a lane
// without a bond reading entry 0 and discarding it). A negative scale stands
// for a law without bonds, which reads no strength.
FEMXDEM_CLONES void pair_rows_in(const std::int32_t* __restrict cbond,
                                 const std::uint8_t* __restrict active,
                                 const double* __restrict pstar, double strength_scale,
                                 double* __restrict R, std::size_t nc) {
  double* __restrict gstrength = R + kStrength * nc;
  double* __restrict gactive = R + kActive * nc;
  // omp simd: at -O2 GCC vectorises only loops it is told to. The strength
  // is read in every lane and stored as read too: read only where a select
  // keeps it, it would be a masked load, which keeps the loop scalar. A law
  // without bonds reads neither row.
  double* __restrict gread = R + kStrengthRead * nc;
  if (strength_scale >= 0) {
#pragma omp simd
    for (std::size_t k = 0; k < nc; ++k) {
      const std::int32_t bond = cbond[k];
      const std::int32_t read = bond >= 0 ? bond : 0;
      const double strength = pstar[read] * strength_scale;
      gread[k] = strength;
      gstrength[k] = bond >= 0 ? strength : -1.0;
    }
  }
#pragma omp simd
  for (std::size_t k = 0; k < nc; ++k) gactive[k] = static_cast<double>(active[k]);
}

// The active flags from the pair codes; returns the codes' union (whether
// any bond broke, any overlap ran away).
FEMXDEM_CLONES int apply_codes(const double* __restrict code, std::uint8_t* __restrict active,
                               std::size_t nc) {
#pragma omp simd
  for (std::size_t k = 0; k < nc; ++k)
    active[k] = static_cast<std::uint8_t>(static_cast<std::int32_t>(code[k]) & kContributes);
  int all = 0;
#pragma omp simd reduction(| : all)
  for (std::size_t k = 0; k < nc; ++k) all |= static_cast<std::int32_t>(code[k]);
  return all;
}

// Each disc's resultant summed over its pairs in pair order (the rows hold
// the i side at k and the j side at C + k): the reference's additions for
// that disc, in its order. A pair that carries nothing adds zeros, which
// leaves a sum's bits as they are (a sum that starts at +0 is never −0, and
// x + 0 = x for every other x); x − y is x + (−y) in IEEE arithmetic, so the
// j side's negated rows give the reference's subtractions.
FEMXDEM_CLONES void gather_disc_sums(const DiscIncidence& inc, const double* __restrict rfx,
                                     const double* __restrict rfy, const double* __restrict rt,
                                     double* __restrict fx, double* __restrict fy,
                                     double* __restrict torque, std::size_t n) {
  const std::int32_t* __restrict disc = inc.disc.data();
  const std::int32_t* __restrict offset = inc.offset.data();
  const std::int32_t* __restrict entry = inc.entry.data();
  // The slots are sorted by their count of pairs, so the inner loop's trip
  // count changes a few times per pass and its exit is predicted. (Four
  // discs at a time, twelve sums in flight, measured no faster: the loop is
  // bound by its loads and additions, not by their latency.)
  for (std::size_t m = 0; m < n; ++m) {
    double ax = 0.0, ay = 0.0, at = 0.0;
    for (std::int32_t e = offset[m]; e < offset[m + 1]; ++e) {
      const std::int32_t q = entry[e];
      ax += rfx[q];
      ay += rfy[q];
      at += rt[q];
    }
    const std::int32_t d = disc[m];
    fx[d] = ax;
    fy[d] = ay;
    torque[d] = at;
  }
}

// The stress and stiffness sums over the pairs, in pair order (seven rows
// from `rows`, stride nc).
FEMXDEM_CLONES void pair_sums(const double* __restrict rows, std::size_t nc, double out[7]) {
  const double* __restrict a = rows;
  const double* __restrict b = rows + nc;
  const double* __restrict c = rows + 2 * nc;
  const double* __restrict d = rows + 3 * nc;
  const double* __restrict e = rows + 4 * nc;
  const double* __restrict f = rows + 5 * nc;
  const double* __restrict g = rows + 6 * nc;
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0;
  for (std::size_t k = 0; k < nc; ++k) {
    s0 += a[k];
    s1 += b[k];
    s2 += c[k];
    s3 += d[k];
    s4 += e[k];
    s5 += f[k];
    s6 += g[k];
  }
  out[0] = s0;
  out[1] = s1;
  out[2] = s2;
  out[3] = s3;
  out[4] = s4;
  out[5] = s5;
  out[6] = s6;
}

DiscIncidence& incidence_cache() {
  thread_local DiscIncidence cache;
  return cache;
}

}  // namespace

bool batched_law_covers(const ContactParams& p) {
  return !p.bonds || p.lambda == 1.0 || p.lambda == 2.0 || p.lambda == 3.0;
}

void compute_forces_batched(const VeModel& model, VeState& st, bool with_increments,
                            StressSums sums) {
  DiscArrays& d = st.discs;
  ContactArrays& c = st.contacts;
  BondArrays& b = st.bonds;
  const ContactParams& p = model.contact;
  const std::size_t n = d.size(), nc = c.size();
  std::vector<double>& buffer = scratch_rows(nc);
  double* __restrict R = buffer.data();

  // Pass 1: the pairs' bond strengths and active flags as rows.
  static const double no_bonds = 0.0;
  pair_rows_in(c.bond.data(), c.active.data(), b.pstar.empty() ? &no_bonds : b.pstar.data(),
               p.bonds ? p.strength_scale : -1.0, R, nc);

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
  law_pass_dispatch(args, (p.rolling ? 8 : 0) + (p.bonds ? 4 : 0) + lambda_code,
                    sums == StressSums::Compute);

  // Pass 3: the pair flags, the forces gathered disc by disc and the sums,
  // each in the reference's order.
  std::int32_t* __restrict cbond = c.bond.data();
  const double* __restrict rcode = R + kCode * nc;
  const int events = apply_codes(rcode, c.active.data(), nc);
  std::int64_t runaway = -1;
  if (events & kBroke) [[unlikely]] {
    for (std::size_t k = 0; k < nc; ++k) {
      if (!(static_cast<int>(rcode[k]) & kBroke)) continue;
      const auto bond = static_cast<std::size_t>(cbond[k]);
      b.broken[bond] = 1;
      b.broken_step[bond] = static_cast<std::int32_t>(st.step);
      cbond[k] = -1;
    }
  }
  if (events & kRunaway) [[unlikely]] {
    for (std::size_t k = nc; k-- > 0;) {  // the reference reports the last one
      if (static_cast<int>(rcode[k]) & kRunaway) {
        runaway = static_cast<std::int64_t>(k);
        break;
      }
    }
  }
  const DiscIncidence& incidence =
      update_disc_incidence(incidence_cache(), c.i.data(), c.j.data(), nc, n);
  gather_disc_sums(incidence, R + kFix * nc, R + kFiy * nc, R + kTi * nc, d.fx.data(), d.fy.data(),
                   d.torque.data(), n);

  if (runaway >= 0) {
    const auto k = static_cast<std::size_t>(runaway);
    std::ostringstream msg;
    msg << "runaway overlap at DEM step " << st.step << ": contact " << k << " between discs "
        << c.i[k] << " and " << c.j[k] << " overlaps by more than " << model.max_overlap_ratio
        << " of the smaller radius (time step too large or loading too fast)";
    throw SimulationError(msg.str());
  }
  if (sums == StressSums::Skip) return;
  double s[7];
  pair_sums(R + kSxx * nc, nc, s);
  const double sxx = s[0], sxy = s[1], syx = s[2], syy = s[3];
  const double kxx = s[4], kyy = s[5], kxy = s[6];
  const double inv_area = 1.0 / st.area();
  st.stress << sxx * inv_area, sxy * inv_area, syx * inv_area, syy * inv_area;
  st.affine_stiffness << p.kn * kxx * inv_area, p.kn * kxy * inv_area, 0.0, p.kn * kyy * inv_area;
}

}  // namespace femxdem::dem
