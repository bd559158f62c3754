#include "femxdem/demo/demo_data.hpp"

#include <algorithm>
#include <cmath>

#include "femxdem/dem/measures.hpp"
#include "femxdem/rng.hpp"

namespace femxdem::demo {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Signed distance from p to the 45° band line through the sample's centre.
double band_distance(const DemoMesh& m, const Vec2& p) {
  const Vec2 c(0.5 * m.width, 0.5 * m.height);
  const Vec2 n(std::sqrt(0.5), -std::sqrt(0.5));
  return (p - c).dot(n);
}

Vec2 displaced(const DemoMesh& m, const Vec2& x, double t) {
  const double e = 0.06 * t;  // axial strain
  const double band_w = 0.12 * m.width;
  Vec2 u(0.35 * e * (x.x() - 0.5 * m.width), -e * x.y());
  // Slip along the band direction (1, 1)/√2, smoothed across it.
  const double d = band_distance(m, x);
  const double slip = 0.06 * m.width * t * 0.5 * (1 + std::tanh(d / band_w));
  u += slip * Vec2(-std::sqrt(0.5), -std::sqrt(0.5));
  return x + u;
}
}  // namespace

DemoMesh make_mesh(int nx, int ny, double width, double height) {
  DemoMesh m;
  m.nx = nx;
  m.ny = ny;
  m.width = width;
  m.height = height;
  const int gx = 2 * nx + 1, gy = 2 * ny + 1;
  std::vector<std::int32_t> id(static_cast<std::size_t>(gx * gy), -1);
  // Serendipity grid: no node at element centres.
  for (int j = 0; j < gy; ++j)
    for (int i = 0; i < gx; ++i) {
      if (i % 2 == 1 && j % 2 == 1) continue;
      id[static_cast<std::size_t>(j * gx + i)] = static_cast<std::int32_t>(m.reference.size());
      m.reference.emplace_back(width * i / (gx - 1), height * j / (gy - 1));
    }
  auto at = [&](int i, int j) { return id[static_cast<std::size_t>(j * gx + i)]; };
  const double g = 1 / std::sqrt(3.0);
  for (int ey = 0; ey < ny; ++ey)
    for (int ex = 0; ex < nx; ++ex) {
      const int i = 2 * ex, j = 2 * ey;
      m.elements.push_back({at(i, j), at(i + 2, j), at(i + 2, j + 2), at(i, j + 2), at(i + 1, j),
                            at(i + 2, j + 1), at(i + 1, j + 2), at(i, j + 1)});
      const double cx = width * (ex + 0.5) / nx, cy = height * (ey + 0.5) / ny;
      for (double b : {-g, g})
        for (double a : {-g, g})
          m.gauss_ref.emplace_back(cx + a * 0.5 * width / nx, cy + b * 0.5 * height / ny);
    }
  m.nodes = m.reference;
  m.gauss = m.gauss_ref;
  return m;
}

void deform_mesh(DemoMesh& m, double t) {
  for (std::size_t k = 0; k < m.nodes.size(); ++k) m.nodes[k] = displaced(m, m.reference[k], t);
  for (std::size_t k = 0; k < m.gauss.size(); ++k) m.gauss[k] = displaced(m, m.gauss_ref[k], t);
}

std::vector<double> demo_gauss_field(const DemoMesh& m, double t) {
  std::vector<double> v(m.gauss_ref.size());
  const double band_w = 0.12 * m.width;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double d = band_distance(m, m.gauss_ref[k]);
    v[k] =
        0.06 * t * (0.4 + 2.5 * t / std::cosh(d / band_w)) + 0.002 * m.gauss_ref[k].y() / m.height;
  }
  return v;
}

dem::VeState make_ve(int nx, int ny, double r, int block_x, int block_y, std::uint64_t seed) {
  dem::VeState s;
  Rng rng(seed);
  const double lx = 2 * r * nx, ly = std::sqrt(3.0) * r * ny;
  s.h << lx, 0, 0, ly;
  s.h_origin = s.h;
  const int n = nx * ny;
  s.discs.resize(static_cast<std::size_t>(n));
  auto index = [nx](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto k = static_cast<std::size_t>(index(i, j));
      s.discs.sx[k] = (i + 0.25 + 0.5 * (j % 2)) / nx + rng.uniform(-0.03, 0.03) / nx;
      s.discs.sy[k] = (j + 0.5) / ny + rng.uniform(-0.03, 0.03) / ny;
      s.discs.r[k] = r * rng.uniform(0.82, 0.98);
      const int bx = i / block_x, by = j / block_y;
      // Every other block is a meso-grain; the rest are single discs.
      s.discs.cluster[k] = (bx + by) % 2 == 0 ? by * (nx / block_x + 1) + bx : -1;
    }
  // Triangular-lattice neighbours (right, up-left, up-right), periodic.
  struct Pair {
    int a, b, shx, shy;
  };
  std::vector<Pair> pairs;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int up = j % 2;  // odd rows are shifted right
      const int nb[3][2] = {{i + 1, j}, {i - 1 + up, j + 1}, {i + up, j + 1}};
      for (const auto& q : nb) {
        int ii = q[0], jj = q[1], shx = 0, shy = 0;
        if (ii >= nx) ii -= nx, shx = 1;
        if (ii < 0) ii += nx, shx = -1;
        if (jj >= ny) jj -= ny, shy = 1;
        int a = index(i, j), b = index(ii, jj);
        if (a > b) std::swap(a, b), shx = -shx, shy = -shy;
        pairs.push_back({a, b, shx, shy});
      }
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
    return p.a != q.a       ? p.a < q.a
           : p.b != q.b     ? p.b < q.b
           : p.shx != q.shx ? p.shx < q.shx
                            : p.shy < q.shy;
  });
  s.contacts.resize(pairs.size());
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const auto& p = pairs[c];
    s.contacts.i[c] = p.a;
    s.contacts.j[c] = p.b;
    s.contacts.shx[c] = p.shx;
    s.contacts.shy[c] = p.shy;
    s.contacts.active[c] = 1;
    const int ca = s.discs.cluster[static_cast<std::size_t>(p.a)];
    const int cb = s.discs.cluster[static_cast<std::size_t>(p.b)];
    const bool strong = ca >= 0 && ca == cb;
    // Most pairs bonded; a few cohesionless.
    if (strong || rng.uniform() < 0.8) {
      s.contacts.bond[c] = static_cast<std::int32_t>(s.bonds.size());
      s.bonds.push(p.a, p.b, strong ? 2.0 : 0.5, strong);
    } else {
      s.contacts.bond[c] = -1;
    }
  }
  s.neighbor_ref.sx = s.discs.sx;
  s.neighbor_ref.sy = s.discs.sy;
  s.neighbor_ref.h = s.h;
  animate_ve(s, s, 0);
  return s;
}

