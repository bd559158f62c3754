// The periodic cell: contacts through edges and corners with the right image,
// nearest images in strongly sheared cells (against a brute-force search),
// the Love–Weber stress, and objectivity under a rigid rotation of the cell.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <tuple>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/measures.hpp"
#include "femxdem/dem/prepare.hpp"
#include "femxdem/rng.hpp"

using namespace femxdem;
using namespace dem_test;

TEST_CASE("two discs touching through an edge or a corner of the cell", "[dem][periodic]") {
  const double r = 0.5e-3, L = 5e-3;  // cell ≥ 2·cut-off (2·1.15 mm)
  const double overlap = 1e-6;        // fn = kn·δ = 1e8·1e-6 = 100 N/m
  // (s_i, direction of the branch vector i → j), j lands across the boundary.
  const auto [sxi, syi, deg] = GENERATE(table<double, double, double>({
      {0.02, 0.50, 180},  // through x = 0
      {0.98, 0.40, 0},    // through x = L
      {0.50, 0.03, 270},  // through y = 0
      {0.30, 0.97, 90},   // through y = L
      {0.03, 0.04, 225},  // corner (0, 0)
      {0.97, 0.02, 315},  // corner (L, 0)
      {0.98, 0.97, 45},   // corner (L, L)
      {0.02, 0.96, 135},  // corner (0, L)
      {0.01, 0.02, 200},  // corner (0, 0), off the diagonal
      {0.99, 0.985, 70},  // corner (L, L), off the diagonal
  }));
  const bool sheared = GENERATE(false, true);
  const Mat2 h = sheared ? mat(L, 0.4 * L, -0.1 * L, L) : mat(L, 0, 0, L);
  CAPTURE(sxi, syi, deg, sheared);
  const double phi = deg * pi / 180;
  const Vec2 n(std::cos(phi), std::sin(phi));
  const Vec2 b = (2 * r - overlap) * n;  // real branch vector i → j
  dem::VeState st = make_state(h, {{0, 0, r}, {0, 0, r}});
  const Vec2 sj_unwrapped = Vec2(sxi, syi) + h.inverse() * b;
  const Vec2 sj(sj_unwrapped.x() - std::floor(sj_unwrapped.x()),
                sj_unwrapped.y() - std::floor(sj_unwrapped.y()));
  place(st, 0, sxi, syi);
  place(st, 1, sj.x(), sj.y());
  const int shx = static_cast<int>(std::lround(sj_unwrapped.x() - sj.x()));
  const int shy = static_cast<int>(std::lround(sj_unwrapped.y() - sj.y()));
  REQUIRE((shx != 0 || shy != 0));  // the contact really goes through the boundary

  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  rebuild(model, st);
  dem::compute_forces(model, st, false);
  const int k = find_contact(st, 0, 1);
  REQUIRE(k >= 0);
  REQUIRE(active_contacts(st) == 1);
  CHECK(st.contacts.shx[k] == shx);
  CHECK(st.contacts.shy[k] == shy);
  // Positions are ~L = 5e-3 m with round-off ~1e-18 m; δ = 1e-6 m, so the
  // overlap (and fn) is exact to ~1e-12 relative: tolerance 1e-9.
  const double fn = model.contact.kn * overlap;
  CHECK(st.contacts.fn[k] == Approx(fn).epsilon(1e-9));
  CHECK(branch(st, static_cast<std::size_t>(k)).x() == Approx(b.x()).margin(1e-15));
  CHECK(branch(st, static_cast<std::size_t>(k)).y() == Approx(b.y()).margin(1e-15));
  // Force on i: −fn·n (pushed away from j); on j the opposite; no torque.
  const double tol = 1e-9 * fn;
  CHECK(st.discs.fx[0] == Approx(-fn * n.x()).margin(tol));
  CHECK(st.discs.fy[0] == Approx(-fn * n.y()).margin(tol));
  CHECK(st.discs.fx[1] == Approx(fn * n.x()).margin(tol));
  CHECK(st.discs.fy[1] == Approx(fn * n.y()).margin(tol));
  CHECK(st.discs.torque[0] == 0.0);
  CHECK(st.discs.torque[1] == 0.0);
  // Love–Weber with one contact: σ = (1/A)·F_i ⊗ ℓ = −(fn/A)·n ⊗ b.
  const Mat2 sigma = -(fn / std::fabs(h.determinant())) * n * b.transpose();
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      INFO("component " << a << c);
      CHECK(st.stress(a, c) == Approx(sigma(a, c)).margin(1e-9 * sigma.norm()));
    }
}

