// Contact law of paper §2.2 (eqs. 4–16): elastic normal force, incremental
// tangential force and rolling moment with their Coulomb limits, the bond
// failure criterion ζ and the irreversibility of a broken bond (also at the
// Volume Element level).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/contact_law.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/measures.hpp"

using namespace femxdem;
using namespace dem_test;

namespace {

// Parameters with distinct values everywhere, so that a mix-up of kn/kt, α or
// μr would show: kn = 1e8, kt = 0.8e8, l = 1e-4 m (kr = kn·l² = 1, μr = μ·l).
dem::ContactParams params(double lambda = 2.0) {
  dem::ContactParams p;
  p.kn = 1e8;
  p.kt = 0.8e8;
  const double l = 1e-4;
  p.kr = p.kn * l * l;
  p.mu = 0.5;
  p.mu_r = p.mu * l;
  p.lambda = lambda;
  p.alpha = 0.7;
  p.strength_scale = 1e-3 * 1e5;  // ā·σ3
  return p;
}

constexpr double kNoBond = -1.0;

// What a monotonic loading path of a bond reports.
struct BreakRecord {
  int calls = 0;                // calls made, including the breaking one
  double zeta_before = 0;       // ζ after the last call that did not break
  double zeta_at_break = 0;     // ζ of the loads reached in the breaking call
  double load_before = 0;       // the growing load (fn, ft or m) before the break
  double load_at_break = 0;     // the growing load in the breaking call
  dem::ContactOutcome outcome;  // outcome of the breaking call
  dem::ContactHistory history;  // history after the breaking call
};

// Drives one bond through `max_calls` increments (normal overlap δ(k), dut,
// dθ per call) until it breaks. `which` picks the growing load: 0 fn, 1 ft, 2 m.
template <class Overlap>
BreakRecord load_until_break(const dem::ContactParams& p, double strength, Overlap overlap_at,
                             double dut, double dtheta, int which, dem::ContactHistory h = {}) {
  BreakRecord rec;
  for (int k = 1; k <= 100000; ++k) {
    const double overlap = overlap_at(k);
    const dem::ContactHistory before = h;
    const dem::ContactOutcome out = dem::contact_update<true>(p, overlap, dut, dtheta, strength, h);
    // The loads reached in this call, before any post-break reset.
    const double fn = p.kn * overlap;
    const double ft = before.ft + p.kt * dut;
    const double m = before.m + p.kr * dtheta;
    const double load = which == 0 ? fn : which == 1 ? ft : m;
    rec.calls = k;
    if (out.broke) {
      rec.zeta_at_break = dem::bond_zeta(p, strength, fn, ft, m);
      rec.load_at_break = load;
      rec.outcome = out;
      rec.history = h;
      return rec;
    }
    // Intact: the bond carries exactly the elastic loads, tension included.
    REQUIRE(out.fn == Approx(fn).epsilon(1e-14));
    REQUIRE(h.ft == Approx(ft).epsilon(1e-14));
    REQUIRE(h.m == Approx(m).epsilon(1e-14));
    rec.zeta_before = dem::bond_zeta(p, strength, fn, h.ft, h.m);
    rec.load_before = load;
  }
  FAIL("the bond never broke");
  return rec;
}

}  // namespace

TEST_CASE("normal force is kn times the overlap", "[dem][contact]") {
  const dem::ContactParams p = params();
  const double overlap = GENERATE(1e-9, 3.7e-7, 2e-6);
  dem::ContactHistory h;
  const dem::ContactOutcome out = dem::contact_update<true>(p, overlap, 0.0, 0.0, kNoBond, h);
  CAPTURE(overlap);
  CHECK(out.fn == Approx(p.kn * overlap).epsilon(1e-15));
  CHECK_FALSE(out.broke);
  CHECK_FALSE(out.sliding);
  CHECK(h.ft == 0.0);
  CHECK(h.m == 0.0);
}

