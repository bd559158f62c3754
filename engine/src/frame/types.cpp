#include "femxdem/frame/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace femxdem::frame {

const std::array<Rgba, 12>& fragment_palette() {
  // Light qualitative colours (ColorBrewer Set3, its grey replaced), so the
  // saturated force-chain colours (red, blue, green) stand out on top of
  // them, and released grains (white) and single discs (grey) stay distinct.
  static const std::array<Rgba, 12> p = {{{141, 211, 199, 255}, {255, 255, 179, 255},
                                          {190, 186, 218, 255}, {251, 128, 114, 255},
                                          {128, 177, 211, 255}, {253, 180, 98, 255},
                                          {179, 222, 105, 255}, {252, 205, 229, 255},
                                          {166, 206, 227, 255}, {188, 128, 189, 255},
                                          {204, 235, 197, 255}, {255, 237, 111, 255}}};
  return p;
}

Rgba fragment_color(std::int64_t id) {
  const auto& p = fragment_palette();
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  return p[static_cast<std::size_t>(((id % n) + n) % n)];
}

namespace {

struct Stop {
  double t;
  double r, g, b;
};

std::array<Rgba, 256> build_lut(const Stop* stops, int n) {
  std::array<Rgba, 256> lut{};
  for (int i = 0; i < 256; ++i) {
    const double t = (i + 0.5) / 256.0;
    int k = 0;
    while (k + 2 < n && t > stops[k + 1].t) ++k;
    const Stop& a = stops[k];
    const Stop& b = stops[k + 1];
    const double u = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
    auto mix = [u](double x, double y) {
      return static_cast<std::uint8_t>(std::lround(std::clamp(x + (y - x) * u, 0.0, 255.0)));
    };
    lut[i] = {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 255};
  }
  return lut;
}

}  // namespace

const std::array<Rgba, 256>& colormap_lut(ColorMap map) {
  // Viridis (matplotlib) sampled at 9 stops; CoolWarm (Moreland) at 5 stops.
  static const Stop viridis[] = {
      {0.000, 68, 1, 84},    {0.125, 71, 44, 122},  {0.250, 59, 81, 139},
      {0.375, 44, 113, 142}, {0.500, 33, 144, 141}, {0.625, 39, 173, 129},
      {0.750, 92, 200, 99},  {0.875, 170, 220, 50}, {1.000, 253, 231, 37}};
  static const Stop coolwarm[] = {{0.00, 59, 76, 192},
                                  {0.25, 141, 176, 254},
                                  {0.50, 221, 221, 221},
                                  {0.75, 244, 154, 123},
                                  {1.00, 180, 4, 38}};
  static const Stop grey[] = {{0.0, 0, 0, 0}, {1.0, 255, 255, 255}};
  static const std::array<Rgba, 256> luts[3] = {build_lut(viridis, 9), build_lut(coolwarm, 5),
                                                build_lut(grey, 2)};
  return luts[static_cast<int>(map)];
}

int colormap_index(double v, double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(v)) return std::isfinite(v) && v > hi ? 255 : 0;
  const double t = (v - lo) / (hi - lo);
  return static_cast<int>(std::clamp(std::floor(t * 256.0), 0.0, 255.0));
}

Rgba colormap(ColorMap map, double v, double lo, double hi) {
  return colormap_lut(map)[static_cast<std::size_t>(colormap_index(v, lo, hi))];
}

std::string format_tick(double value, double step) {
  if (std::fabs(value) < 1e-12 * std::max(1.0, std::fabs(step))) value = 0;
  const double av = std::fabs(value);
  char buf[64];
  if (av != 0 && (av >= 1e5 || av < 1e-3)) {
    const int digits = std::max(0, static_cast<int>(std::ceil(std::log10(av) - std::log10(step))));
    std::snprintf(buf, sizeof buf, "%.*e", std::min(digits, 6), value);
  } else {
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 9);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

std::vector<Tick> nice_ticks(double lo, double hi, int max_count) {
  std::vector<Tick> out;
  if (!std::isfinite(lo) || !std::isfinite(hi) || max_count < 1) return out;
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) {
    out.push_back({lo, format_tick(lo, std::max(std::fabs(lo) * 0.1, 1e-12))});
    return out;
  }
  const double raw = (hi - lo) / std::max(1, max_count - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw * (1 - 1e-9)) break;
  }
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  for (double k = first; k <= last; k += 1) {
    const double v = k * step;
    out.push_back({v, format_tick(v, step)});
  }
  return out;
}

void Bounds::include(V2 p) {
  if (empty()) {
    xmin = xmax = p.x;
    ymin = ymax = p.y;
    return;
  }
  xmin = std::min(xmin, p.x);
  xmax = std::max(xmax, p.x);
  ymin = std::min(ymin, p.y);
  ymax = std::max(ymax, p.y);
}

void Bounds::include(V2 p, float pad) {
  include({p.x - pad, p.y - pad});
  include({p.x + pad, p.y + pad});
}

void Bounds::pad(float d) {
  xmin -= d;
  ymin -= d;
  xmax += d;
  ymax += d;
}

Bounds Bounds::none() { return {1, 1, 0, 0}; }

ViewTransform fit_bounds(const Bounds& world, const Rect& area) {
  ViewTransform xf;
  double w = world.xmax - world.xmin, h = world.ymax - world.ymin;
  if (world.empty()) w = h = 1;
  if (!(w > 0)) w = h > 0 ? h : 1;
  if (!(h > 0)) h = w;
  const double s = std::min(area.width() / w, area.height() / h);
  const double cx = world.empty() ? 0 : 0.5 * (world.xmin + world.xmax);
  const double cy = world.empty() ? 0 : 0.5 * (world.ymin + world.ymax);
  xf.sx = s;
  xf.sy = -s;
  xf.tx = 0.5 * (area.x0 + area.x1) - s * cx;
  xf.ty = 0.5 * (area.y0 + area.y1) + s * cy;
  return xf;
}

}  // namespace femxdem::frame
