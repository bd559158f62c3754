// What a VE reports, on hand-built states with known answers: void ratio,
// coordination, contact/bond counts with inter/intra cracking, meso-grain
// fragmentation, contact-normal histogram and principal stresses.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/measures.hpp"

using namespace femxdem;
using namespace dem_test;

TEST_CASE("void ratio is (A - sum pi r^2) / sum pi r^2", "[dem][measures]") {
  // Sheared, tilted cell: A = |det h| = 4·3 − 1·0.5 = 11.5 mm².
  dem::VeState st = make_state(mat(4e-3, 1e-3, 0.5e-3, 3e-3),
                               {{1e-3, 1e-3, 0.3e-3}, {2e-3, 2e-3, 0.4e-3}, {3e-3, 1e-3, 0.5e-3}});
  const double solid = pi * (0.09 + 0.16 + 0.25) * 1e-6;
  CHECK(void_ratio(st) == Approx((11.5e-6 - solid) / solid).epsilon(1e-12));
  // Triangular lattice at contact: one disc per (√3/2)·(2r)² ⇒ e = 2√3/π − 1.
  const dem::VeState lattice = hex_lattice(6, 4, 1e-3, 0.5e-3);
  CHECK(void_ratio(lattice) == Approx(2 * std::sqrt(3.0) / pi - 1).epsilon(1e-12));
}

TEST_CASE("coordination of a triangular lattice is 6", "[dem][measures]") {
  const double r = 0.5e-3;
  dem::VeState st = hex_lattice(6, 6, 2 * r * (1 - 1e-4), r);
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  rebuild(model, st);
  dem::compute_forces(model, st, false);
  CHECK(dem::coordination(st) == 6.0);
  // Spread the lattice by 1%: nobody touches any more.
  dem::VeState loose = hex_lattice(6, 6, 2 * r * 1.01, r);
  rebuild(model, loose);
  dem::compute_forces(model, loose, false);
  CHECK(dem::coordination(loose) == 0.0);
}

namespace {

// Pushes a listed pair with its status, keeping (i, j) order.
void add_pair(dem::VeState& st, int i, int j, bool active, int bond) {
  dem::ContactArrays& c = st.contacts;
  const std::size_t k = c.size();
  c.resize(k + 1);
  c.i[k] = i;
  c.j[k] = j;
  c.active[k] = active ? 1 : 0;
  c.bond[k] = bond;
  c.fn[k] = active ? 1.0 : 0.0;
}

}  // namespace

TEST_CASE("count_contacts and inter/intra classification of a constructed state",
          "[dem][measures]") {
  // Discs 0,1,2 in meso-grain 0; 3,4 in meso-grain 1; 5 a single disc.
  dem::VeState st;
  st.h = mat(1, 0, 0, 1);
  st.discs.resize(6);
  const int cluster[] = {0, 0, 0, 1, 1, -1};
  for (int i = 0; i < 6; ++i) st.discs.cluster[i] = cluster[i];
  // Bonds, sorted by (i, j):           intra?  status
  st.bonds.push(0, 1, 2.0, true);   // b0 yes  strong intact
  st.bonds.push(0, 2, 0.5, false);  // b1 yes  weak intact (weak inside a grain)
  st.bonds.push(0, 5, 0.5, false);  // b2 no   weak broken (grain–single)
  st.bonds.push(1, 2, 2.0, true);   // b3 yes  strong broken (intra-granular crack)
  st.bonds.push(2, 3, 0.5, false);  // b4 no   weak broken (grain–grain)
  st.bonds.push(3, 4, 2.0, true);   // b5 yes  strong intact
  st.bonds.push(4, 5, 0.5, false);  // b6 no   weak intact
  for (int b : {2, 3, 4}) st.bonds.broken[static_cast<std::size_t>(b)] = 1;
  add_pair(st, 0, 1, true, 0);
  add_pair(st, 0, 2, true, 1);
  add_pair(st, 0, 5, false, -1);  // broken bond, opened
  add_pair(st, 1, 2, true, -1);   // broken bond, touching again: unbonded
  add_pair(st, 1, 5, true, -1);   // plain frictional contact
  add_pair(st, 2, 3, false, -1);  // broken bond, opened
  add_pair(st, 2, 5, false, -1);  // candidate within the skin
  add_pair(st, 3, 4, true, 5);
  add_pair(st, 4, 5, true, 6);

  const bool intra[] = {true, true, false, true, false, true, false};
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    INFO("bond " << k);
    CHECK(dem::bond_is_intra(st, k) == intra[k]);
  }
  const dem::ContactCounts n = dem::count_contacts(st);
  CHECK(n.contacts == 6);
  CHECK(n.strong_bonds == 2);
  CHECK(n.weak_bonds == 2);
  CHECK(n.unbonded == 2);
  CHECK(n.broken_inter == 2);
  CHECK(n.broken_intra == 1);
  CHECK(dem::coordination(st) == Approx(2.0 * 6 / 6));
}