TEST_CASE("tangential force sticks elastically then slides at exactly mu*fn", "[dem][contact]") {
  const dem::ContactParams p = params();
  const double overlap = 1e-6;  // fn = 100, so the Coulomb limit is μ·fn = 50
  const double fn = p.kn * overlap;
  const double limit = p.mu * fn;
  const double sign = GENERATE(1.0, -1.0);
  const double du = sign * 1e-8;  // Δft = kt·du = ±0.8 per call
  CAPTURE(sign);
  dem::ContactHistory h;
  int k = 0;
  // Stick: ft = kt·Σdu while below the limit (Approx: Σ of k equal terms).
  while (p.kt * std::fabs(du) * (k + 1) < limit) {
    ++k;
    const dem::ContactOutcome out = dem::contact_update<true>(p, overlap, du, 0.0, kNoBond, h);
    INFO("call " << k);
    REQUIRE_FALSE(out.sliding);
    REQUIRE(h.ft == Approx(p.kt * du * k).epsilon(1e-12));
  }
  // Slip: the next call would exceed μ·fn, the force is clipped to it exactly.
  for (int extra = 0; extra < 5; ++extra) {
    const dem::ContactOutcome out = dem::contact_update<true>(p, overlap, du, 0.0, kNoBond, h);
    CHECK(out.sliding);
    CHECK(h.ft == sign * limit);
    CHECK(out.fn == Approx(fn).epsilon(1e-15));
  }
  // Reversal: elastic unloading from the limit, ft = ±μfn − kt·du, no slip.
  const dem::ContactOutcome back = dem::contact_update<true>(p, overlap, -du, 0.0, kNoBond, h);
  CHECK_FALSE(back.sliding);
  CHECK(h.ft == Approx(sign * limit - p.kt * du).epsilon(1e-14));
  // Keep going back: it slides again at the opposite limit.
  for (int k2 = 0; k2 < 200; ++k2) dem::contact_update<true>(p, overlap, -du, 0.0, kNoBond, h);
  CHECK(h.ft == -sign * limit);
}

TEST_CASE("rolling moment sticks elastically then is limited at mu_r*fn", "[dem][contact]") {
  const dem::ContactParams p = params();
  const double overlap = 1e-6;  // fn = 100, μr·fn = 5e-3
  const double limit = p.mu_r * (p.kn * overlap);
  const double sign = GENERATE(1.0, -1.0);
  const double dth = sign * 1.3e-5;  // Δm = kr·dθ = ±1.3e-5 per call (limit at 384.6 calls)
  CAPTURE(sign);
  dem::ContactHistory h;
  int k = 0;
  while (p.kr * std::fabs(dth) * (k + 1) < limit) {
    ++k;
    dem::contact_update<true>(p, overlap, 0.0, dth, kNoBond, h);
    INFO("call " << k);
    REQUIRE(h.m == Approx(p.kr * dth * k).epsilon(1e-12));
    REQUIRE(h.ft == 0.0);
  }
  for (int extra = 0; extra < 5; ++extra) {
    dem::contact_update<true>(p, overlap, 0.0, dth, kNoBond, h);
    CHECK(h.m == Approx(sign * limit).epsilon(1e-15));
  }
}

TEST_CASE("with rolling resistance off the moment stays zero", "[dem][contact]") {
  const dem::ContactParams p = params();
  // Literals: GENERATE with a named const first argument dangles in Catch2 v2.
  const double strength = GENERATE(-1.0, 50.0);  // unbonded and bonded
  CAPTURE(strength);
  dem::ContactHistory h;
  for (int k = 0; k < 100; ++k) {
    const dem::ContactOutcome out = dem::contact_update<false>(p, 1e-7, 1e-10, 1e-3, strength, h);
    REQUIRE_FALSE(out.broke);
    REQUIRE(h.m == 0.0);
  }
  CHECK(h.ft == Approx(100 * p.kt * 1e-10).epsilon(1e-12));
}

TEST_CASE("apply_friction_limits clips ft to mu*fn and m to mu_r*fn", "[dem][contact]") {
  const dem::ContactParams p = params();
  dem::ContactHistory h{-80.0, 0.02};
  CHECK(dem::apply_friction_limits(p, 100.0, h));
  CHECK(h.ft == -50.0);
  CHECK(h.m == Approx(p.mu_r * 100.0).epsilon(1e-15));
  dem::ContactHistory inside{10.0, -1e-3};
  CHECK_FALSE(dem::apply_friction_limits(p, 100.0, inside));
  CHECK(inside.ft == 10.0);
  CHECK(inside.m == -1e-3);
}

