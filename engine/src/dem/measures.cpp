#include "femxdem/dem/measures.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

namespace femxdem::dem {

bool bond_is_intra(const VeState& st, std::size_t k) {
  const std::int32_t ci = st.discs.cluster[static_cast<std::size_t>(st.bonds.i[k])];
  const std::int32_t cj = st.discs.cluster[static_cast<std::size_t>(st.bonds.j[k])];
  return ci >= 0 && ci == cj;
}

ContactCounts count_contacts(const VeState& st) {
  ContactCounts n;
  const ContactArrays& c = st.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.active[k]) continue;
    ++n.contacts;
    const std::int32_t b = c.bond[k];
    if (b < 0) {
      ++n.unbonded;
    } else if (st.bonds.strong[static_cast<std::size_t>(b)]) {
      ++n.strong_bonds;
    } else {
      ++n.weak_bonds;
    }
  }
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    if (!st.bonds.broken[k]) continue;
    if (bond_is_intra(st, k))
      ++n.broken_intra;
    else
      ++n.broken_inter;
  }
  return n;
}

namespace {
std::int32_t find_root(std::vector<std::int32_t>& parent, std::int32_t x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}
}  // namespace

Fragmentation fragmentation(const VeState& st) {
  const std::size_t n = st.discs.size();
  Fragmentation f;
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    if (st.bonds.broken[k] || !st.bonds.strong[k] || !bond_is_intra(st, k)) continue;
    const std::int32_t a = find_root(parent, st.bonds.i[k]);
    const std::int32_t b = find_root(parent, st.bonds.j[k]);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<std::int32_t> id_of_root(n, -1);
  std::vector<int> size_of_fragment;
  std::int32_t max_cluster = -1;
  f.fragment_of_disc.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (st.discs.cluster[i] < 0) continue;
    max_cluster = std::max(max_cluster, st.discs.cluster[i]);
    const auto root = static_cast<std::size_t>(find_root(parent, static_cast<std::int32_t>(i)));
    if (id_of_root[root] < 0) {
      id_of_root[root] = static_cast<std::int32_t>(size_of_fragment.size());
      size_of_fragment.push_back(0);
    }
    f.fragment_of_disc[i] = id_of_root[root];
    ++size_of_fragment[static_cast<std::size_t>(id_of_root[root])];
  }
  f.meso_grains = max_cluster + 1;
  f.fragments = static_cast<int>(size_of_fragment.size());
  for (int s : size_of_fragment) f.released += (s == 1);
  return f;
}

double void_ratio(const VeState& st) {
  double solid = 0;
  for (double r : st.discs.r) solid += std::numbers::pi * r * r;
  return (st.area() - solid) / solid;
}

double coordination(const VeState& st) {
  int active = 0;
  for (auto a : st.contacts.active) active += a;
  return st.discs.size() ? 2.0 * active / static_cast<double>(st.discs.size()) : 0.0;
}

std::array<int, 36> contact_normal_histogram(const VeState& st) {
  std::array<int, 36> bins{};
  const ContactArrays& c = st.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.active[k]) continue;
    double deg = std::atan2(c.by[k], c.bx[k]) * 180.0 / std::numbers::pi;
    if (deg < 0) deg += 360.0;
    const int b = static_cast<int>(deg / 10.0) % 36;
    ++bins[static_cast<std::size_t>(b)];
    ++bins[static_cast<std::size_t>((b + 18) % 36)];
  }
  return bins;
}

PrincipalStress principal_stress(const Mat2& sigma) {
  const double sxx = -sigma(0, 0), syy = -sigma(1, 1);
  const double sxy = -0.5 * (sigma(0, 1) + sigma(1, 0));
  const double centre = 0.5 * (sxx + syy);
  const double radius = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  return {centre + radius, centre - radius, 2.0 * radius};
}

}  // namespace femxdem::dem
