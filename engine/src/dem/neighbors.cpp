// Neighbour list of a VE in a deforming periodic cell: binning in reduced
// coordinates (bins as wide as the cut-off measured perpendicular to the
// cell edges, so any sheared cell is handled), minimum-image search, and
// transfer of contact histories from the previous list.
#include "femxdem/dem/neighbors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "femxdem/error.hpp"

namespace femxdem::dem {
namespace {

// The merge below sets the five pair fields of every new list entry by hand
// (the history fields come from the list); a pair field added to
// dem/state.hpp must be set there too.
#define FEMXDEM_COUNT_(type, name, fill) +1
static_assert(0 FEMXDEM_CONTACT_PAIR_FIELDS(FEMXDEM_COUNT_) == 5,
              "a contact pair field was added or removed: set it in rebuild_neighbors");
#undef FEMXDEM_COUNT_

inline std::uint64_t pair_key(std::int32_t i, std::int32_t j) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
         static_cast<std::uint32_t>(j);
}

// Offsets of neighbouring bins along one axis, without duplicates when the
// cell holds fewer than three bins.
int bin_offsets(int nb, int out[3]) {
  if (nb >= 3) {
    out[0] = -1;
    out[1] = 0;
    out[2] = 1;
    return 3;
  }
  out[0] = 0;
  if (nb == 2) {
    out[1] = 1;
    return 2;
  }
  return 1;
}

// Image of j closest to i, among the rounded image and its neighbours (the
// rounded one alone can be wrong in a strongly sheared cell).
void nearest_image(const Mat2& h, double dsx, double dsy, std::int32_t& shx, std::int32_t& shy,
                   double& dist2) {
  const auto kx0 = static_cast<std::int32_t>(-std::lround(dsx));
  const auto ky0 = static_cast<std::int32_t>(-std::lround(dsy));
  dist2 = INFINITY;
  for (std::int32_t ox = -1; ox <= 1; ++ox) {
    for (std::int32_t oy = -1; oy <= 1; ++oy) {
      const double ax = dsx + kx0 + ox, ay = dsy + ky0 + oy;
      const double bx = h(0, 0) * ax + h(0, 1) * ay, by = h(1, 0) * ax + h(1, 1) * ay;
      const double d2 = bx * bx + by * by;
      if (d2 < dist2) {
        dist2 = d2;
        shx = kx0 + ox;
        shy = ky0 + oy;
      }
    }
  }
}

}  // namespace

