#include "femxdem/dem/prepare.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "dem/forces.hpp"
#include "femxdem/dem/neighbors.hpp"
#include "femxdem/error.hpp"

namespace femxdem::dem {
namespace {

// Contacts as an adjacency list (force-carrying pairs only).
std::vector<std::vector<std::int32_t>> contact_graph(const VeState& st) {
  std::vector<std::vector<std::int32_t>> adj(st.discs.size());
  for (std::size_t k = 0; k < st.contacts.size(); ++k) {
    if (!st.contacts.active[k]) continue;
    adj[static_cast<std::size_t>(st.contacts.i[k])].push_back(st.contacts.j[k]);
    adj[static_cast<std::size_t>(st.contacts.j[k])].push_back(st.contacts.i[k]);
  }
  return adj;
}

// Meso-grains grown round-robin from random seeds through the contact
// graph, one disc per grain per round, so grains end up of similar size.
void grow_meso_grains(VeState& st, const BondSettings& b, Rng& rng) {
  const std::size_t n = st.discs.size();
  auto& cluster = st.discs.cluster;
  std::fill(cluster.begin(), cluster.end(), -1);
  const auto adj = contact_graph(st);
  std::vector<std::vector<std::int32_t>> members;
  for (int c = 0; c < b.clusters; ++c) {
    std::vector<std::int32_t> free;
    for (std::size_t i = 0; i < n; ++i) {
      if (cluster[i] >= 0) continue;
      bool touches_grain = false;
      for (auto j : adj[i]) touches_grain |= cluster[static_cast<std::size_t>(j)] >= 0;
      // A disc without contacts (a rattler) cannot seed a grain: it would
      // stay a lone, unbonded "meso-grain" counted as released from the start.
      if (!touches_grain && !adj[i].empty()) free.push_back(static_cast<std::int32_t>(i));
    }
    if (free.empty()) break;
    const std::int32_t seed = free[rng.below(free.size())];
    cluster[static_cast<std::size_t>(seed)] = c;
    members.push_back({seed});
  }
  bool grew = true;
  while (grew) {
    grew = false;
    for (std::size_t c = 0; c < members.size(); ++c) {
      if (static_cast<int>(members[c].size()) >= b.cluster_size) continue;
      std::vector<std::int32_t> frontier;
      for (auto i : members[c]) {
        for (auto j : adj[static_cast<std::size_t>(i)]) {
          if (cluster[static_cast<std::size_t>(j)] < 0) frontier.push_back(j);
        }
      }
      std::sort(frontier.begin(), frontier.end());
      frontier.erase(std::unique(frontier.begin(), frontier.end()), frontier.end());
      if (frontier.empty()) continue;
      const std::int32_t pick = frontier[rng.below(frontier.size())];
      cluster[static_cast<std::size_t>(pick)] = static_cast<std::int32_t>(c);
      members[c].push_back(pick);
      grew = true;
    }
  }
  // A seed whose neighbours were all taken stays alone: dissolve such grains
  // and renumber the rest so grain ids stay contiguous.
  std::int32_t next = 0;
  for (const auto& m : members) {
    const std::int32_t id = m.size() >= 2 ? next++ : -1;
    for (auto i : m) cluster[static_cast<std::size_t>(i)] = id;
  }
}

// True if the grain's discs stay connected through its strong bonds when
// bond `skip` is left out.
bool grain_connected_without(const VeState& st, std::int32_t grain, std::size_t skip) {
  const std::size_t n = st.discs.size();
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::int32_t x) {
    while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)];
    return x;
  };
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    if (k == skip || !st.bonds.strong[k]) continue;
    if (st.discs.cluster[static_cast<std::size_t>(st.bonds.i[k])] != grain) continue;
    if (st.discs.cluster[static_cast<std::size_t>(st.bonds.j[k])] != grain) continue;
    parent[static_cast<std::size_t>(root(st.bonds.i[k]))] = root(st.bonds.j[k]);
  }
  std::int32_t first = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (st.discs.cluster[i] != grain) continue;
    const std::int32_t r = root(static_cast<std::int32_t>(i));
    if (first < 0) first = r;
    if (r != first) return false;
  }
  return true;
}

}  // namespace

