#include "femxdem/analysis/band.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "femxdem/error.hpp"

namespace femxdem::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / std::numbers::pi;

// The connected part of `els` with the largest area (ties: the one holding
// the lowest element index), and how many parts there are. Neighbours:
// centroids closer than 1.7 cell sizes (band.hpp).
std::vector<int> main_segment(const std::vector<Vec2>& c, const std::vector<double>& area,
                              const Box& box, const std::vector<int>& els, int& parts) {
  const double cell = std::sqrt((box.xmax - box.xmin) * (box.ymax - box.ymin) /
                                static_cast<double>(std::max<std::size_t>(1, c.size())));
  const double reach2 = (1.7 * cell) * (1.7 * cell);
  std::vector<int> part(els.size(), -1);
  std::vector<double> part_area;
  for (std::size_t seed = 0; seed < els.size(); ++seed) {
    if (part[seed] >= 0) continue;
    const int id = static_cast<int>(part_area.size());
    part_area.push_back(0);
    std::vector<std::size_t> stack{seed};
    part[seed] = id;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const auto ei = static_cast<std::size_t>(els[i]);
      part_area[static_cast<std::size_t>(id)] += area[ei];
      for (std::size_t j = 0; j < els.size(); ++j)
        if (part[j] < 0 && (c[static_cast<std::size_t>(els[j])] - c[ei]).squaredNorm() < reach2) {
          part[j] = id;
          stack.push_back(j);
        }
    }
  }
  parts = static_cast<int>(part_area.size());
  // Parts are numbered in order of their lowest element: max_element keeps the first of ties.
  const int best =
      static_cast<int>(std::max_element(part_area.begin(), part_area.end()) - part_area.begin());
  std::vector<int> out;
  for (std::size_t i = 0; i < els.size(); ++i)
    if (part[i] == best) out.push_back(els[i]);
  return out;
}
}  // namespace