TEST_CASE("bond_zeta is eq. 13 with fn0 = -p*·ā·σ3, ft0 = α|fn0|, M0 = μr|fn0|", "[dem][contact]") {
  const double lambda = GENERATE(1.0, 2.0, 2.5, 3.0);
  const dem::ContactParams p = params(lambda);
  const double S = 0.5 * p.strength_scale;  // |fn0| of a weak bond
  const double ft0 = p.alpha * S, m0 = p.mu_r * S;
  CAPTURE(lambda);
  CHECK(dem::bond_zeta(p, S, 0, 0, 0) == -1.0);
  CHECK(dem::bond_zeta(p, S, -S, 0, 0) == Approx(0.0).margin(1e-15));
  CHECK(dem::bond_zeta(p, S, 0, ft0, 0) == Approx(0.0).margin(1e-15));
  CHECK(dem::bond_zeta(p, S, 0, 0, -m0) == Approx(0.0).margin(1e-15));
  const double fn = 0.3 * S, ft = -0.4 * ft0, m = 0.2 * m0;
  CHECK(dem::bond_zeta(p, S, fn, ft, m) ==
        Approx(-0.3 + std::pow(0.4, lambda) + std::pow(0.2, lambda) - 1.0).epsilon(1e-13));
  // No cohesion at all: a zero strength never holds.
  CHECK(dem::bond_zeta(p, 0.0, 10.0, 0, 0) > 0);
}

TEST_CASE("a bond breaks where zeta = 0 on pure and mixed loading paths", "[dem][contact]") {
  const double lambda = GENERATE(1.0, 2.0, 3.0);
  const dem::ContactParams p = params(lambda);
  const double pstar = GENERATE(0.5, 2.0);
  const double S = pstar * p.strength_scale;  // |fn0| = p*·ā·σ3
  const double ft0 = p.alpha * S, m0 = p.mu_r * S;
  const int steps = 2000;  // increments to reach the closed-form point: resolution 1/2000
  CAPTURE(lambda, pstar);

  SECTION("pure tension breaks at fn = -p*·ā·σ3") {
    const double dd = S / p.kn / steps;  // overlap step
    const BreakRecord r = load_until_break(
        p, S, [&](int k) { return -dd * k; }, 0.0, 0.0, 0);
    CHECK(r.load_before < 0);  // the bond held in tension
    CHECK(r.zeta_before < 0);
    CHECK(r.zeta_at_break >= 0);
    CHECK(std::fabs(r.load_at_break - (-S)) <= p.kn * dd * (1 + 1e-9));
    // Broken in tension: no force, history lost.
    CHECK(r.outcome.fn == 0.0);
    CHECK(r.history.ft == 0.0);
    CHECK(r.history.m == 0.0);
  }
  SECTION("pure shear breaks at |ft| = α·p*·ā·σ3") {
    const double sign = GENERATE(1.0, -1.0);
    const double du = sign * ft0 / p.kt / steps;
    const BreakRecord r = load_until_break(
        p, S, [](int) { return 0.0; }, du, 0.0, 1);
    CHECK(r.zeta_before < 0);
    CHECK(r.zeta_at_break >= 0);
    CHECK(std::fabs(std::fabs(r.load_at_break) - ft0) <= p.kt * std::fabs(du) * (1 + 1e-9));
    CHECK(r.outcome.fn == 0.0);
  }
  SECTION("pure moment breaks at |m| = μr·p*·ā·σ3") {
    const double sign = GENERATE(1.0, -1.0);
    const double dth = sign * m0 / p.kr / steps;
    const BreakRecord r = load_until_break(
        p, S, [](int) { return 0.0; }, 0.0, dth, 2);
    CHECK(r.zeta_before < 0);
    CHECK(r.zeta_at_break >= 0);
    CHECK(std::fabs(std::fabs(r.load_at_break) - m0) <= p.kr * std::fabs(dth) * (1 + 1e-9));
  }
  SECTION("fixed normal force and growing shear: |ft| = ft0·(1 + fn/|fn0|)^(1/λ)") {
    // fn > 0 compression strengthens the bond, fn < 0 tension weakens it.
    const double ratio = GENERATE(-0.75, -0.3, 0.6, 3.0);
    const double fn = ratio * S;
    const double expected = ft0 * std::pow(1.0 + ratio, 1.0 / lambda);
    const double du = expected / p.kt / steps;
    const BreakRecord r = load_until_break(
        p, S, [&](int) { return fn / p.kn; }, du, 0.0, 1);
    CAPTURE(ratio, expected);
    CHECK(r.zeta_before < 0);
    CHECK(r.zeta_at_break >= 0);
    CHECK(std::fabs(r.load_at_break - expected) <= p.kt * du * (1 + 1e-9));
    if (ratio > 0) {
      // Broken in compression: from this very call a frictional contact,
      // Coulomb-limited: it slides at μ·fn if the shear reached exceeds that.
      CHECK(r.outcome.fn == Approx(fn).epsilon(1e-14));
      const bool slides = r.load_at_break > p.mu * fn;
      CHECK(r.outcome.sliding == slides);
      CHECK(r.history.ft == Approx(std::min(r.load_at_break, p.mu * fn)).epsilon(1e-14));
    } else {
      CHECK(r.outcome.fn == 0.0);
      CHECK(r.history.ft == 0.0);
    }
  }
  SECTION("fixed normal force and growing moment: |m| = M0·(1 + fn/|fn0|)^(1/λ)") {
    const double ratio = GENERATE(-0.5, 0.0, 1.0);
    const double fn = ratio * S;
    const double expected = m0 * std::pow(1.0 + ratio, 1.0 / lambda);
    const double dth = -expected / p.kr / steps;
    const BreakRecord r = load_until_break(
        p, S, [&](int) { return fn / p.kn; }, 0.0, dth, 2);
    CAPTURE(ratio, expected);
    CHECK(r.zeta_before < 0);
    CHECK(r.zeta_at_break >= 0);
    CHECK(std::fabs(std::fabs(r.load_at_break) - expected) <= p.kr * std::fabs(dth) * (1 + 1e-9));
  }
  SECTION("fixed fn and ft, growing moment: |m| = M0·(1 + fn/|fn0| − (ft/ft0)^λ)^(1/λ)") {
    const double fn = 0.4 * S;
    const double ft = 0.5 * ft0;
    const double expected = m0 * std::pow(1.0 + 0.4 - std::pow(0.5, lambda), 1.0 / lambda);
    const double dth = expected / p.kr / steps;
    const BreakRecord r = load_until_break(
        p, S, [&](int) { return fn / p.kn; }, 0.0, dth, 2, dem::ContactHistory{ft, 0.0});
    CHECK(r.zeta_before < 0);
    CHECK(r.zeta_at_break >= 0);
    CHECK(std::fabs(r.load_at_break - expected) <= p.kr * dth * (1 + 1e-9));
    // Broken in compression: ft and m are now Coulomb/rolling limited.
    CHECK(std::fabs(r.history.ft) <= p.mu * fn * (1 + 1e-15));
    CHECK(std::fabs(r.history.m) <= p.mu_r * fn * (1 + 1e-15));
  }
}

