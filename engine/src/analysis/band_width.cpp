#include "femxdem/analysis/band_width.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "femxdem/analysis/run_data.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/q8.hpp"
#include "femxdem/fem/strain_measures.hpp"

namespace femxdem::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The Gauss-point field of a Q8 mesh as a function of position: which
// element holds a point (its parent coordinates by Newton on the Q8 map)
// and the bilinear through the element's four Gauss values there.
class MeshField {
 public:
  MeshField(const std::vector<Vec2>& nodes,
            const std::vector<std::array<std::int32_t, 8>>& elements,
            const std::vector<double>& gauss_value)
      : value_(gauss_value) {
    for (const auto& el : elements) {
      fem::NodeCoords xe;
      Box b{1e300, 1e300, -1e300, -1e300};
      for (int a = 0; a < 8; ++a) {
        const Vec2& p = nodes.at(static_cast<std::size_t>(el[static_cast<std::size_t>(a)]));
        xe.row(a) = p.transpose();
        b = {std::min(b.xmin, p.x()), std::min(b.ymin, p.y()), std::max(b.xmax, p.x()),
             std::max(b.ymax, p.y())};
      }
      // A deformed element's curved sides may bulge a little past its nodes' box.
      const double pad = 0.05 * std::max(b.xmax - b.xmin, b.ymax - b.ymin);
      boxes_.push_back({b.xmin - pad, b.ymin - pad, b.xmax + pad, b.ymax + pad});
      coords_.push_back(xe);
    }
  }

  // The element holding p (−1 if none) and the field there (NaN if none).
  // `hint`: the element to try first (the previous sample's).
  int locate(const Vec2& p, int hint, double& value) const {
    Vec2 xi;
    if (hint >= 0 && inside(hint, p, xi)) {
      value = at(hint, xi);
      return hint;
    }
    for (int e = 0; e < static_cast<int>(coords_.size()); ++e)
      if (e != hint && inside(e, p, xi)) {
        value = at(e, xi);
        return e;
      }
    value = kNaN;
    return -1;
  }

 private:
  bool inside(int e, const Vec2& p, Vec2& xi) const {
    const Box& b = boxes_[static_cast<std::size_t>(e)];
    if (p.x() < b.xmin || p.x() > b.xmax || p.y() < b.ymin || p.y() > b.ymax) return false;
    const fem::NodeCoords& xe = coords_[static_cast<std::size_t>(e)];
    xi.setZero();
    for (int it = 0; it < 30; ++it) {
      const Vec2 r = xe.transpose() * fem::q8_shape(xi.x(), xi.y()) - p;
      const Mat2 J = xe.transpose() * fem::q8_shape_grads(xi.x(), xi.y());
      const double det = J.determinant();
      if (!(std::fabs(det) > 0)) return false;
      const Vec2 step = J.inverse() * r;
      xi -= step;
      if (!xi.allFinite() || xi.cwiseAbs().maxCoeff() > 3) return false;
      if (step.norm() < 1e-13) break;
    }
    constexpr double kTol = 1e-9;
    return std::fabs(xi.x()) <= 1 + kTol && std::fabs(xi.y()) <= 1 + kTol;
  }

  // The bilinear in (ξ, η) through the values at the 2×2 Gauss points
  // ±1/√3: the Lagrange factor of point g is (1 + 3 ξ ξ_g)/2 per direction.
  double at(int e, const Vec2& xi) const {
    double f = 0;
    for (std::size_t g = 0; g < 4; ++g) {
      const fem::GaussPoint& q = fem::kGauss2x2[g];
      f += value_[4 * static_cast<std::size_t>(e) + g] * 0.25 * (1 + 3 * xi.x() * q.xi) *
           (1 + 3 * xi.y() * q.eta);
    }
    return f;
  }

  const std::vector<double>& value_;
  std::vector<fem::NodeCoords> coords_;
  std::vector<Box> boxes_;
};

