// Preparation of a VE (paper §3.1): isotropic state at σ3, bonds on the
// contacts present, meso-grain layout of CGM2, uniform layouts of CGM1/CGM3,
// and reproducibility from the seed.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <set>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/measures.hpp"
#include "femxdem/dem/prepare.hpp"

using namespace femxdem;
using namespace dem_test;

namespace {

dem::PackingSettings small_packing(std::uint64_t seed) {
  dem::PackingSettings p;
  p.discs = 120;  // ~0.2 s per preparation
  p.seed = seed;
  return p;
}

dem::BondSettings grains(int clusters, int size, int max_weak) {
  dem::BondSettings b;
  b.layout = dem::BondLayout::meso_grains;
  b.clusters = clusters;
  b.cluster_size = size;
  b.max_weak_in_cluster = max_weak;
  return b;
}

// The isotropic state reached: σ = −σ3·I within the servo tolerance (5e-3
// of σ3 by default), checked against 1% of σ3 as required.
void check_isotropic(const dem::VeState& st, const dem::DemSettings& dem,
                     const dem::PreparationReport& rep) {
  CHECK_FALSE(rep.capped);
  const double s3 = dem.sigma3;
  CAPTURE(st.stress(0, 0) / s3, st.stress(1, 1) / s3, st.stress(0, 1) / s3);
  CHECK(std::fabs(st.stress(0, 0) + s3) <= 0.01 * s3);
  CHECK(std::fabs(st.stress(1, 1) + s3) <= 0.01 * s3);
  CHECK(std::fabs(st.stress(0, 0) - st.stress(1, 1)) <= 0.01 * s3);
  CHECK(std::fabs(0.5 * (st.stress(0, 1) + st.stress(1, 0))) <= 0.01 * s3);
  CHECK(std::fabs(st.stress(0, 1)) <= 0.01 * s3);
  // At rest: the velocities are zeroed and h_origin is the final cell.
  CHECK(same_bits(st.h, st.h_origin));
  for (std::size_t i = 0; i < st.discs.size(); ++i) {
    REQUIRE(st.discs.vx[i] == 0.0);
    REQUIRE(st.discs.vy[i] == 0.0);
    REQUIRE(st.discs.omega[i] == 0.0);
  }
}

// Every bond joins discs that were touching when it was made: an intact
// bond's overlap is > −|fn0|/kn = −p*·ā/κ (else ζ ≥ 0 would have broken it),
// and the pair is listed with that bond.
void check_bonds_on_contacts(const dem::VeState& st, const dem::DemSettings& dem) {
  const double abar = mean_diameter(st.discs);
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    const int i = st.bonds.i[k], j = st.bonds.j[k];
    INFO("bond " << k << ": " << i << "-" << j);
    REQUIRE(i < j);
    if (k > 0) {
      REQUIRE((st.bonds.i[k - 1] < i || (st.bonds.i[k - 1] == i && st.bonds.j[k - 1] < j)));
    }
    const int c = find_contact(st, i, j);
    REQUIRE(c >= 0);
    CHECK(st.contacts.bond[c] == static_cast<int>(k));
    const double dist = branch(st, static_cast<std::size_t>(c)).norm();
    const double overlap = st.discs.r[i] + st.discs.r[j] - dist;
    CHECK(overlap > -st.bonds.pstar[k] * abar / dem.stiffness_level);
  }
}

}  // namespace