TEST_CASE("a broken pair is never cohesive again (contact law)", "[dem][contact]") {
  // After the break the caller passes "no bond": in tension no force, in
  // compression a Coulomb-limited frictional contact.
  const dem::ContactParams p = params();
  const double S = 0.5 * p.strength_scale;
  dem::ContactHistory h;
  const BreakRecord r = load_until_break(
      p, S, [&](int k) { return -S / p.kn / 500 * k; }, 0.0, 0.0, 0);
  REQUIRE(r.outcome.broke);
  h = r.history;
  // Pushed back into compression and sheared far: frictional.
  for (int k = 0; k < 100; ++k) {
    const dem::ContactOutcome out = dem::contact_update<true>(p, 2e-7, 1e-8, 1e-6, kNoBond, h);
    CHECK_FALSE(out.broke);
    CHECK(out.fn == Approx(p.kn * 2e-7).epsilon(1e-15));
    CHECK(std::fabs(h.ft) <= p.mu * out.fn * (1 + 1e-15));
    CHECK(std::fabs(h.m) <= p.mu_r * out.fn * (1 + 1e-15));
  }
  CHECK(h.ft == Approx(p.mu * p.kn * 2e-7).epsilon(1e-15));  // it slid
}

// ---- the same at the Volume Element level ---------------------------------

namespace {

// A ring of three equal discs (r = 0.5 mm) touching along x through the
// periodic boundary of a 3 mm × 5 mm cell: stretching the cell along x loads
// all three contacts in tension equally (a 1D periodic chain). Bond (0,1) is
// weak (p* 0.5) and breaks first; (0,2) and (1,2) are strong (p* 2).
struct Ring {
  dem::DemSettings settings;
  dem::VeState st;
  dem::VeModel model;
  dem::VeWorkspace ws;
  dem::DriverSettings driver;
  Ring() {
    const double r = 0.5e-3;
    st = make_state(mat(6 * r, 0, 0, 5e-3),
                    {{r, 2.5e-3, r}, {3 * r, 2.5e-3, r}, {5 * r, 2.5e-3, r}});
    st.bonds.push(0, 1, 0.5, false);
    st.bonds.push(0, 2, 2.0, true);
    st.bonds.push(1, 2, 2.0, true);
    model = dem::make_ve_model(settings, st.discs);
    dem::rebuild_neighbors(model, st, ws);
    dem::compute_forces(model, st, false);
  }
  // Stretches the cell along x to `factor` times its original width.
  dem::IncrementReport stretch_to(double factor) {
    Mat2 dF = Mat2::Zero();
    dF(0, 0) = factor * st.h_origin(0, 0) / st.h(0, 0) - 1.0;
    return dem::apply_increment(model, st, ws, dF, driver);
  }
};

}  // namespace

