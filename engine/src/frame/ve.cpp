#include "femxdem/frame/ve.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "femxdem/error.hpp"

namespace femxdem::frame {

namespace {

V2 to_v2(const Vec2& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

template <class V>
void check_size(const V& v, std::size_t n, const char* what) {
  if (v.size() != n)
    throw InputError(std::string("VE frame: ") + what + " has " + std::to_string(v.size()) +
                     " entries, expected " + std::to_string(n));
}

void check_state(const dem::VeState& s, const VeFrameOptions& opt) {
  const std::size_t n = s.discs.size();
  check_size(s.discs.sx, n, "discs.sx");
  check_size(s.discs.sy, n, "discs.sy");
  if (!s.discs.cluster.empty()) check_size(s.discs.cluster, n, "discs.cluster");
  if (!opt.fragment.empty()) check_size(opt.fragment, n, "fragment ids");
  const std::size_t c = s.contacts.size();
  check_size(s.contacts.j, c, "contacts.j");
  check_size(s.contacts.shx, c, "contacts.shx");
  check_size(s.contacts.shy, c, "contacts.shy");
  check_size(s.contacts.bond, c, "contacts.bond");
  check_size(s.contacts.active, c, "contacts.active");
  check_size(s.contacts.fn, c, "contacts.fn");
  const std::size_t b = s.bonds.size();
  check_size(s.bonds.j, b, "bonds.j");
  check_size(s.bonds.strong, b, "bonds.strong");
  check_size(s.bonds.broken, b, "bonds.broken");
  auto disc_ok = [n](std::int32_t k) { return k >= 0 && static_cast<std::size_t>(k) < n; };
  for (std::size_t k = 0; k < c; ++k)
    if (!disc_ok(s.contacts.i[k]) || !disc_ok(s.contacts.j[k]) ||
        s.contacts.bond[k] >= static_cast<std::int32_t>(b))
      throw InputError("VE frame: contact " + std::to_string(k) +
                       " refers to a missing disc or bond");
  for (std::size_t k = 0; k < b; ++k)
    if (!disc_ok(s.bonds.i[k]) || !disc_ok(s.bonds.j[k]))
      throw InputError("VE frame: bond " + std::to_string(k) + " refers to a missing disc");
}

double wrap01(double s) {
  return s - std::floor(s);
}

// Distance from p to the parallelogram spanned by a and b at the origin (0 inside).
double distance_to_cell(const Mat2& h, const Vec2& p) {
  const Vec2 s = h.inverse() * p;
  if (s.x() >= 0 && s.x() <= 1 && s.y() >= 0 && s.y() <= 1) return 0;
  const Vec2 c[4] = {Vec2::Zero(), h.col(0), h.col(0) + h.col(1), h.col(1)};
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec2 a = c[k], e = c[(k + 1) % 4] - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * e - p).norm());
  }
  return d;
}

}  // namespace