void rebuild_neighbors(const VeModel& model, VeState& st, VeWorkspace& ws) {
  DiscArrays& d = st.discs;
  const std::size_t n = d.size();
  const Mat2& h = st.h;
  for (std::size_t i = 0; i < n; ++i) {
    d.sx[i] -= std::floor(d.sx[i]);
    d.sy[i] -= std::floor(d.sy[i]);
  }

  const double skin = model.skin;
  const double cutoff = 2.0 * model.r_max + skin;
  const double area = st.area();
  const double width0 = area / h.col(1).norm();  // distance between the s_x = const edges
  const double width1 = area / h.col(0).norm();
  if (width0 < 2.0 * cutoff || width1 < 2.0 * cutoff) {
    std::ostringstream msg;
    msg << "periodic cell too thin for its discs at DEM step " << st.step << ": widths " << width0
        << " and " << width1 << " m must exceed twice the cut-off " << cutoff
        << " m (use more discs, or a less distorted cell)";
    throw SimulationError(msg.str());
  }
  const int nb0 = std::max(1, static_cast<int>(width0 / cutoff));
  const int nb1 = std::max(1, static_cast<int>(width1 / cutoff));
  // Widened before multiplying: nb0·nb1 could overflow an int for a tiny cutoff.
  ws.bin_head.assign(static_cast<std::size_t>(nb0) * static_cast<std::size_t>(nb1), -1);
  ws.bin_next.resize(n);
  auto bin_of = [&](std::size_t i, int& a, int& b) {
    a = std::min(nb0 - 1, static_cast<int>(d.sx[i] * nb0));
    b = std::min(nb1 - 1, static_cast<int>(d.sy[i] * nb1));
  };
  for (std::size_t i = n; i-- > 0;) {
    int a, b;
    bin_of(i, a, b);
    const std::size_t cell =
        static_cast<std::size_t>(a) * static_cast<std::size_t>(nb1) + static_cast<std::size_t>(b);
    ws.bin_next[i] = ws.bin_head[cell];
    ws.bin_head[cell] = static_cast<std::int32_t>(i);
  }

  // Candidate pairs within r_i + r_j + skin, found from each disc i towards j > i.
  std::vector<std::uint64_t>& keys = ws.keys;
  keys.clear();
  int off0[3], off1[3];
  const int no0 = bin_offsets(nb0, off0), no1 = bin_offsets(nb1, off1);
  for (std::size_t i = 0; i < n; ++i) {
    int a, b;
    bin_of(i, a, b);
    for (int p = 0; p < no0; ++p) {
      for (int q = 0; q < no1; ++q) {
        const int na = (a + off0[p] + nb0) % nb0, nbb = (b + off1[q] + nb1) % nb1;
        for (std::int32_t j =
                 ws.bin_head[static_cast<std::size_t>(na) * static_cast<std::size_t>(nb1) +
                             static_cast<std::size_t>(nbb)];
             j >= 0; j = ws.bin_next[static_cast<std::size_t>(j)]) {
          if (static_cast<std::size_t>(j) <= i) continue;
          std::int32_t shx, shy;
          double dist2;
          nearest_image(h, d.sx[j] - d.sx[i], d.sy[j] - d.sy[i], shx, shy, dist2);
          const double reach = d.r[i] + d.r[j] + skin;
          if (dist2 < reach * reach) keys.push_back(pair_key(static_cast<std::int32_t>(i), j));
        }
      }
    }
  }
  // Intact bonds stay listed however far they are stretched.
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    if (!st.bonds.broken[k]) keys.push_back(pair_key(st.bonds.i[k], st.bonds.j[k]));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  // Merge with the old list (sorted the same way) to carry histories over,
  // and with the bond table (sorted too) to attach intact bonds.
  const ContactArrays& old = st.contacts;
  ContactArrays& fresh = ws.scratch;
  fresh.resize(keys.size());
  std::size_t o = 0, bnd = 0;
  const BondArrays& bonds = st.bonds;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const auto i = static_cast<std::int32_t>(keys[k] >> 32);
    const auto j = static_cast<std::int32_t>(keys[k] & 0xffffffffu);
    fresh.i[k] = i;
    fresh.j[k] = j;
    double dist2;
    nearest_image(h, d.sx[j] - d.sx[i], d.sy[j] - d.sy[i], fresh.shx[k], fresh.shy[k], dist2);
    while (o < old.size() && pair_key(old.i[o], old.j[o]) < keys[k]) ++o;
    while (bnd < bonds.size() && pair_key(bonds.i[bnd], bonds.j[bnd]) < keys[k]) ++bnd;
    fresh.bond[k] = -1;
    if (bnd < bonds.size() && pair_key(bonds.i[bnd], bonds.j[bnd]) == keys[k] &&
        !bonds.broken[bnd]) {
      fresh.bond[k] = static_cast<std::int32_t>(bnd);
    }
    if (o < old.size() && pair_key(old.i[o], old.j[o]) == keys[k]) {
      // Same pair, same (unique) nearest image: its whole history carries
      // over; its real branch vector of the last evaluation is still the
      // right base for the next increment.
#define FEMXDEM_CARRY_(type, name, fill) fresh.name[k] = old.name[o];
      FEMXDEM_CONTACT_HISTORY_FIELDS(FEMXDEM_CARRY_)
#undef FEMXDEM_CARRY_
    } else {
      // A new pair starts from the list's values, and from its current
      // branch vector as the base of its first increment.
#define FEMXDEM_START_(type, name, fill) fresh.name[k] = type{fill};
      FEMXDEM_CONTACT_HISTORY_FIELDS(FEMXDEM_START_)
#undef FEMXDEM_START_
      const double ax = d.sx[j] + fresh.shx[k] - d.sx[i], ay = d.sy[j] + fresh.shy[k] - d.sy[i];
      fresh.bx[k] = h(0, 0) * ax + h(0, 1) * ay;
      fresh.by[k] = h(1, 0) * ax + h(1, 1) * ay;
    }
  }
  std::swap(st.contacts, fresh);

  st.neighbor_ref.sx = d.sx;
  st.neighbor_ref.sy = d.sy;
  st.neighbor_ref.h = h;
  st.neighbor_ref.skin = skin;
  ++st.rebuilds;
}

}  // namespace femxdem::dem