TEST_CASE("VE: a bond pulled apart breaks, and the pair never carries tension again",
          "[dem][contact][bond]") {
  Ring ring;
  dem::VeState& st = ring.st;
  const double S_weak = 0.5 * ring.model.contact.strength_scale;  // |fn0| of bond (0,1)
  // Opening at which the weak bond breaks: S/kn = 5e-7 m per contact; the
  // ring has 3 contacts, so a stretch of 3·5e-7/3e-3 = 5e-4 breaks it. 1e-3
  // is twice that; the strong bonds (|fn0| = 200 N/m) never reach theirs.
  REQUIRE(dem::count_contacts(st).contacts == 3);
  ring.stretch_to(1.0 + 1e-3);
  REQUIRE(st.bonds.broken[0] == 1);
  CHECK(st.bonds.broken[1] == 0);
  CHECK(st.bonds.broken[2] == 0);
  CHECK(st.bonds.broken_step[0] >= 0);
  int k01 = find_contact(st, 0, 1);
  if (k01 >= 0) {
    CHECK(st.contacts.bond[k01] == -1);
    CHECK(st.contacts.active[k01] == 0);
    CHECK(st.contacts.fn[k01] == 0.0);
  }
  // An open chain carries nothing: σxx ≈ 0 (the stress at the break was
  // S·(2r)/A; the relaxation leaves forces below 1e-2 of the contact forces).
  const double sigma_break = S_weak * 1e-3 / st.area();
  CAPTURE(st.stress(0, 0), sigma_break);
  CHECK(std::fabs(st.stress(0, 0)) < 1e-2 * sigma_break);

  // Push back to 0.999 of the original width: all three pairs in compression,
  // each with overlap (6r − 0.999·6r)/3 = 1e-6 m at equilibrium, fn = kn·1e-6.
  ring.stretch_to(1.0 - 1e-3);
  k01 = find_contact(st, 0, 1);
  REQUIRE(k01 >= 0);
  CHECK(st.bonds.broken[0] == 1);  // irreversible
  CHECK(st.contacts.bond[k01] == -1);
  CHECK(st.contacts.active[k01] == 1);
  const double fn_expected = ring.model.contact.kn * 1e-6;
  for (int k = 0; k < 3; ++k) {
    const int c = find_contact(st, k == 2 ? 1 : 0, k == 0 ? 1 : 2);
    REQUIRE(c >= 0);
    INFO("pair " << st.contacts.i[c] << "-" << st.contacts.j[c]);
    // Relaxed to an unbalanced ratio < 1e-2: forces equal within that.
    CHECK(st.contacts.fn[c] == Approx(fn_expected).epsilon(1e-2));
  }
  // Frictional, Coulomb-limited.
  CHECK(std::fabs(st.contacts.ft[k01]) <= ring.model.contact.mu * st.contacts.fn[k01] + 1e-12);

  // Pull again, past the original width: the broken pair opens and transmits
  // no tension; the strong bonds stay intact and unloaded.
  ring.stretch_to(1.0 + 2e-3);
  k01 = find_contact(st, 0, 1);
  CHECK(st.bonds.broken[0] == 1);
  CHECK(st.bonds.broken[1] == 0);
  CHECK(st.bonds.broken[2] == 0);
  if (k01 >= 0) {
    CHECK(st.contacts.bond[k01] == -1);
    CHECK(st.contacts.active[k01] == 0);
    CHECK(st.contacts.fn[k01] == 0.0);
  }
  CHECK(std::fabs(st.stress(0, 0)) < 1e-2 * sigma_break);
  const dem::ContactCounts n = dem::count_contacts(st);
  CHECK(n.broken_inter == 1);
  CHECK(n.strong_bonds == 2);
  CHECK(n.unbonded == 0);
}