// [lo, hi] of t for which p + t·d lies in the box (lo > hi if never).
void clip(const Box& b, const Vec2& p, const Vec2& d, double& lo, double& hi) {
  lo = -1e300;
  hi = 1e300;
  const double mins[2] = {b.xmin, b.ymin}, maxs[2] = {b.xmax, b.ymax};
  for (int a = 0; a < 2; ++a) {
    if (std::fabs(d[a]) < 1e-15) {
      if (p[a] < mins[a] || p[a] > maxs[a]) lo = 1, hi = 0;
      continue;
    }
    double t0 = (mins[a] - p[a]) / d[a], t1 = (maxs[a] - p[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
}

// The crossing of `half` walking from sample k0 in direction dir (±1): the
// position t of the crossing, or NaN at a gap or the line's end first.
double crossing(const std::vector<double>& f, const std::vector<double>& t, std::size_t k0, int dir,
                double half) {
  for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(k0) + dir;
       k >= 0 && k < static_cast<std::ptrdiff_t>(f.size()); k += dir) {
    const auto i = static_cast<std::size_t>(k), prev = static_cast<std::size_t>(k - dir);
    if (std::isnan(f[i])) return kNaN;
    if (f[i] <= half) return t[prev] + (f[prev] - half) / (f[prev] - f[i]) * (t[i] - t[prev]);
  }
  return kNaN;
}

}  // namespace

FwhmWidth band_width_fwhm(const std::vector<Vec2>& nodes,
                          const std::vector<std::array<std::int32_t, 8>>& elements,
                          const std::vector<double>& gauss_value, const Band& band) {
  if (gauss_value.size() != 4 * elements.size())
    throw InputError("band width: the field must have 4 Gauss values per element (" +
                     std::to_string(gauss_value.size()) + " for " +
                     std::to_string(elements.size()) + " elements)");
  FwhmWidth out;
  if (band.empty()) {
    out.reason = "no band";
    return out;
  }
  if (band.segment.size() < 2 || !std::isfinite(band.angle_deg)) {
    out.reason = "the band's main segment has fewer than 2 elements (no angle)";
    return out;
  }
  const MeshField field(nodes, elements, gauss_value);
  const Box box = bounding_box(nodes);
  const double cell = std::sqrt((box.xmax - box.xmin) * (box.ymax - box.ymin) /
                                static_cast<double>(elements.size()));
  const double ds = cell / 20;
  const double a = band.angle_deg * std::numbers::pi / 180;
  const Vec2 normal(-std::sin(a), std::cos(a));
  std::vector<char> in_segment(elements.size(), 0);
  for (int e : band.segment) in_segment.at(static_cast<std::size_t>(e)) = 1;

  std::vector<double> widths;
  for (int e : band.segment) {
    ++out.tried;
    // The line through the element's centroid (the mean of its corners and
    // mid-side nodes' map at ξ = η = 0).
    fem::NodeCoords xe;
    for (int n = 0; n < 8; ++n)
      xe.row(n) = nodes
                      .at(static_cast<std::size_t>(
                          elements[static_cast<std::size_t>(e)][static_cast<std::size_t>(n)]))
                      .transpose();
    const Vec2 c = xe.transpose() * fem::q8_shape(0, 0);
    double lo = 0, hi = 0;
    clip(box, c, normal, lo, hi);
    std::vector<double> t, f;
    std::vector<int> owner;
    int hint = e;
    for (long k = static_cast<long>(std::ceil(lo / ds)); k * ds <= hi; ++k) {
      double v = kNaN;
      hint = field.locate(c + (static_cast<double>(k) * ds) * normal, hint, v);
      t.push_back(static_cast<double>(k) * ds);
      f.push_back(v);
      owner.push_back(hint);
    }
    std::size_t kmax = f.size();
    for (std::size_t k = 0; k < f.size(); ++k)
      if (owner[k] >= 0 && in_segment[static_cast<std::size_t>(owner[k])] &&
          (kmax == f.size() || f[k] > f[kmax]))
        kmax = k;
    if (kmax == f.size() || !(f[kmax] > 0)) continue;
    const double half = 0.5 * f[kmax];
    const double left = crossing(f, t, kmax, -1, half), right = crossing(f, t, kmax, +1, half);
    if (std::isnan(left) || std::isnan(right)) continue;
    widths.push_back(right - left);
  }
  out.lines = static_cast<int>(widths.size());
  if (widths.size() < 2) {
    out.reason = "fewer than 2 of the " + std::to_string(out.tried) +
                 " lines normal to the band fall below half their maximum on both sides "
                 "inside the specimen";
    return out;
  }
  std::sort(widths.begin(), widths.end());
  const std::size_t m = widths.size() / 2;
  out.width = widths.size() % 2 ? widths[m] : 0.5 * (widths[m - 1] + widths[m]);
  return out;
}

std::vector<double> strain_increment_invariant(const RunData& run, std::size_t s) {
  const std::vector<double>& e11 = run.at("e11", s);
  const std::vector<double>& e22 = run.at("e22", s);
  const std::vector<double>& e12 = run.at("e12", s);
  const std::vector<double> none(e11.size(), 0.0);
  const std::vector<double>& p11 = s > 0 ? run.at("e11", s - 1) : none;
  const std::vector<double>& p22 = s > 0 ? run.at("e22", s - 1) : none;
  const std::vector<double>& p12 = s > 0 ? run.at("e12", s - 1) : none;
  std::vector<double> out(e11.size());
  for (std::size_t p = 0; p < e11.size(); ++p) {
    Mat2 de;
    de << e11[p] - p11[p], e12[p] - p12[p], e12[p] - p12[p], e22[p] - p22[p];
    out[p] = fem::equivalent_deviatoric_strain(de);
  }
  return out;
}

FwhmWidth width_fwhm_at(const RunData& run, std::size_t s, const Band& band) {
  FwhmWidth none;
  if (!run.has("e11") || !run.has("e22") || !run.has("e12")) {
    none.reason = "gauss.csv has no strain columns e11, e22, e12";
    return none;
  }
  const std::vector<Vec2> nodes = run.nodes(s);
  if (nodes.empty() || run.connectivity.empty()) {
    none.reason = "no mesh file at this output step";
    return none;
  }
  return band_width_fwhm(nodes, run.connectivity, strain_increment_invariant(run, s), band);
}

}  // namespace femxdem::analysis