TEST_CASE("fragmentation follows the strong-bond graph as bonds break", "[dem][measures]") {
  // Meso-grain 0 = {0,1,2,3,4}: strong triangle 0-1-2, then a chain 2-3-4,
  // plus a weak bond 0-3 inside it; meso-grain 1 = {5,6} with strong 5-6;
  // disc 7 single, weakly bonded to 4.
  dem::VeState st;
  st.h = mat(1, 0, 0, 1);
  st.discs.resize(8);
  const int cluster[] = {0, 0, 0, 0, 0, 1, 1, -1};
  for (int i = 0; i < 8; ++i) st.discs.cluster[i] = cluster[i];
  struct B {
    int i, j;
    bool strong;
  };
  const std::vector<B> bonds = {{0, 1, true}, {0, 2, true}, {0, 3, false}, {1, 2, true},
                                {2, 3, true}, {3, 4, true}, {4, 7, false}, {5, 6, true}};
  for (const B& b : bonds) st.bonds.push(b.i, b.j, b.strong ? 2.0 : 0.5, b.strong);
  auto bond_index = [&](int i, int j) {
    for (std::size_t k = 0; k < bonds.size(); ++k)
      if (bonds[k].i == i && bonds[k].j == j) return k;
    FAIL("no such bond");
    return std::size_t{0};
  };

  struct Stage {
    int i, j;                              // bond broken at this stage (−1: none)
    std::vector<std::vector<int>> groups;  // expected fragments, by lowest disc
  };
  const std::vector<Stage> stages = {
      {-1, -1, {{0, 1, 2, 3, 4}, {5, 6}}},
      {0, 1, {{0, 1, 2, 3, 4}, {5, 6}}},          // the triangle still holds 1
      {0, 3, {{0, 1, 2, 3, 4}, {5, 6}}},          // weak bonds do not count
      {3, 4, {{0, 1, 2, 3}, {4}, {5, 6}}},        // 4 released
      {1, 2, {{0, 2, 3}, {1}, {4}, {5, 6}}},      // 1 released
      {4, 7, {{0, 2, 3}, {1}, {4}, {5, 6}}},      // inter-granular: no change
      {0, 2, {{0}, {1}, {2, 3}, {4}, {5, 6}}},    // 0 released
      {5, 6, {{0}, {1}, {2, 3}, {4}, {5}, {6}}},  // grain 1 falls apart
      {2, 3, {{0}, {1}, {2}, {3}, {4}, {5}, {6}}},
  };
  for (const Stage& s : stages) {
    if (s.i >= 0) st.bonds.broken[bond_index(s.i, s.j)] = 1;
    INFO("after breaking " << s.i << "-" << s.j);
    const dem::Fragmentation f = dem::fragmentation(st);
    CHECK(f.meso_grains == 2);
    CHECK(f.fragments == static_cast<int>(s.groups.size()));
    int singles = 0;
    for (const auto& g : s.groups) singles += g.size() == 1;
    CHECK(f.released == singles);
    REQUIRE(f.fragment_of_disc.size() == 8);
    CHECK(f.fragment_of_disc[7] == -1);  // not in a meso-grain
    // Ids follow the lowest disc of each fragment: groups are listed that way.
    for (std::size_t g = 0; g < s.groups.size(); ++g)
      for (int d : s.groups[g]) {
        INFO("disc " << d);
        CHECK(f.fragment_of_disc[static_cast<std::size_t>(d)] == static_cast<int>(g));
      }
  }
  const dem::ContactCounts n = dem::count_contacts(st);
  CHECK(n.broken_intra == 7);  // every bond but 4-7 lies inside one meso-grain
  CHECK(n.broken_inter == 1);
}