TEST_CASE("prepare_ve: CGM2 meso-grains reach sigma3 with the asked layout", "[dem][prepare]") {
  // Seed 5 puts a meso-grain seed on a rattler (a disc without contacts).
  const std::uint64_t seed = GENERATE(1, 3, 5);
  const int clusters = 4, size = 10, max_weak = 2;
  CAPTURE(seed);
  dem::DemSettings dem;
  dem::PreparationReport rep;
  const dem::VeState st = dem::prepare_ve(small_packing(seed), grains(clusters, size, max_weak),
                                          dem, dem::DriverSettings{}, &rep);
  check_isotropic(st, dem, rep);
  check_bonds_on_contacts(st, dem);
  CHECK(rep.bonds == static_cast<int>(st.bonds.size()));
  CHECK(rep.bonds > 0);

  // Meso-grains: ids 0..clusters−1, each of 2..cluster_size discs.
  std::map<int, int> sizes;
  for (int c : st.discs.cluster) {
    REQUIRE(c >= -1);
    REQUIRE(c < clusters);
    if (c >= 0) ++sizes[c];
  }
  CHECK(static_cast<int>(sizes.size()) == clusters);
  for (auto [c, n] : sizes) {
    INFO("meso-grain " << c << " has " << n << " discs");
    CHECK(n <= size);
    CHECK(n >= 2);  // a meso-grain is discs linked by bonds, not a lone disc
  }
  // Strong bonds (p* 2) only inside a meso-grain; every bond elsewhere is
  // weak (p* 0.5); 0..max_weak weak bonds inside each meso-grain.
  std::map<int, int> weak_inside;
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    const int ci = st.discs.cluster[static_cast<std::size_t>(st.bonds.i[k])];
    const int cj = st.discs.cluster[static_cast<std::size_t>(st.bonds.j[k])];
    const bool inside = ci >= 0 && ci == cj;
    INFO("bond " << st.bonds.i[k] << "-" << st.bonds.j[k] << " clusters " << ci << "," << cj);
    CHECK(dem::bond_is_intra(st, k) == inside);
    CHECK(st.bonds.pstar[k] == (st.bonds.strong[k] ? 2.0 : 0.5));
    if (st.bonds.strong[k]) CHECK(inside);
    if (inside && !st.bonds.strong[k]) ++weak_inside[ci];
  }
  for (auto [c, n] : weak_inside) {
    INFO("meso-grain " << c);
    CHECK(n <= max_weak);
  }
  // Each meso-grain is initially one piece through its strong bonds.
  const dem::Fragmentation f = dem::fragmentation(st);
  CHECK(f.meso_grains == clusters);
  CHECK(f.fragments == clusters);
  CHECK(f.released == 0);
  // No bond broke during the second (isotropic) compression.
  const dem::ContactCounts n = dem::count_contacts(st);
  CHECK(n.broken_inter + n.broken_intra == 0);
}

TEST_CASE("prepare_ve: CGM1 all weak, CGM3 all strong", "[dem][prepare]") {
  const auto [layout, strong, pstar] = GENERATE(table<dem::BondLayout, int, double>(
      {{dem::BondLayout::uniform_weak, 0, 0.5}, {dem::BondLayout::uniform_strong, 1, 2.0}}));
  CAPTURE(static_cast<int>(layout));
  dem::BondSettings b;
  b.layout = layout;
  dem::DemSettings dem;
  dem::PreparationReport rep;
  const dem::VeState st = dem::prepare_ve(small_packing(11), b, dem, dem::DriverSettings{}, &rep);
  check_isotropic(st, dem, rep);
  check_bonds_on_contacts(st, dem);
  REQUIRE(st.bonds.size() > 0);
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    INFO("bond " << k);
    CHECK(st.bonds.strong[k] == strong);
    CHECK(st.bonds.pstar[k] == pstar);
    CHECK(st.bonds.broken[k] == 0);
  }
  for (int c : st.discs.cluster) REQUIRE(c == -1);  // no meso-grains
  const dem::Fragmentation f = dem::fragmentation(st);
  CHECK(f.meso_grains == 0);
  CHECK(f.fragments == 0);
}