namespace {

struct Image {
  double dist = INFINITY;
  int kx = 0, ky = 0;
};

// Nearest image of j seen from i, by brute force over images −3..3.
Image brute_force_image(const dem::VeState& st, std::size_t i, std::size_t j) {
  Image best;
  for (int kx = -3; kx <= 3; ++kx)
    for (int ky = -3; ky <= 3; ++ky) {
      const Vec2 b =
          st.h * Vec2(st.discs.sx[j] + kx - st.discs.sx[i], st.discs.sy[j] + ky - st.discs.sy[i]);
      if (b.norm() < best.dist) best = {b.norm(), kx, ky};
    }
  return best;
}

// Random discs (r ∈ [0.4, 0.6] mm) in cell h, each overlapping any other by
// less than 0.3 of the smaller radius (brute-force images), at a packing
// fraction high enough for many contacts.
dem::VeState random_discs(const Mat2& h, std::uint64_t seed, double fraction) {
  Rng rng(seed);
  const double area = std::fabs(h.determinant());
  dem::VeState st;
  st.h = st.h_origin = h;
  double solid = 0;
  int attempts = 0;
  while (solid < fraction * area && attempts < 200000) {
    ++attempts;
    const double r = rng.uniform(0.4e-3, 0.6e-3);
    const double sx = rng.uniform(), sy = rng.uniform();
    const std::size_t n = st.discs.size();
    st.discs.resize(n + 1);
    st.discs.sx[n] = sx;
    st.discs.sy[n] = sy;
    st.discs.r[n] = r;
    bool ok = true;
    for (std::size_t j = 0; j < n && ok; ++j) {
      const double d = brute_force_image(st, n, j).dist;
      ok = d > r + st.discs.r[j] - 0.3 * std::min(r, st.discs.r[j]);
    }
    if (ok) {
      solid += pi * r * r;
    } else {
      st.discs.resize(n);
    }
  }
  dem::assign_disc_masses(st.discs, 2650);
  return st;
}

}  // namespace