void animate_ve(const dem::VeState& base, dem::VeState& s, double t) {
  if (&base != &s) s = base;
  const Mat2 h0 = base.h_origin;
  Mat2 f;
  f << 1 + 0.03 * t, 0.12 * t, 0, 1 - 0.06 * t;
  s.h = f * h0;
  s.step = static_cast<std::int64_t>(std::lround(1000 * t));
  // Bonds break once t passes a per-bond threshold (weak ones first).
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const std::uint64_t hsh = (static_cast<std::uint64_t>(b) * 0x9E3779B97F4A7C15ull) >> 40;
    const double u = static_cast<double>(hsh % 1000) / 1000.0;
    const double threshold = s.bonds.strong[b] ? 0.45 + 0.9 * u : 0.1 + 0.8 * u;
    const bool broken = t >= threshold;
    s.bonds.broken[b] = broken ? 1 : 0;
    s.bonds.broken_step[b] = broken ? static_cast<std::int32_t>(std::lround(1000 * threshold)) : -1;
  }
  // Normal forces: compressive chains along the loading direction, tension in some bonds.
  auto& c = s.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto i = static_cast<std::size_t>(c.i[k]), j = static_cast<std::size_t>(c.j[k]);
    const Vec2 br = s.h * (Vec2(s.discs.sx[j] + c.shx[k], s.discs.sy[j] + c.shy[k]) -
                           Vec2(s.discs.sx[i], s.discs.sy[i]));
    const double ny = std::fabs(br.normalized().y());
    const double wave = 0.5 + 0.5 * std::sin(7.0 * s.discs.sx[i] * kPi + 3 * t);
    double fn = (0.2 + t) * (0.3 + ny * ny * (0.4 + wave));
    // The bond index is recovered from the base: breakage removes it.
    std::int32_t bond = base.contacts.bond[k];
    if (bond >= 0 && s.bonds.broken[static_cast<std::size_t>(bond)]) bond = -1;
    c.bond[k] = bond;
    if (bond >= 0 && ny < 0.6) fn = -0.4 * fn;  // lateral bonds in tension
    c.fn[k] = fn;
    c.bx[k] = br.x();
    c.by[k] = br.y();
    // Unbonded lateral pairs open up as the cell extends sideways.
    c.active[k] = bond >= 0 || ny > 0.5 || t < 0.2 ? 1 : 0;
  }
}

double demo_strain(double t) {
  return 6.0 * t;
}

double demo_q_ratio(double e) {
  const double peak = 1.15;
  if (e <= peak) return 2.2 * std::sin(0.5 * kPi * e / peak);
  return 1.3 + 0.9 * std::exp(-(e - peak) / 1.0);
}

double demo_eps_v(double e) {
  return -0.15 * e + 0.9 * (1 - std::exp(-std::max(0.0, e - 0.3) / 2.0));
}

frame::FrameSet demo_frame_set(double t, int selected_gp) {
  frame::FrameSet fs;
  DemoMesh m = make_mesh(3, 6, 1.0, 2.0);
  deform_mesh(m, t);
  frame::MacroInput in;
  in.nodes = m.nodes;
  in.elements = m.elements;
  in.gauss_points = m.gauss;
  in.field.name = "strain invariant";
  in.field.location = frame::FieldLocation::Gauss;
  in.field.values = demo_gauss_field(m, t);
  in.arrows = frame::biaxial_arrows(m.nodes, 5);
  in.selected_gp = selected_gp;
  in.title = "macro (demo)";
  fs.macro = frame::build_macro_frame(in);

  const dem::VeState base = make_ve(12, 10, 1.0, 4, 3, 7);
  dem::VeState s;
  animate_ve(base, s, t);
  frame::VeFrameOptions opt;
  opt.fragment = dem::fragmentation(s).fragment_of_disc;
  opt.title = "VE (demo)";
  fs.ve.push_back(frame::build_ve_frame(s, opt));

  frame::PlotSeries q, ev;
  q.label = "q/s3";
  q.color = {30, 80, 200, 255};
  ev.label = "ev [%]";
  ev.color = {200, 120, 0, 255};
  const int n = 61;
  for (int k = 0; k < n; ++k) {
    const double e = 6.0 * k / (n - 1);
    q.x.push_back(e);
    q.y.push_back(demo_q_ratio(e));
    ev.x.push_back(e);
    ev.y.push_back(demo_eps_v(e));
  }
  q.current = ev.current = static_cast<int>(std::lround(t * (n - 1)));
  fs.plots.push_back(frame::make_plot("biaxial response (demo)", "e11 [%]", "", {q, ev}));
  return fs;
}

}  // namespace femxdem::demo
