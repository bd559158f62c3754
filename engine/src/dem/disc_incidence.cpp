#include "dem/disc_incidence.hpp"

#include <algorithm>
#include <cstring>

namespace femxdem::dem {
namespace {

bool built_from(const DiscIncidence& c, const std::int32_t* ci, const std::int32_t* cj,
                std::size_t nc, std::size_t n) {
  if (c.built_discs != n || c.built_i.size() != nc || c.offset.size() != n + 1) return false;
  if (nc == 0) return true;
  const std::size_t bytes = nc * sizeof(std::int32_t);
  return std::memcmp(c.built_i.data(), ci, bytes) == 0 &&
         std::memcmp(c.built_j.data(), cj, bytes) == 0;
}

}  // namespace

const DiscIncidence& update_disc_incidence(DiscIncidence& c, const std::int32_t* ci,
                                           const std::int32_t* cj, std::size_t nc, std::size_t n) {
  if (built_from(c, ci, cj, nc, n)) return c;
  // Invalid until rebuilt whole: an allocation that throws below must not
  // leave half-built lists that the next call would take as current.
  c.built_discs = static_cast<std::size_t>(-1);
  // Each disc's entries in pair order: for pair k, its i side before its j
  // side (the order the reference adds them in, which matters only for a
  // pair of a disc with itself, never listed).
  std::vector<std::int32_t> degree(n, 0);
  for (std::size_t k = 0; k < nc; ++k) {
    ++degree[static_cast<std::size_t>(ci[k])];
    ++degree[static_cast<std::size_t>(cj[k])];
  }
  std::vector<std::int32_t> start(n + 1, 0);
  for (std::size_t d = 0; d < n; ++d) start[d + 1] = start[d] + degree[d];
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::int32_t> by_disc(2 * nc);
  const auto inc = static_cast<std::int32_t>(nc);
  for (std::size_t k = 0; k < nc; ++k) {
    const auto kk = static_cast<std::int32_t>(k);
    by_disc[static_cast<std::size_t>(fill[static_cast<std::size_t>(ci[k])]++)] = kk;
    by_disc[static_cast<std::size_t>(fill[static_cast<std::size_t>(cj[k])]++)] = inc + kk;
  }
  // Slots: discs by degree, stably.
  c.disc.resize(n);
  for (std::size_t d = 0; d < n; ++d) c.disc[d] = static_cast<std::int32_t>(d);
  std::stable_sort(c.disc.begin(), c.disc.end(), [&](std::int32_t a, std::int32_t b) {
    return degree[static_cast<std::size_t>(a)] < degree[static_cast<std::size_t>(b)];
  });
  c.offset.assign(n + 1, 0);
  c.entry.resize(2 * nc);
  std::size_t e = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const auto d = static_cast<std::size_t>(c.disc[m]);
    for (std::int32_t s = start[d]; s < start[d + 1]; ++s)
      c.entry[e++] = by_disc[static_cast<std::size_t>(s)];
    c.offset[m + 1] = static_cast<std::int32_t>(e);
  }
  c.built_i.assign(ci, ci + nc);
  c.built_j.assign(cj, cj + nc);
  c.built_discs = n;
  return c;
}

}  // namespace femxdem::dem