TEST_CASE("nearest images in a strongly sheared cell match a brute-force search",
          "[dem][periodic]") {
  const double L = 15e-3;
  // h = L·[[1, γ], [β, 1]]: shears up to γ = 2.7, tilted bases too. The
  // thinnest width here is 0.26·L = 3.9 mm > 2·cut-off = 2.7 mm.
  const auto [gamma, beta] = GENERATE(
      table<double, double>({{1.5, 0.0}, {-2.2, 0.0}, {2.7, 0.1}, {1.5, -0.4}, {0.0, 0.0}}));
  const Mat2 h = L * mat(1.0, gamma, beta, 1.0);
  CAPTURE(gamma, beta);
  dem::VeState st = random_discs(h, 7, 0.62);
  const std::size_t n = st.discs.size();
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  rebuild(model, st);
  dem::compute_forces(model, st, false);

  // Brute force: touching pairs and pairs within r_i + r_j + skin.
  std::map<std::pair<int, int>, Image> touching;
  int within_skin = 0, listed_within_skin = 0;
  Mat2 sigma = Mat2::Zero();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Image im = brute_force_image(st, i, j);
      const double rsum = st.discs.r[i] + st.discs.r[j];
      if (im.dist < rsum + model.skin) {
        ++within_skin;
        listed_within_skin += find_contact(st, static_cast<int>(i), static_cast<int>(j)) >= 0;
      }
      if (im.dist < rsum) {
        touching[{static_cast<int>(i), static_cast<int>(j)}] = im;
        const Vec2 b = h * Vec2(st.discs.sx[j] + im.kx - st.discs.sx[i],
                                st.discs.sy[j] + im.ky - st.discs.sy[i]);
        const double fn = model.contact.kn * (rsum - im.dist);
        sigma += (-fn / b.norm()) * b * b.transpose();
      }
    }
  sigma /= st.area();
  INFO(n << " discs, " << touching.size() << " touching pairs");
  REQUIRE(2 * touching.size() > n);          // many contacts (coordination > 1)
  CHECK(listed_within_skin == within_skin);  // the neighbour list is complete
  CHECK(active_contacts(st) == static_cast<int>(touching.size()));
  int matched = 0;
  for (std::size_t k = 0; k < st.contacts.size(); ++k) {
    if (!st.contacts.active[k]) continue;
    const auto it = touching.find({st.contacts.i[k], st.contacts.j[k]});
    INFO("contact " << st.contacts.i[k] << "-" << st.contacts.j[k]);
    REQUIRE(it != touching.end());
    CHECK(st.contacts.shx[k] == it->second.kx);
    CHECK(st.contacts.shy[k] == it->second.ky);
    const double rsum = st.discs.r[static_cast<std::size_t>(st.contacts.i[k])] +
                        st.discs.r[static_cast<std::size_t>(st.contacts.j[k])];
    // Overlaps are ≥ ~1e-9 m, computed from ~1e-2 m positions: 1e-6 relative.
    CHECK(st.contacts.fn[k] ==
          Approx(model.contact.kn * (rsum - it->second.dist)).epsilon(1e-6).margin(1e-6));
    ++matched;
  }
  CHECK(matched == static_cast<int>(touching.size()));
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      INFO("stress component " << a << c);
      CHECK(st.stress(a, c) == Approx(sigma(a, c)).margin(1e-9 * sigma.norm()));
    }
}

