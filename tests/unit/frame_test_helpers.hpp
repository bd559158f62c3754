#pragma once
// Small hand-made inputs for the frame-data tests (no engine calls).
#include <cmath>
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/frame/q8.hpp"

namespace frame_test {

namespace dem = femxdem::dem;
using femxdem::Vec2;
using femxdem::frame::Q8Connectivity;

// A structured nx × ny mesh of Q8 elements on [0, w] × [0, h], node ids laid
// out on a (2nx+1) × (2ny+1) grid (the grid's cell centres are unused), and
// 2×2 Gauss points per element in tensor order.
struct Mesh {
  std::vector<Vec2> nodes;
  std::vector<Q8Connectivity> elements;
  std::vector<Vec2> gauss;
};

inline Mesh structured_mesh(int nx, int ny, double w, double h) {
  Mesh m;
  const int gx = 2 * nx + 1, gy = 2 * ny + 1;
  for (int j = 0; j < gy; ++j)
    for (int i = 0; i < gx; ++i) m.nodes.emplace_back(w * i / (gx - 1), h * j / (gy - 1));
  auto id = [gx](int i, int j) { return static_cast<std::int32_t>(j * gx + i); };
  const double g = 1 / std::sqrt(3.0);
  for (int ey = 0; ey < ny; ++ey)
    for (int ex = 0; ex < nx; ++ex) {
      const int i = 2 * ex, j = 2 * ey;
      m.elements.push_back({id(i, j), id(i + 2, j), id(i + 2, j + 2), id(i, j + 2), id(i + 1, j),
                            id(i + 2, j + 1), id(i + 1, j + 2), id(i, j + 1)});
      const double cx = w * (ex + 0.5) / nx, cy = h * (ey + 0.5) / ny;
      const double hx = 0.5 * w / nx, hy = 0.5 * h / ny;
      for (double b : {-g, g})
        for (double a : {-g, g}) m.gauss.emplace_back(cx + a * hx, cy + b * hy);
    }
  return m;
}

// Appends one element to every array of a field list, with the list's value
// for a new element (header-only, no engine call), so the arrays of a group
// stay the same length whatever fields the lists hold.
#define FRAME_TEST_PUSH_(type, name, fill) group.name.push_back(type{fill});

// Pushes one disc; the fields not given keep their list values.
inline void add_disc(femxdem::dem::VeState& s, double sx, double sy, double r, int cluster = -1) {
  auto& group = s.discs;
  FEMXDEM_DISC_FIELDS(FRAME_TEST_PUSH_)
  group.sx.back() = sx;
  group.sy.back() = sy;
  group.r.back() = r;
  group.cluster.back() = cluster;
}

inline int add_bond(femxdem::dem::VeState& s, int i, int j, bool strong, bool broken) {
  auto& group = s.bonds;
  FEMXDEM_BOND_FIELDS(FRAME_TEST_PUSH_)
  group.i.back() = i;
  group.j.back() = j;
  group.pstar.back() = strong ? 2.0 : 0.5;
  group.strong.back() = strong ? 1 : 0;
  group.broken.back() = broken ? 1 : 0;
  group.broken_step.back() = broken ? 10 : -1;
  return static_cast<int>(group.size()) - 1;
}

inline void add_contact(femxdem::dem::VeState& s, int i, int j, int shx, int shy, int bond,
                        bool active, double fn) {
  auto& group = s.contacts;
  FEMXDEM_CONTACT_FIELDS(FRAME_TEST_PUSH_)
  group.i.back() = i;
  group.j.back() = j;
  group.shx.back() = shx;
  group.shy.back() = shy;
  group.bond.back() = bond;
  group.active.back() = active ? 1 : 0;
  group.fn.back() = fn;
}

#undef FRAME_TEST_PUSH_

}  // namespace frame_test