VeState place_discs(const PackingSettings& p, Rng& rng) {
  FEMXDEM_CHECK_SETTINGS("ve", p, FEMXDEM_PACKING_SETTINGS);  // as a scene's, for code's
  VeState st;
  const auto n = static_cast<std::size_t>(p.discs);
  st.discs.resize(n);
  const double r_min = p.mean_diameter / (1.0 + p.radius_ratio);
  const double r_max = p.radius_ratio * r_min;
  double solid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    st.discs.r[i] = rng.uniform(r_min, r_max);
    solid += std::numbers::pi * st.discs.r[i] * st.discs.r[i];
  }
  const double side = std::sqrt(solid / p.initial_packing_fraction);
  st.h = Mat2::Identity() * side;
  // Random sequential addition, largest discs first so they find room.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return st.discs.r[a] > st.discs.r[b]; });
  std::vector<std::size_t> placed;
  for (std::size_t i : order) {
    bool ok = false;
    for (int attempt = 0; attempt < 100000 && !ok; ++attempt) {
      const double sx = rng.uniform(), sy = rng.uniform();
      ok = true;
      for (std::size_t j : placed) {
        double dx = sx - st.discs.sx[j], dy = sy - st.discs.sy[j];
        dx -= std::round(dx);
        dy -= std::round(dy);
        const double rr = st.discs.r[i] + st.discs.r[j];
        if ((dx * dx + dy * dy) * side * side < rr * rr) {
          ok = false;
          break;
        }
      }
      if (ok) {
        st.discs.sx[i] = sx;
        st.discs.sy[i] = sy;
      }
    }
    if (!ok) {
      throw InputError(
          "ve.initial_packing_fraction = " + std::to_string(p.initial_packing_fraction) +
          ": random placement found no room; use a value in (0.01, 0.45]");
    }
    placed.push_back(i);
  }
  st.h_origin = st.h;
  return st;
}

void assign_bonds(VeState& st, const BondSettings& b, Rng& rng) {
  FEMXDEM_CHECK_SETTINGS("bonds", b, FEMXDEM_BOND_SETTINGS);  // as a scene's, for code's
  st.bonds = BondArrays{};
  std::fill(st.discs.cluster.begin(), st.discs.cluster.end(), -1);
  if (b.layout == BondLayout::none) return;
  if (b.layout == BondLayout::meso_grains) grow_meso_grains(st, b, rng);
  ContactArrays& c = st.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.active[k]) continue;
    bool strong = b.layout == BondLayout::uniform_strong;
    if (b.layout == BondLayout::meso_grains) {
      const auto ci = st.discs.cluster[static_cast<std::size_t>(c.i[k])];
      strong = ci >= 0 && ci == st.discs.cluster[static_cast<std::size_t>(c.j[k])];
    }
    c.bond[k] = static_cast<std::int32_t>(st.bonds.size());
    st.bonds.push(c.i[k], c.j[k], strong ? b.strong_pstar : b.weak_pstar, strong);
  }
  if (b.layout != BondLayout::meso_grains) return;
  // A few random weak links inside each meso-grain (paper §3.1), never one
  // that would split the grain: each grain starts as one fragment.
  const int grains = 1 + *std::max_element(st.discs.cluster.begin(), st.discs.cluster.end());
  for (int g = 0; g < grains; ++g) {
    const auto count =
        static_cast<int>(rng.below(static_cast<std::uint64_t>(b.max_weak_in_cluster) + 1));
    for (int w = 0; w < count; ++w) {
      std::vector<std::size_t> eligible;
      for (std::size_t k = 0; k < st.bonds.size(); ++k) {
        if (!st.bonds.strong[k] || st.discs.cluster[static_cast<std::size_t>(st.bonds.i[k])] != g)
          continue;
        if (grain_connected_without(st, g, k)) eligible.push_back(k);
      }
      if (eligible.empty()) break;
      const std::size_t k = eligible[rng.below(eligible.size())];
      st.bonds.strong[k] = 0;
      st.bonds.pstar[k] = b.weak_pstar;
    }
  }
}

VeState prepare_ve(const PackingSettings& packing, const BondSettings& bonds,
                   const DemSettings& dem, const DriverSettings& loading_driver,
                   PreparationReport* report) {
  // The compressions always run to equilibrium, whatever the loading does.
  DriverSettings driver = loading_driver;
  driver.fixed_relax_steps = 0;
  Rng rng(packing.seed);
  VeState st = place_discs(packing, rng);
  assign_disc_masses(st.discs, dem.density);
  StressControl iso;
  iso.held = {true, true};
  iso.target = {-dem.sigma3, -dem.sigma3};
  iso.hold_shear = true;
  PreparationReport rep;
  VeWorkspace ws;

  // 1. Frictionless, cohesionless isotropic compression to σ3.
  DemSettings loose = dem;
  loose.friction = 0.0;
  loose.bonds = false;
  loose.rolling = false;  // μr = μ·l = 0: rolling resistance would carry nothing
  const VeModel loose_model = make_ve_model(loose, st.discs);
  rebuild_neighbors(loose_model, st, ws);
  auto r1 = relax_to_stress(loose_model, st, ws, driver, iso, packing.max_compression_steps);
  rep.first_compression_steps = r1.relax_steps;
  rep.capped |= r1.capped;

  // 2. Bonds on the contacts present now.
  assign_bonds(st, bonds, rng);
  rep.bonds = static_cast<int>(st.bonds.size());

  // 3. Second isotropic compression with cohesion and the working friction.
  const VeModel model = make_ve_model(dem, st.discs);
  auto r2 = relax_to_stress(model, st, ws, driver, iso, packing.max_compression_steps);
  rep.second_compression_steps = r2.relax_steps;
  rep.capped |= r2.capped;

  for (std::size_t i = 0; i < st.discs.size(); ++i) {
    st.discs.vx[i] = st.discs.vy[i] = st.discs.omega[i] = 0.0;
  }
  st.h_origin = st.h;
  if (report) *report = rep;
  return st;
}

}  // namespace femxdem::dem