TEST_CASE("Love-Weber stress of a hand-computable configuration", "[dem][periodic][stress]") {
  // Disc 0 (r = 0.5 mm) at the centre of a 6 × 4 mm cell touches disc 1
  // (r = 0.4 mm) along +x and disc 2 (r = 0.6 mm) at 60°, with overlaps
  // 2 µm and 1 µm. Contact 0–1 also carries a tangential force ft = 30 N/m
  // (history set by hand, below μ·fn = 100).
  const double kn = 1e8;
  const Mat2 h = mat(6e-3, 0, 0, 4e-3);
  const double d1 = 0.9e-3 - 2e-6, d2 = 1.1e-3 - 1e-6;
  const double c60 = 0.5, s60 = std::sqrt(3.0) / 2;
  dem::VeState st = make_state(h, {{3e-3, 2e-3, 0.5e-3},
                                   {3e-3 + d1, 2e-3, 0.4e-3},
                                   {3e-3 + d2 * c60, 2e-3 + d2 * s60, 0.6e-3}});
  dem::DemSettings s;
  s.stiffness_level = kn / s.sigma3;
  const dem::VeModel model = dem::make_ve_model(s, st.discs);
  REQUIRE(model.contact.kn == kn);
  rebuild(model, st);
  const int k01 = find_contact(st, 0, 1), k02 = find_contact(st, 0, 2);
  REQUIRE(k01 >= 0);
  REQUIRE(k02 >= 0);
  st.contacts.active[k01] = 1;
  st.contacts.ft[k01] = 30.0;
  dem::compute_forces(model, st, false);
  REQUIRE(active_contacts(st) == 2);  // 1–2 are listed (13 µm gap) but do not touch

  // By hand, A = 24e-6 m², fn01 = 200, fn02 = 100:
  //   contact 0–1: n = (1, 0), t = (0, 1), ℓ = (d1, 0), F_0 = (−200, 30)
  //   contact 0–2: n = (½, √3/2), ℓ = d2·n, F_0 = −100·n
  //   σ = (1/A)[F⊗ℓ]: σxx = (−200·d1 − 100·d2/4)/A, σxy = (−100·d2·√3/4)/A,
  //   σyx = (30·d1 − 100·d2·√3/4)/A, σyy = (−100·d2·3/4)/A.
  const double A = 24e-6;
  CHECK(st.contacts.fn[k01] == Approx(200.0).epsilon(1e-9));
  CHECK(st.contacts.fn[k02] == Approx(100.0).epsilon(1e-9));
  const double sxx = (-200 * d1 - 100 * d2 * 0.25) / A;
  const double sxy = (-100 * d2 * std::sqrt(3.0) / 4) / A;
  const double syx = (30 * d1 - 100 * d2 * std::sqrt(3.0) / 4) / A;
  const double syy = (-100 * d2 * 0.75) / A;
  const double tol = 1e-9 * std::fabs(sxx);
  CHECK(st.stress(0, 0) == Approx(sxx).margin(tol));
  CHECK(st.stress(0, 1) == Approx(sxy).margin(tol));
  CHECK(st.stress(1, 0) == Approx(syx).margin(tol));
  CHECK(st.stress(1, 1) == Approx(syy).margin(tol));
  // Torque on 0 from ft: lever arm to the middle of the overlap r0 − δ/2.
  CHECK(st.discs.torque[0] == Approx((0.5e-3 - 1e-6) * 30.0).epsilon(1e-9));
  CHECK(st.discs.torque[1] == Approx((0.4e-3 - 1e-6) * 30.0).epsilon(1e-9));
}

namespace {

// Rotates the cell by θ with apply_increment (ΔF = R(θ) − I) and checks that
// every contact keeps its forces and the stress turns as R σ Rᵀ.
void check_rigid_rotation(const dem::VeModel& model, dem::VeState st,
                          const dem::DriverSettings& driver, double theta, double rel_tol) {
  dem::VeWorkspace ws;
  const dem::VeState before = st;
  const Mat2 R = rotation(theta);
  const dem::IncrementReport rep =
      dem::apply_increment(model, st, ws, R - Mat2::Identity(), driver);
  CHECK_FALSE(rep.capped);
  CHECK((st.h - R * before.h).norm() <= 1e-15 * before.h.norm());
  double fn_max = 0;
  for (double f : before.contacts.fn) fn_max = std::max(fn_max, std::fabs(f));
  REQUIRE(fn_max > 0);
  REQUIRE(st.contacts.size() == before.contacts.size());
  int compared = 0;
  for (std::size_t k = 0; k < before.contacts.size(); ++k) {
    if (!before.contacts.active[k]) continue;
    const int kk = find_contact(st, before.contacts.i[k], before.contacts.j[k]);
    INFO("contact " << before.contacts.i[k] << "-" << before.contacts.j[k]);
    REQUIRE(kk >= 0);
    CHECK(st.contacts.active[kk] == 1);
    const double mag0 = std::hypot(before.contacts.fn[k], before.contacts.ft[k]);
    const double mag1 = std::hypot(st.contacts.fn[kk], st.contacts.ft[kk]);
    CHECK(std::fabs(mag1 - mag0) <= rel_tol * fn_max);
    CHECK(std::fabs(st.contacts.fn[kk] - before.contacts.fn[k]) <= rel_tol * fn_max);
    CHECK(std::fabs(st.contacts.ft[kk] - before.contacts.ft[k]) <= rel_tol * fn_max);
    CHECK(std::fabs(st.contacts.m[kk] - before.contacts.m[k]) <=
          rel_tol * fn_max * model.mean_diameter);
    ++compared;
  }
  CHECK(compared > 0);
  const Mat2 expected = R * before.stress * R.transpose();
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      INFO("stress component " << a << c);
      CHECK(st.stress(a, c) == Approx(expected(a, c)).margin(rel_tol * before.stress.norm()));
    }
}

}  // namespace