double chord_length(const Box& b, const Vec2& p, double angle_deg) {
  if (p.x() < b.xmin || p.x() > b.xmax || p.y() < b.ymin || p.y() > b.ymax) return 0;
  const Vec2 d(std::cos(angle_deg / kDeg), std::sin(angle_deg / kDeg));
  // Slab clipping of p + t·d against the box: t in [lo, hi].
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  const double mins[2] = {b.xmin, b.ymin}, maxs[2] = {b.xmax, b.ymax};
  for (int a = 0; a < 2; ++a) {
    if (std::fabs(d[a]) < 1e-15) continue;
    double t0 = (mins[a] - p[a]) / d[a], t1 = (maxs[a] - p[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return std::max(0.0, hi - lo);
}

Band detect_band(const std::vector<Vec2>& c, const std::vector<double>& v,
                 const std::vector<double>& area, const Box& box, double k) {
  if (c.size() != v.size() || c.size() != area.size())
    throw InputError("band: centroids, values and areas differ in size");
  Band band;
  const std::size_t n = v.size();
  double mean = 0, sq = 0;
  for (double x : v) mean += x;
  mean = n ? mean / static_cast<double>(n) : 0;
  for (double x : v) sq += (x - mean) * (x - mean);
  const double sd = n ? std::sqrt(sq / static_cast<double>(n)) : 0;
  band.threshold = mean + k * sd;
  band.angle_deg = band.width = band.length = kNaN;
  if (!(sd > 1e-12 * std::fabs(mean))) return band;
  for (std::size_t e = 0; e < n; ++e)
    if (v[e] > band.threshold) band.elements.push_back(static_cast<int>(e));
  if (band.elements.empty()) return band;
  band.segment = main_segment(c, area, box, band.elements, band.segments);
  for (int e : band.segment) {
    band.area += area[static_cast<std::size_t>(e)];
    band.centre += area[static_cast<std::size_t>(e)] * c[static_cast<std::size_t>(e)];
  }
  band.centre /= band.area;
  if (band.segment.size() < 2) return band;
  // Principal axis of the area-weighted centroid moment of `els` about `centre`.
  auto axis = [&](const std::vector<int>& els, const Vec2& centre) {
    Mat2 m = Mat2::Zero();
    for (int e : els) {
      const Vec2 d = c[static_cast<std::size_t>(e)] - centre;
      m += area[static_cast<std::size_t>(e)] * d * d.transpose();
    }
    // Major axis of the symmetric 2×2 moment: 2θ = atan2(2 m_xy, m_xx − m_yy).
    double a = 0.5 * std::atan2(2.0 * m(0, 1), m(0, 0) - m(1, 1)) * kDeg;
    if (a < 0) a += 180.0;
    if (a >= 180.0 - 1e-9) a = 0;  // the same axis; keeps the result in [0, 180) as printed
    return a;
  };
  double a = axis(band.segment, band.centre);
  // Where the band meets the specimen's edge obliquely its ends are cut
  // askew, which tilts the axis of the whole set by O(width/length). Refit on
  // the band's middle part: drop the elements within the cut length of either
  // end (width·max(|tan|, |cot|) of the angle to the box sides, at most a
  // quarter of the chord each side).
  const double chord0 = chord_length(box, band.centre, a);
  if (chord0 > 0) {
    const double w0 = band.area / chord0, t = std::fabs(std::tan(a / kDeg));
    const double cut = std::min(w0 * std::max(t, t > 0 ? 1.0 / t : 1e300), 0.25 * chord0);
    const Vec2 d(std::cos(a / kDeg), std::sin(a / kDeg));
    std::vector<int> middle;
    for (int e : band.segment)
      if (std::fabs((c[static_cast<std::size_t>(e)] - band.centre).dot(d)) <= 0.5 * chord0 - cut)
        middle.push_back(e);
    if (middle.size() >= 2) {
      double am = 0;
      Vec2 cm = Vec2::Zero();
      for (int e : middle) {
        am += area[static_cast<std::size_t>(e)];
        cm += area[static_cast<std::size_t>(e)] * c[static_cast<std::size_t>(e)];
      }
      a = axis(middle, cm / am);
    }
  }
  band.angle_deg = a;
  band.length = chord_length(box, band.centre, a);
  band.width = band.length > 0 ? band.area / band.length : kNaN;
  return band;
}

Box bounding_box(const std::vector<Vec2>& points) {
  Box box{1e300, 1e300, -1e300, -1e300};
  for (const Vec2& p : points) {
    box.xmin = std::min(box.xmin, p.x());
    box.ymin = std::min(box.ymin, p.y());
    box.xmax = std::max(box.xmax, p.x());
    box.ymax = std::max(box.ymax, p.y());
  }
  return box;
}

Band detect_band_on_mesh(const std::vector<Vec2>& nodes,
                         const std::vector<std::array<std::int32_t, 8>>& elements,
                         const std::vector<Vec2>& gauss, const std::vector<double>& gauss_value,
                         double k) {
  if (gauss.size() != gauss_value.size() || gauss.size() % 4)
    throw InputError("band: Gauss positions and values must be 4 per element");
  const std::size_t ne = gauss.size() / 4;
  std::vector<Vec2> c(ne, Vec2::Zero());
  std::vector<double> v(ne, 0.0), area(ne, 1.0);
  for (std::size_t p = 0; p < gauss.size(); ++p) {
    c[p / 4] += 0.25 * gauss[p];
    v[p / 4] += 0.25 * gauss_value[p];
  }
  Box box;
  if (!nodes.empty() && elements.size() == ne) {
    box = bounding_box(nodes);
    for (std::size_t e = 0; e < ne; ++e) {
      std::array<Vec2, 8> xe;
      for (std::size_t i = 0; i < 8; ++i)
        xe[i] = nodes.at(static_cast<std::size_t>(elements[e][i]));
      area[e] = q8_polygon_area(xe);
    }
  } else {
    // The centroids' box is half a cell short of the specimen on every side:
    // grow it by half the spacing (the median nearest-neighbour distance, the
    // cell size of a structured square mesh) so that the cell size the
    // segment search derives from the box is the mesh's.
    box = bounding_box(c);
    std::vector<double> nearest;
    for (std::size_t i = 0; i < ne; ++i) {
      double d2 = 1e300;
      for (std::size_t j = 0; j < ne; ++j)
        if (j != i) d2 = std::min(d2, (c[i] - c[j]).squaredNorm());
      if (d2 < 1e300) nearest.push_back(std::sqrt(d2));
    }
    if (!nearest.empty()) {
      std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
      const double half = 0.5 * nearest[nearest.size() / 2];
      box = {box.xmin - half, box.ymin - half, box.xmax + half, box.ymax + half};
    }
  }
  return detect_band(c, v, area, box, k);
}

std::vector<std::array<std::int32_t, 3>> outline_sides(
    const std::vector<std::array<std::int32_t, 8>>& elements, const std::vector<int>& set) {
  // A side is identified by its mid-side node (unique to the side in a Q8 mesh).
  std::map<std::int32_t, std::pair<int, std::array<std::int32_t, 3>>> sides;
  for (int e : set) {
    if (e < 0 || static_cast<std::size_t>(e) >= elements.size())
      throw InputError("band outline: element " + std::to_string(e + 1) + " is not in the mesh");
    const auto& el = elements[static_cast<std::size_t>(e)];
    for (int s = 0; s < 4; ++s) {
      auto& entry = sides[el[static_cast<std::size_t>(s) + 4]];
      ++entry.first;
      entry.second = {el[static_cast<std::size_t>(s)], el[static_cast<std::size_t>(s) + 4],
                      el[static_cast<std::size_t>((s + 1) % 4)]};
    }
  }
  std::vector<std::array<std::int32_t, 3>> out;
  for (const auto& [mid, entry] : sides)
    if (entry.first == 1) out.push_back(entry.second);
  return out;
}

double q8_polygon_area(const std::array<Vec2, 8>& x) {
  static constexpr int kOrder[8] = {0, 4, 1, 5, 2, 6, 3, 7};
  double a = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec2& p = x[static_cast<std::size_t>(kOrder[k])];
    const Vec2& q = x[static_cast<std::size_t>(kOrder[(k + 1) % 8])];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::fabs(a);
}

}  // namespace femxdem::analysis