VeFrame build_ve_frame(const dem::VeState& s, const VeFrameOptions& opt) {
  check_state(s, opt);
  VeFrame out;
  out.title = opt.title;
  const std::size_t n = s.discs.size();
  const Mat2& h = s.h;
  const bool have_r = s.discs.r.size() == n;

  // Fragment ids and their sizes: a fragment of one disc is a released grain.
  std::vector<std::int32_t> frag(n, -1);
  if (!opt.fragment.empty())
    frag = opt.fragment;
  else if (s.discs.cluster.size() == n)
    frag = s.discs.cluster;
  std::map<std::int32_t, int> frag_size;
  for (auto f : frag)
    if (f >= 0) ++frag_size[f];
  out.counts.fragments = static_cast<int>(frag_size.size());

  double mean_r = 0;
  for (std::size_t i = 0; i < n; ++i) mean_r += have_r ? s.discs.r[i] : 0;
  mean_r = n > 0 ? mean_r / static_cast<double>(n) : 0;

  // Discs wrapped into the cell, plus images of those crossing its edges.
  std::vector<Vec2> wrapped(n);
  out.discs.reserve(n + n / 4);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 sw(wrap01(s.discs.sx[i]), wrap01(s.discs.sy[i]));
    wrapped[i] = h * sw;
    const float r = have_r ? static_cast<float>(s.discs.r[i]) : 0.f;
    Disc d;
    d.r = r;
    d.index = static_cast<std::int32_t>(i);
    if (frag[i] >= 0) {
      const bool released = frag_size[frag[i]] == 1;
      d.fill = released ? colors::released_grain : fragment_color(frag[i]);
      if (released) ++out.counts.released;
    }
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b) {
        const bool self = a == 0 && b == 0;
        if (!self && !opt.periodic_images) continue;
        const Vec2 c = h * (sw + Vec2(a, b));
        if (!self && distance_to_cell(h, c) >= r) continue;
        d.c = to_v2(c);
        d.image = !self;
        out.discs.push_back(d);
      }
  }

  // Force chains.
  const auto& ct = s.contacts;
  for (std::size_t k = 0; k < ct.size(); ++k)
    if (ct.active[k]) out.fn_max = std::max(out.fn_max, std::fabs(ct.fn[k]));
  const double wmax = opt.max_width_factor * mean_r;
  for (std::size_t k = 0; k < ct.size(); ++k) {
    if (!ct.active[k]) continue;
    const auto i = static_cast<std::size_t>(ct.i[k]), j = static_cast<std::size_t>(ct.j[k]);
    const Vec2 branch = h * (Vec2(s.discs.sx[j] + ct.shx[k], s.discs.sy[j] + ct.shy[k]) -
                             Vec2(s.discs.sx[i], s.discs.sy[i]));
    Segment seg;
    const std::int32_t bond = ct.bond[k];
    if (bond >= 0) {
      const bool strong = s.bonds.strong[static_cast<std::size_t>(bond)] != 0;
      seg.color = strong ? colors::strong_bond : colors::weak_bond;
      ++(strong ? out.counts.strong : out.counts.weak);
    } else {
      seg.color = colors::cohesionless;
      ++out.counts.cohesionless;
    }
    ++out.counts.active;
    seg.width = out.fn_max > 0 ? static_cast<float>(wmax * std::fabs(ct.fn[k]) / out.fn_max) : 0.f;
    seg.a = to_v2(wrapped[i]);
    seg.b = to_v2(wrapped[i] + branch);
    out.contacts.push_back(seg);
    // Crosses the cell edge: draw it also where it reaches j's wrapped position.
    if ((wrapped[i] + branch - wrapped[j]).norm() > 1e-9 * std::max(1.0, branch.norm())) {
      seg.a = to_v2(wrapped[j] - branch);
      seg.b = to_v2(wrapped[j]);
      out.contacts.push_back(seg);
    }
  }

  // Broken bonds: a grey cross at the midpoint of the pair (minimum image).
  const auto& bd = s.bonds;
  for (std::size_t k = 0; k < bd.size(); ++k) {
    if (!bd.broken[k]) continue;
    if (opt.broken_since_step >= 0 &&
        (bd.broken_step.size() != bd.size() || bd.broken_step[k] < opt.broken_since_step))
      continue;
    const auto i = static_cast<std::size_t>(bd.i[k]), j = static_cast<std::size_t>(bd.j[k]);
    Vec2 ds(s.discs.sx[j] - s.discs.sx[i], s.discs.sy[j] - s.discs.sy[i]);
    ds -= Vec2(std::round(ds.x()), std::round(ds.y()));
    Vec2 mid = wrapped[i] + 0.5 * (h * ds);
    const Vec2 ms = h.inverse() * mid;
    mid = h * Vec2(wrap01(ms.x()), wrap01(ms.y()));
    out.broken.push_back({to_v2(mid), 7, colors::broken_mark, MarkerShape::Cross});
    ++out.counts.broken;
  }

  // Cell outline.
  out.cell.closed = true;
  out.cell.width_px = 1.5f;
  out.cell.color = colors::cell_outline;
  out.cell.points = {to_v2(Vec2::Zero()), to_v2(h.col(0)), to_v2(h.col(0) + h.col(1)),
                     to_v2(h.col(1))};

  out.bounds = Bounds::none();
  for (const auto& p : out.cell.points) out.bounds.include(p);
  for (const auto& d : out.discs) out.bounds.include(d.c, d.r);
  return out;
}

VeLayout ve_layout(const VeFrame& f, int width, int height) {
  VeLayout l;
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float title_h = f.title.empty() ? 4.0f : 20.0f * f.text_px / kTextPx;
  const float margin = 6;
  l.title = {0, 0, w, title_h};
  l.area = {margin, title_h + margin, w - margin, h - margin};
  l.xf = fit_bounds(f.bounds, l.area);
  if (f.pixels_per_unit > 0) {  // the same centre, the given scale
    const double s = f.pixels_per_unit, s0 = l.xf.sx;
    const double cx = 0.5 * (l.area.x0 + l.area.x1), cy = 0.5 * (l.area.y0 + l.area.y1);
    l.xf.tx = cx + (l.xf.tx - cx) * s / s0;
    l.xf.ty = cy + (l.xf.ty - cy) * s / s0;
    l.xf.sx = s;
    l.xf.sy = -s;
  }
  l.base = l.xf;
  l.xf = apply_zoom(l.base, l.area, f.zoom);
  return l;
}

}  // namespace femxdem::frame
