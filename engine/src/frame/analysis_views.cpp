#include "femxdem/frame/analysis_views.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "femxdem/analysis/band.hpp"
#include "femxdem/dem/measures.hpp"
#include "femxdem/fem/non_coaxiality.hpp"

namespace femxdem::frame {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;
constexpr Rgba kRing{200, 200, 200, 255};
V2 v2(const Vec2& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}
}  // namespace

PlotSeries rose_series(const std::array<double, 36>& bins, std::string label, Rgba color) {
  PlotSeries s;
  s.label = std::move(label);
  s.color = color;
  s.closed = true;
  for (int k = 0; k < 36; ++k) {
    const double r =
        std::isfinite(bins[static_cast<std::size_t>(k)]) ? bins[static_cast<std::size_t>(k)] : 0;
    for (int t = 0; t <= 4; ++t) {  // the arc of the bin, 5 points
      const double a = (10.0 * k + 2.5 * t) * kRad;
      s.x.push_back(r * std::cos(a));
      s.y.push_back(r * std::sin(a));
    }
  }
  return s;
}

PlotFrame polar_plot(std::string title, std::vector<PlotSeries> roses) {
  double rmax = 0;
  for (const auto& s : roses)
    for (std::size_t k = 0; k < s.x.size(); ++k) rmax = std::max(rmax, std::hypot(s.x[k], s.y[k]));
  if (!(rmax > 0)) rmax = 1;
  std::vector<PlotSeries> all;
  for (const Tick& t : nice_ticks(0, rmax, 4)) {  // rings, unlabelled, under the data
    if (!(t.value > 0)) continue;
    PlotSeries ring;
    ring.color = kRing;
    ring.width_px = 1;
    ring.closed = true;
    for (int k = 0; k < 72; ++k) {
      ring.x.push_back(t.value * std::cos(5.0 * k * kRad));
      ring.y.push_back(t.value * std::sin(5.0 * k * kRad));
    }
    all.push_back(std::move(ring));
  }
  for (auto& r : roses) all.push_back(std::move(r));
  PlotFrame p = make_plot(std::move(title), "contacts per 10° bin (x)", "(y)", std::move(all));
  const double m =
      std::max({std::fabs(p.xmin), std::fabs(p.xmax), std::fabs(p.ymin), std::fabs(p.ymax)});
  p.xmin = p.ymin = -m;
  p.xmax = p.ymax = m;
  p.xticks = p.yticks = nice_ticks(-m, m, 5);
  p.equal_aspect = true;
  return p;
}

std::vector<PlotSeries> envelope_series(const std::vector<double>& x, const analysis::Envelope& e,
                                        const std::string& label, Rgba color, bool with_envelope) {
  std::vector<PlotSeries> out;
  PlotSeries mean{label, color, x, e.mean};
  out.push_back(mean);
  if (with_envelope) {
    Rgba light = color;
    light.a = 200;
    PlotSeries lo{label.empty() ? "" : label + " min/max", light, x, e.min};
    lo.width_px = 1;
    lo.dash_px = 4;
    PlotSeries hi{"", light, x, e.max};
    hi.width_px = 1;
    hi.dash_px = 4;
    out.push_back(lo);
    out.push_back(hi);
  }
  return out;
}

std::vector<LineStrip> stress_crosses(const std::vector<Vec2>& at, const std::vector<Mat2>& sigma,
                                      double max_length) {
  std::vector<LineStrip> out;
  double biggest = 0;
  std::vector<dem::PrincipalStress> ps;
  for (const Mat2& s : sigma) {
    ps.push_back(dem::principal_stress(s));
    biggest = std::max({biggest, std::fabs(ps.back().major), std::fabs(ps.back().minor)});
  }
  if (!(biggest > 0)) return out;
  for (std::size_t k = 0; k < at.size() && k < sigma.size(); ++k) {
    const double a = major_compression_direction_deg(sigma[k]) * kRad;
    const Vec2 d1(std::cos(a), std::sin(a)), d2(-std::sin(a), std::cos(a));
    const double l1 = 0.5 * max_length * std::fabs(ps[k].major) / biggest;
    const double l2 = 0.5 * max_length * std::fabs(ps[k].minor) / biggest;
    LineStrip major, minor;
    major.points = {v2(at[k] - l1 * d1), v2(at[k] + l1 * d1)};
    major.color = colors::strong_bond;
    major.width_px = 2;
    minor.points = {v2(at[k] - l2 * d2), v2(at[k] + l2 * d2)};
    minor.color = colors::weak_bond;
    minor.width_px = 2;
    out.push_back(major);
    out.push_back(minor);
  }
  return out;
}

std::vector<LineStrip> band_outline(const std::vector<Vec2>& nodes,
                                    const std::vector<std::array<std::int32_t, 8>>& elements,
                                    const std::vector<int>& band, Rgba color, float width_px) {
  std::vector<LineStrip> out;
  for (const auto& side : analysis::outline_sides(elements, band)) {
    LineStrip l;
    for (std::int32_t n : side) l.points.push_back(v2(nodes.at(static_cast<std::size_t>(n))));
    l.color = color;
    l.width_px = width_px;
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace femxdem::frame