TEST_CASE("a rigid rotation of an equilibrated lattice loads no contact", "[dem][periodic]") {
  // Triangular lattice of equal discs, pre-compressed, then strained
  // uniaxially with friction and rolling on: the contacts carry different fn
  // and non-zero ft, the stress is anisotropic, and every disc is still in
  // exact equilibrium (inversion symmetry of a Bravais lattice), so the
  // rotation is the only thing happening.
  const double r = 0.5e-3;
  dem::VeState st = hex_lattice(6, 6, 2 * r * (1 - 2e-4), r);
  dem::DemSettings s;
  s.bonds = false;
  const dem::VeModel model = dem::make_ve_model(s, st.discs);
  dem::VeWorkspace ws;
  dem::rebuild_neighbors(model, st, ws);
  dem::DriverSettings driver;
  Mat2 strain = Mat2::Zero();
  strain(0, 0) = -1e-4;
  strain(1, 1) = 4e-5;
  dem::apply_increment(model, st, ws, strain, driver);
  double ft_max = 0;
  for (double f : st.contacts.ft) ft_max = std::max(ft_max, std::fabs(f));
  REQUIRE(ft_max > 0);  // the test really involves tangential forces
  REQUIRE(std::fabs(st.stress(0, 0) - st.stress(1, 1)) > 0.1 * std::fabs(st.stress(0, 0)));
  // The rotation is driven 10× faster than the default inertial number (the
  // ramp is a rigid motion, its speed loads nothing). Per step φ ≈ 3e-5 rad;
  // the tangential increment of a rotating pair is |ℓ|(sin φ − φ) ≈ |ℓ|φ³/6,
  // ~1e-17 m per step, so forces must agree to round-off: 1e-9 of fn.
  driver.inertial_number = 1e-2;
  const double theta = GENERATE(0.3, -0.7, 1.6);
  CAPTURE(theta);
  check_rigid_rotation(model, st, driver, theta, 1e-9);
}

TEST_CASE("a rigid rotation of a prepared packing loads no contact", "[dem][periodic]") {
  dem::PackingSettings packing;
  packing.discs = 120;
  packing.seed = 3;
  dem::BondSettings bonds;
  bonds.clusters = 4;
  bonds.cluster_size = 10;
  dem::DemSettings dem;
  dem::DriverSettings driver;
  dem::VeState st = dem::prepare_ve(packing, bonds, dem, driver);
  const dem::VeModel model = dem::make_ve_model(dem, st.discs);
  // Settle further so the packing is at rest (unbalanced ratio ≤ 1e-6): the
  // residual motion of a packing relaxed only to 1e-2 changes the forces by
  // ~1e-3 during the ramp by itself (with or without rotation), which is not
  // what is tested here.
  dem::DriverSettings tight = driver;
  tight.max_unbalanced = 1e-6;
  tight.max_stress_change = 1e-9;
  tight.max_relax_steps = 200000;
  dem::VeWorkspace ws;
  dem::StressControl none;
  const dem::IncrementReport settle = dem::relax_to_stress(model, st, ws, tight, none, 200000);
  INFO("settled: unbalanced " << settle.unbalanced << " after " << settle.relax_steps);
  driver.inertial_number = 1e-2;
  // Relative 1e-6 of the largest contact force: the leftover unbalanced
  // force (≤ 1e-6 of a mean contact force) still moves the discs a little
  // during the ramp and the 50 relaxation steps after it.
  check_rigid_rotation(model, st, driver, 0.3, 1e-6);
}