TEST_CASE("assign_bonds bonds exactly the touching pairs", "[dem][prepare]") {
  // Five discs in a row: 0–1 and 1–2 overlap, 2–3 is within the skin but
  // apart, 3–4 far apart. Only the touching pairs get bonds.
  const double r = 0.5e-3;
  dem::VeState st = make_state(mat(10e-3, 0, 0, 5e-3), {{1e-3, 2.5e-3, r},
                                                        {2e-3 - 1e-6, 2.5e-3, r},
                                                        {3e-3 - 2e-6, 2.5e-3, r},
                                                        {4e-3 + 5e-5, 2.5e-3, r},
                                                        {7e-3, 2.5e-3, r}});
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  rebuild(model, st);
  dem::compute_forces(model, st, false);
  REQUIRE(find_contact(st, 2, 3) >= 0);  // listed candidate
  Rng rng(1);
  dem::BondSettings b;
  b.layout = GENERATE(dem::BondLayout::uniform_weak, dem::BondLayout::uniform_strong);
  dem::assign_bonds(st, b, rng);
  REQUIRE(st.bonds.size() == 2);
  CHECK(st.bonds.i[0] == 0);
  CHECK(st.bonds.j[0] == 1);
  CHECK(st.bonds.i[1] == 1);
  CHECK(st.bonds.j[1] == 2);
  CHECK(st.contacts.bond[find_contact(st, 0, 1)] == 0);
  CHECK(st.contacts.bond[find_contact(st, 1, 2)] == 1);
  CHECK(st.contacts.bond[find_contact(st, 2, 3)] == -1);
}

TEST_CASE("prepare_ve is reproducible from its seed", "[dem][prepare][determinism]") {
  const dem::BondSettings b = grains(4, 10, 2);
  const dem::DemSettings dem;
  const dem::VeState a = dem::prepare_ve(small_packing(21), b, dem, dem::DriverSettings{});
  const dem::VeState again = dem::prepare_ve(small_packing(21), b, dem, dem::DriverSettings{});
  const dem::VeState other = dem::prepare_ve(small_packing(22), b, dem, dem::DriverSettings{});
  const std::string diff = state_differences(a, again);
  INFO("differing fields: " << diff);
  CHECK(diff.empty());
  CHECK_FALSE(same_bits(a.discs.r, other.discs.r));
  CHECK_FALSE(same_bits(a.discs.sx, other.discs.sx));
  CHECK_FALSE(state_differences(a, other).empty());
}

TEST_CASE("assign_bonds: a disc without contacts never becomes a meso-grain", "[dem][prepare]") {
  // Discs 0–1 touch, disc 2 touches nothing (a rattler). Asked for two
  // meso-grains, the only possible one is {0, 1}: a meso-grain is discs
  // linked by strong bonds, and a lone disc would count as a "released
  // grain" (a fragment of one disc) before any loading.
  const double r = 0.5e-3;
  dem::VeState st =
      make_state(mat(6e-3, 0, 0, 6e-3), {{1e-3, 1e-3, r}, {2e-3 - 1e-6, 1e-3, r}, {4e-3, 4e-3, r}});
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  rebuild(model, st);
  dem::compute_forces(model, st, false);
  REQUIRE(active_contacts(st) == 1);
  const std::uint64_t seed = GENERATE(1, 2, 3, 4);
  CAPTURE(seed);
  Rng rng(seed);
  dem::assign_bonds(st, grains(2, 5, 0), rng);
  CHECK(st.discs.cluster[2] == -1);
  const dem::Fragmentation f = dem::fragmentation(st);
  CHECK(f.released == 0);
  CHECK(f.fragments == f.meso_grains);
  CHECK(f.meso_grains == 1);
}

