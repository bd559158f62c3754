#include "femxdem/frame/pick.hpp"

#include <cmath>
#include <limits>

namespace femxdem::frame {

namespace {

bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

// Contains p: the inverse isoparametric map lands in the reference square;
// if Newton fails (badly distorted element), the fan of 8 triangles decides.
bool element_contains(const Q8Nodes& x, const Vec2& p, double& xi, double& eta) {
  constexpr double tol = 1e-9;
  if (q8_inverse(x, p, xi, eta)) return std::fabs(xi) <= 1 + tol && std::fabs(eta) <= 1 + tol;
  const Vec2 c = q8_map(x, 0, 0);
  for (const auto& t : kQ8Fan) {
    auto node = [&](int k) { return k == 8 ? c : x[static_cast<std::size_t>(k)]; };
    if (in_triangle(p, node(t[0]), node(t[1]), node(t[2]))) {
      xi = eta = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
  }
  return false;
}

}  // namespace

PickResult pick_gauss_point(const std::vector<Vec2>& nodes,
                            const std::vector<Q8Connectivity>& elements,
                            const std::vector<Vec2>& gauss_points, const Vec2& p) {
  PickResult r;
  r.world = p;
  const std::size_t ne = elements.size();
  if (ne == 0 || gauss_points.size() % ne != 0) return r;
  const std::size_t ngp = gauss_points.size() / ne;
  for (std::size_t e = 0; e < ne; ++e) {
    Q8Nodes x;
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    bool ok = true;
    for (int k = 0; k < 8; ++k) {
      const auto id = elements[e][static_cast<std::size_t>(k)];
      if (id < 0 || static_cast<std::size_t>(id) >= nodes.size()) ok = false;
      if (!ok) break;
      x[static_cast<std::size_t>(k)] = nodes[static_cast<std::size_t>(id)];
      lo = lo.cwiseMin(x[static_cast<std::size_t>(k)]);
      hi = hi.cwiseMax(x[static_cast<std::size_t>(k)]);
    }
    if (!ok) continue;
    const double pad = 1e-9 * (hi - lo).norm();
    if (p.x() < lo.x() - pad || p.y() < lo.y() - pad || p.x() > hi.x() + pad || p.y() > hi.y() + pad)
      continue;  // quadratic edges bulge little; the box of the 8 nodes is a cheap filter
    double xi, eta;
    if (!element_contains(x, p, xi, eta)) continue;
    r.hit = true;
    r.element = static_cast<std::int32_t>(e);
    r.xi = xi;
    r.eta = eta;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < ngp; ++g) {
      const double d = (gauss_points[e * ngp + g] - p).squaredNorm();
      if (d < best) {
        best = d;
        r.local_gp = static_cast<std::int32_t>(g);
      }
    }
    r.gauss_point = static_cast<std::int32_t>(e * ngp + static_cast<std::size_t>(r.local_gp));
    r.gp_world = gauss_points[static_cast<std::size_t>(r.gauss_point)];
    return r;
  }
  return r;
}

FieldReadout field_readout(const MacroField& field, const std::vector<Vec2>& nodes,
                           const std::vector<Q8Connectivity>& elements, const PickResult& pick) {
  FieldReadout r;
  r.location = field.location;
  if (!pick.hit) return r;
  if (field.location == FieldLocation::Gauss) {
    r.index = pick.gauss_point;
  } else {
    if (pick.element < 0 || static_cast<std::size_t>(pick.element) >= elements.size()) return r;
    double best = std::numeric_limits<double>::infinity();
    for (const std::int32_t id : elements[static_cast<std::size_t>(pick.element)]) {
      if (id < 0 || static_cast<std::size_t>(id) >= nodes.size()) continue;
      const double d = (nodes[static_cast<std::size_t>(id)] - pick.world).squaredNorm();
      if (d < best) {
        best = d;
        r.index = id;
      }
    }
  }
  if (r.index < 0 || static_cast<std::size_t>(r.index) >= field.values.size()) {
    r.index = -1;
    return r;
  }
  r.ok = true;
  r.value = field.values[static_cast<std::size_t>(r.index)];
  return r;
}

}  // namespace femxdem::frame
