#pragma once
// Hand-built Volume Element states for the DEM unit tests (tests/unit/dem_*.cpp).
// Everything is built from the public engine API: VeState + DiscArrays::resize,
// assign_disc_masses, make_ve_model, rebuild_neighbors, compute_forces.
#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "dem/forces.hpp"
#include "femxdem/dem/model.hpp"
#include "femxdem/dem/neighbors.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/dem/step.hpp"

namespace dem_test {

using femxdem::Mat2;
using femxdem::Vec2;
namespace dem = femxdem::dem;
using femxdem::dem::VeState;

constexpr double pi = std::numbers::pi;

struct DiscSpec {
  double x = 0, y = 0;  // real position [m]
  double r = 0;         // radius [m]
  int cluster = -1;
};

inline Mat2 mat(double a00, double a01, double a10, double a11) {
  Mat2 m;
  m << a00, a01, a10, a11;
  return m;
}

inline Mat2 rotation(double theta) {
  return mat(std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta));
}

// A state with discs at the given real positions (s = h⁻¹·x), solid masses.
inline dem::VeState make_state(const Mat2& h, const std::vector<DiscSpec>& discs,
                               double density = 2650) {
  dem::VeState st;
  st.h = h;
  st.h_origin = h;
  st.discs.resize(discs.size());
  const Mat2 g = h.inverse();
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const Vec2 s = g * Vec2(discs[i].x, discs[i].y);
    st.discs.sx[i] = s.x();
    st.discs.sy[i] = s.y();
    st.discs.r[i] = discs[i].r;
    st.discs.cluster[i] = discs[i].cluster;
  }
  femxdem::dem::assign_disc_masses(st.discs, density);
  return st;
}

// Sets disc i at reduced coordinates (sx, sy).
inline void place(dem::VeState& st, std::size_t i, double sx, double sy) {
  st.discs.sx[i] = sx;
  st.discs.sy[i] = sy;
}

// Regular triangular lattice of nx × ny sites (ny even, so the rectangular
// cell nx·a × ny·(√3/2)·a is exactly periodic), discs of radius r at spacing a,
// the whole cell then mapped by `pre` (e.g. a rotation).
inline dem::VeState hex_lattice(int nx, int ny, double a, double r,
                                const Mat2& pre = Mat2::Identity(), double density = 2650) {
  dem::VeState st;
  const Mat2 h0 = mat(nx * a, 0.0, 0.0, ny * a * std::sqrt(3.0) / 2.0);
  st.h = pre * h0;
  st.h_origin = st.h;
  st.discs.resize(static_cast<std::size_t>(nx * ny));
  std::size_t k = 0;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix, ++k) {
      st.discs.sx[k] = (ix + 0.5 * (iy % 2) + 0.25) / nx;
      st.discs.sy[k] = (iy + 0.5) / ny;
      st.discs.r[k] = r;
    }
  }
  femxdem::dem::assign_disc_masses(st.discs, density);
  return st;
}

inline void rebuild(const femxdem::dem::VeModel& model, dem::VeState& st) {
  femxdem::dem::VeWorkspace ws;
  femxdem::dem::rebuild_neighbors(model, st, ws);
}

// Index of the listed pair (i, j) in the contact arrays, −1 if not listed.
inline int find_contact(const dem::VeState& st, int i, int j) {
  if (i > j) std::swap(i, j);
  for (std::size_t k = 0; k < st.contacts.size(); ++k) {
    if (st.contacts.i[k] == i && st.contacts.j[k] == j) return static_cast<int>(k);
  }
  return -1;
}

inline int active_contacts(const dem::VeState& st) {
  int n = 0;
  for (auto a : st.contacts.active) n += a;
  return n;
}

// Real branch vector of listed pair k: h·(s_j + (shx, shy) − s_i).
inline Vec2 branch(const dem::VeState& st, std::size_t k) {
  const auto i = static_cast<std::size_t>(st.contacts.i[k]);
  const auto j = static_cast<std::size_t>(st.contacts.j[k]);
  return st.h * Vec2(st.discs.sx[j] + st.contacts.shx[k] - st.discs.sx[i],
                     st.discs.sy[j] + st.contacts.shy[k] - st.discs.sy[i]);
}

// ---- bit-for-bit comparison of states -------------------------------------

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline bool same_bits(const Mat2& a, const Mat2& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}

template <class T>
requires std::is_arithmetic_v<T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Empty string when every field of the two states is bit-identical; else the
// names of the fields that differ ("discs.vx contacts.ft "). Every field of
// the field lists (dem/state.hpp), so a new field is compared too.
inline std::string state_differences(const dem::VeState& a, const dem::VeState& b) {
  std::ostringstream out;
  dem::for_each_leaf(
      [&](dem::FieldName name, const auto& x, const auto& y) {
        if (!same_bits(x, y)) out << name.str() << ' ';
      },
      a, b);
  return out.str();
}

}  // namespace dem_test