TEST_CASE("contact-normal histogram of a triangular lattice", "[dem][measures]") {
  // Lattice turned by 5°: its 3 contact directions per disc are 5° + k·60°,
  // in the middle of 10° bins 0, 6, 12, 18, 24, 30. Each of the N discs owns
  // one contact per direction, counted for n and −n: N per occupied bin.
  const double r = 0.5e-3;
  const int nx = 6, ny = 4, N = nx * ny;
  dem::VeState st = hex_lattice(nx, ny, 2 * r * (1 - 1e-4), r, rotation(5 * pi / 180));
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  rebuild(model, st);
  dem::compute_forces(model, st, false);
  const std::array<int, 36> bins = dem::contact_normal_histogram(st);
  int total = 0;
  for (int b = 0; b < 36; ++b) {
    INFO("bin " << b);
    CHECK(bins[static_cast<std::size_t>(b)] == (b % 6 == 0 ? N : 0));
    total += bins[static_cast<std::size_t>(b)];
  }
  CHECK(total == 2 * 3 * N);

  // One contact at 95°: bins 9 (90–100°) and 27 (270–280°).
  dem::VeState two =
      make_state(mat(5e-3, 0, 0, 5e-3), {{2.5e-3, 2e-3, r},
                                         {2.5e-3 + 0.999e-3 * std::cos(95 * pi / 180),
                                          2e-3 + 0.999e-3 * std::sin(95 * pi / 180), r}});
  rebuild(model, two);
  dem::compute_forces(model, two, false);
  const std::array<int, 36> b2 = dem::contact_normal_histogram(two);
  for (int b = 0; b < 36; ++b) {
    INFO("bin " << b);
    CHECK(b2[static_cast<std::size_t>(b)] == (b == 9 || b == 27 ? 1 : 0));
  }
}

TEST_CASE("principal stresses, compression positive", "[dem][measures]") {
  const double angle = GENERATE(0.0, 0.4, -1.1, 2.0);
  CAPTURE(angle);
  const Mat2 R = rotation(angle);
  // Tension-positive σ with principal compressions 3 and 1 (q = 2), turned
  // by `angle`, plus an antisymmetric part that must be ignored.
  Mat2 sigma = R * mat(-3, 0, 0, -1) * R.transpose();
  sigma += mat(0, 0.7, -0.7, 0);
  const dem::PrincipalStress p = dem::principal_stress(sigma);
  CHECK(p.major == Approx(3.0).epsilon(1e-14));
  CHECK(p.minor == Approx(1.0).epsilon(1e-14));
  CHECK(p.q == Approx(2.0).epsilon(1e-14));
  // A tensile direction: compressions 5 and −2.
  const dem::PrincipalStress t = dem::principal_stress(R * mat(2, 0, 0, -5) * R.transpose());
  CHECK(t.major == Approx(5.0).epsilon(1e-14));
  CHECK(t.minor == Approx(-2.0).epsilon(1e-14));
  CHECK(t.q == Approx(7.0).epsilon(1e-14));
}