TEST_CASE("meso-grain geometry: the share of discs in meso-grains sets the strong bonds",
          "[dem][prepare]") {
  // The geometry keys (bonds.clusters, bonds.cluster_size, docs/scenes.md)
  // put clusters x cluster_size discs in meso-grains: a share p of the
  // packing. Bonds inside a grain are strong, all others weak, so p = 0 gives
  // no strong bond, one grain over the whole packing (and no weak link)
  // makes every bond strong, and in between the strong bonds grow with p.
  // Each grain is one connected piece through its strong bonds (grown
  // through contacts, weak links never split it), so a grain of m discs
  // holds at least m - 1 strong bonds; at most, every bond between two of
  // its discs is strong.
  const std::uint64_t seed = GENERATE(1, 2);
  CAPTURE(seed);
  dem::BondSettings none;
  none.layout = dem::BondLayout::none;
  const dem::VeState packed =
      dem::prepare_ve(small_packing(seed), none, dem::DemSettings{}, dem::DriverSettings{});
  const int n = static_cast<int>(packed.discs.size());
  const int size = 15;
  double last_share = -1;
  for (const double p : {0.0, 0.25, 0.5, 0.75}) {
    const int clusters = static_cast<int>(std::lround(p * n / size));
    CAPTURE(p, clusters);
    dem::VeState st = packed;
    Rng rng(seed);
    dem::assign_bonds(st, grains(clusters, size, 0), rng);
    REQUIRE(st.bonds.size() > 0);
    std::map<int, int> members;
    for (int c : st.discs.cluster)
      if (c >= 0) ++members[c];
    int in_grains = 0, spanning = 0;
    for (auto [c, m] : members) {
      in_grains += m;
      spanning += m - 1;
    }
    int strong = 0, same_grain = 0;
    for (std::size_t k = 0; k < st.bonds.size(); ++k) {
      const int ci = st.discs.cluster[static_cast<std::size_t>(st.bonds.i[k])];
      same_grain += ci >= 0 && ci == st.discs.cluster[static_cast<std::size_t>(st.bonds.j[k])];
      strong += st.bonds.strong[k];
    }
    const double share = static_cast<double>(strong) / static_cast<double>(st.bonds.size());
    CAPTURE(in_grains, strong, st.bonds.size());
    // The share of discs in grains is p: at most clusters x size, and at
    // 120 discs the grains grow to their size (none is hemmed in by others
    // before it is full): within one disc per grain.
    CHECK(in_grains <= clusters * size);
    CHECK(in_grains >= clusters * (size - 1));
    CHECK(strong >= spanning);
    CHECK(strong == same_grain);  // no weak link asked: every inside bond strong
    if (p == 0.0) CHECK(strong == 0);
    if (p > 0.0) CHECK(share > last_share);  // more discs in grains, more strong bonds
    // A strong bond has its two ends on discs of a grain.
    std::vector<int> ends(packed.discs.size(), 0);
    for (std::size_t k = 0; k < st.bonds.size(); ++k) {
      ++ends[static_cast<std::size_t>(st.bonds.i[k])];
      ++ends[static_cast<std::size_t>(st.bonds.j[k])];
    }
    int grain_ends = 0;
    for (std::size_t i = 0; i < ends.size(); ++i)
      grain_ends += st.discs.cluster[i] >= 0 ? ends[i] : 0;
    CHECK(2 * strong <= grain_ends);
    last_share = share;
  }
  // One grain as large as the packing: every bond strong (the force network
  // of a packing at sigma3 is one connected piece; rattlers have no bonds).
  dem::VeState st = packed;
  Rng rng(seed);
  dem::assign_bonds(st, grains(1, n, 0), rng);
  REQUIRE(st.bonds.size() > 0);
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    INFO("bond " << st.bonds.i[k] << "-" << st.bonds.j[k]);
    CHECK(st.bonds.strong[k] == 1);
  }
}

TEST_CASE("prepare_ve holds settings made in code to the scene keys' ranges", "[dem][prepare]") {
  // Below 16 discs the periodic cell grows too thin during a test
  // (docs/scenes.md): a packing made in code is refused there too, naming
  // the scene key and its range, before anything is placed.
  dem::PackingSettings few = small_packing(1);
  few.discs = 15;
  Rng rng(1);
  CHECK_THROWS_WITH(dem::place_discs(few, rng),
                    Catch::Contains("ve.discs") && Catch::Contains("[16, 100000]"));
  dem::PackingSettings wide = small_packing(1);
  wide.mean_diameter = 2e3;  // beyond the documented (0, 1000] m
  CHECK_THROWS_WITH(dem::place_discs(wide, rng), Catch::Contains("ve.mean_diameter"));
  // A meso-grain of no disc.
  dem::VeState st;
  CHECK_THROWS_WITH(dem::assign_bonds(st, grains(4, 0, 2), rng),
                    Catch::Contains("bonds.cluster_size") && Catch::Contains("[1, 100000]"));
}
