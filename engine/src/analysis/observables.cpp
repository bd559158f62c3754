#include "femxdem/analysis/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "femxdem/analysis/element_series.hpp"
#include "femxdem/analysis/series.hpp"

namespace femxdem::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The report's smoothed peak window (two paper load steps either side).
constexpr double kPeakHalfWidth = 0.001;

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  return n ? s / n : kNaN;
}

// The output step at a strain (fraction), or none (−1) when the run ended
// more than half a load step before it.
int step_near(const RunData& r, double eps) {
  bool reached = false;
  const std::size_t s = r.step_at(eps, &reached);
  if (!reached && !r.step_eps11.empty() && r.step_eps11.back() < eps - 5e-4) return -1;
  return r.step_eps11.empty() ? -1 : static_cast<int>(s);
}

// Strain [%] at which a series first reaches `target` (interpolated), NaN never.
double first_reach_pct(const std::vector<double>& eps, const std::vector<double>& y,
                       double target) {
  for (std::size_t s = 0; s < y.size(); ++s) {
    if (!(y[s] >= target)) continue;
    if (s == 0) return 100 * eps[0];
    const double t = (target - y[s - 1]) / (y[s] - y[s - 1]);
    return 100 * (eps[s - 1] + t * (eps[s] - eps[s - 1]));
  }
  return kNaN;
}

// Points of a set of elements (4 each).
std::vector<std::size_t> points_of(const std::vector<int>& els) {
  std::vector<std::size_t> p;
  for (int e : els)
    for (int q = 0; q < 4; ++q) p.push_back(static_cast<std::size_t>(4 * e + q));
  return p;
}

struct Builder {
  std::vector<Observable> out;
  void add(std::string key, double v, std::string unit, std::string what) {
    out.push_back({std::move(key), v, std::move(unit), std::move(what)});
  }
};

void macro_observables(const RunData& r, Builder& b, double& eps_peak) {
  const std::vector<double>& e = r.eps11;
  const std::vector<double>& q = r.q_over_sigma3;
  b.add("q_0.3", value_at(e, q, 0.003), "", "q/sigma3 at e11 = 0.3 % (Fig. 5, phase i)");
  b.add("linearity_0.3", value_at(e, q, 0.003) / (2 * value_at(e, q, 0.0015)), "",
        "q/sigma3 at 0.3 % over twice that at 0.15 %: 1 for a straight line through the origin");
  const std::vector<double> smooth = window_mean(e, q, kPeakHalfWidth);
  const Peak p = find_peak(e, smooth);
  eps_peak = p.index >= 0 ? e[static_cast<std::size_t>(p.index)] : kNaN;
  b.add("peak", p.index >= 0 ? p.q_over_sigma3 : kNaN, "",
        "peak of q/sigma3 (mean over e11 +/- 0.1 %)");
  b.add("eps_peak", 100 * eps_peak, "%", "e11 at that peak");
  b.add("peak_width", 100 * peak_width(e, smooth, p.index, 0.95), "%",
        "strain interval around the peak where the smoothed q/sigma3 stays >= 95 % of the peak "
        "(narrow: a sharp, brittle peak)");
  const double plat = plateau(e, q);
  b.add("plateau", plat, "", "mean q/sigma3 over the last 20 % of the loading");
  b.add("softening", p.index >= 0 ? 1 - plat / p.q_over_sigma3 : kNaN, "",
        "1 - plateau / peak: the relative loss of strength");
  b.add("eps_v_end", r.eps_v.empty() ? kNaN : 100 * r.eps_v.back(), "%",
        "volumetric strain at the end (contraction > 0)");
  const int rows = static_cast<int>(e.size());
  const std::vector<double> psi = dilatancy_angle_deg(e, r.eps_v, rows >= 5 ? 5 : 3);
  const int k = argmax_finite(psi);
  b.add("psi_max", k >= 0 ? psi[static_cast<std::size_t>(k)] : kNaN, "deg",
        "largest dilatancy angle (sin psi = -de_v/dgamma, 5-row window)");
  b.add("eps_psi_max", k >= 0 ? 100 * e[static_cast<std::size_t>(k)] : kNaN, "%",
        "e11 where it is reached");
  b.add("eps11_end", e.empty() ? kNaN : 100 * e.back(), "%", "last e11 of the run");
  int flagged = 0;
  for (std::size_t j = 1; j < r.converged.size(); ++j) flagged += r.converged[j] == 0 ? 1 : 0;
  b.add("flagged_steps", flagged, "", "steps accepted unconverged");
}

void gauss_observables(const RunData& r, Builder& b, double eps_peak, int weak_element) {
  const std::size_t last = r.steps.size() - 1;
  const Band band = band_at(r, last);
  const std::vector<double> inv_end = r.element_mean("eps_invariant", last);
  const int most =
      static_cast<int>(std::max_element(inv_end.begin(), inv_end.end()) - inv_end.begin());
  const std::vector<int> in = band_or(band, most), out = outside_elements(r, in);
  double a = band.angle_deg;
  if (std::isfinite(a)) a = std::min(a, 180 - a);
  b.add("band_angle", a, "deg", "main band segment's angle from the horizontal, folded to 0-90");
  const double cell = std::sqrt(band.area > 0 && band.segment.size() > 0
                                    ? band.area / static_cast<double>(band.segment.size())
                                    : kNaN);
  b.add("band_width_cells", band.width / cell, "elements",
        "main segment's width (area / length) in element sizes");
  b.add("band_elements", static_cast<double>(band.elements.size()), "",
        "elements above mean + 1 std of the strain invariant at the end");
  b.add("band_segments", band.segments, "", "connected parts of the band");
  // Where the band runs: its main segment's centre as a fraction of the
  // specimen's width and height (from the element centroids' extent).
  {
    const std::vector<Vec2> c = r.element_centroids(last);
    double x0 = c[0].x(), x1 = x0, y0 = c[0].y(), y1 = y0;
    for (const Vec2& p : c) {
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    const bool seg = !band.segment.empty();
    b.add("band_centre_x", seg && x1 > x0 ? (band.centre.x() - x0) / (x1 - x0) : kNaN, "",
          "main segment's centre across the specimen (0 left, 1 right element centres)");
    b.add("band_centre_y", seg && y1 > y0 ? (band.centre.y() - y0) / (y1 - y0) : kNaN, "",
          "main segment's centre up the specimen (0 bottom, 1 top element centres)");
    b.add("band_through_weak",
          weak_element < 0 ? kNaN
                           : (std::find(band.elements.begin(), band.elements.end(), weak_element) !=
                                      band.elements.end()
                                  ? 1.0
                                  : 0.0),
          "", "1 when the band at the end holds the imperfection's element, 0 if not");
  }
  for (double eps : {0.0115, 0.03, 0.06}) {
    const int s = step_near(r, eps);
    double ratio = kNaN;
    if (s >= 0) {
      const std::vector<double> inv = r.element_mean("eps_invariant", static_cast<std::size_t>(s));
      ratio = *std::max_element(inv.begin(), inv.end()) / median(inv);
    }
    const std::string at = eps == 0.0115 ? "1.15" : (eps == 0.03 ? "3" : "6");
    b.add("localisation_" + at, ratio, "",
          "largest element strain invariant over the median at e11 = " + at + " %");
  }
  std::vector<double> inv_in, inv_out;
  for (int e : in) inv_in.push_back(inv_end[static_cast<std::size_t>(e)]);
  for (int e : out) inv_out.push_back(inv_end[static_cast<std::size_t>(e)]);
  b.add("band_contrast_end", mean(inv_in) / mean(inv_out), "",
        "mean strain invariant in the band over that outside, at the end");

  // Non-coaxiality (Fig. 10, 11).
  if (r.has("beta_deg")) {
    double pre_max = kNaN, pre_axes = kNaN, post_lo = kNaN, post_hi = kNaN, bandmean = kNaN;
    std::vector<double> out_major, out_axes;
    const std::vector<std::size_t> pts_out = points_of(out);
    auto upd_max = [](double& m, double v) {
      if (std::isfinite(v)) m = std::isfinite(m) ? std::max(m, v) : v;
    };
    auto upd_min = [](double& m, double v) {
      if (std::isfinite(v)) m = std::isfinite(m) ? std::min(m, v) : v;
    };
    for (std::size_t s = 1; s < r.steps.size(); ++s) {
      const bool post = r.step_eps11[s] > eps_peak;
      const std::vector<double> m = r.element_mean("beta_deg", s);
      const auto& beta = r.at("beta_deg", s);
      std::vector<double> m_axes(static_cast<std::size_t>(r.elements), 0.0);
      for (std::size_t p = 0; p < beta.size(); ++p)
        m_axes[p / 4] += 0.25 * principal_axes_beta_deg(beta[p]);
      double sum = 0;
      for (int e : in) {
        const double v = m[static_cast<std::size_t>(e)];
        sum += v;
        if (!post) {
          upd_max(pre_max, std::abs(v));
          upd_max(pre_axes, std::abs(m_axes[static_cast<std::size_t>(e)]));
        } else {
          upd_min(post_lo, v);
          upd_max(post_hi, v);
        }
      }
      if (post) {
        upd_max(bandmean, std::abs(sum / static_cast<double>(in.size())));
        for (std::size_t p : pts_out) {
          out_major.push_back(std::abs(beta[p]));
          out_axes.push_back(std::abs(principal_axes_beta_deg(beta[p])));
        }
      }
    }
    b.add("beta_band_pre_absmax", pre_max, "deg",
          "largest |beta| of a band element (mean of its 4 points) before the peak");
    b.add("beta_axes_band_pre_absmax", pre_axes, "deg",
          "the same, beta read as the angle between principal axes (folded to +/-45)");
    b.add("beta_band_post_min", post_lo, "deg", "smallest element beta in the band after the peak");
    b.add("beta_band_post_max", post_hi, "deg", "largest element beta in the band after the peak");
    b.add("beta_bandmean_post_absmax", bandmean, "deg",
          "largest |mean beta over the band's elements| after the peak");
    b.add("beta_out_post_absmedian", median(out_major), "deg",
          "median |beta| of the points outside the band after the peak (major directions)");
    b.add("beta_axes_out_post_absmedian", median(out_axes), "deg",
          "the same, beta read as the angle between principal axes");
  }

  if (!(r.has("void_ratio") && r.has("contacts") && r.has("strong_bonds"))) return;
  const int s_peak = step_near(r, eps_peak), s_3 = step_near(r, 0.03), s_4 = step_near(r, 0.04),
            s_03 = step_near(r, 0.003);
  auto at = [](const std::vector<double>& v, int s) {
    return s >= 0 ? v[static_cast<std::size_t>(s)] : kNaN;
  };
  // Void ratio (Fig. 12).
  const Envelope vin = elements_envelope(r, "void_ratio", in);
  const Envelope vout = elements_envelope(r, "void_ratio", out);
  for (auto [name, env] : {std::pair{"band", &vin}, std::pair{"out", &vout}}) {
    const std::string n = name;
    b.add("void_" + n + "_0", env->mean.front(), "", "void ratio " + n + ", first step");
    b.add("void_" + n + "_peak", at(env->mean, s_peak), "", "void ratio " + n + " at the peak");
    b.add("void_" + n + "_end", env->mean.back(), "", "void ratio " + n + " at the end");
  }
  const double rise = vin.mean.back() - at(vin.mean, s_peak);
  b.add("void_band_rise_by_4", (at(vin.mean, s_4) - at(vin.mean, s_peak)) / rise, "",
        "share of the band's void-ratio rise after the peak done by e11 = 4 %");
  // Contacts and bonds (Fig. 14), per cent of the region's first step.
  auto pct = [&](const std::vector<int>& els, const std::string& col, int s) {
    const std::vector<double> v = elements_sum(r, col, els);
    return s >= 0 && v.front() > 0 ? 100 * v[static_cast<std::size_t>(s)] / v.front() : kNaN;
  };
  const int s_end = static_cast<int>(last);
  b.add("contacts_band_end_pct", pct(in, "contacts", s_end), "%",
        "contacts in the band at the end, % of its initial contacts");
  b.add("contacts_out_end_pct", pct(out, "contacts", s_end), "%",
        "contacts outside the band at the end, % of its initial contacts");
  auto bonded_pct = [&](const std::vector<int>& els, int s) {
    const std::vector<double> st = elements_sum(r, "strong_bonds", els);
    const std::vector<double> wk = elements_sum(r, "weak_bonds", els);
    const double b0 = st.front() + wk.front();
    return s >= 0 && b0 > 0
               ? 100 * (st[static_cast<std::size_t>(s)] + wk[static_cast<std::size_t>(s)]) / b0
               : kNaN;
  };
  b.add("bonds_band_3_pct", bonded_pct(in, s_3), "%",
        "intact bonds in the band at e11 = 3 %, % of its initial bonds");
  b.add("bonds_band_end_pct", bonded_pct(in, s_end), "%", "the same at the end");
  b.add("strong_out_peak_pct", pct(out, "strong_bonds", s_peak), "%",
        "intact strong bonds outside the band at the peak, % of initial");
  b.add("strong_out_end_pct", pct(out, "strong_bonds", s_end), "%", "the same at the end");
  b.add("weak_out_peak_pct", pct(out, "weak_bonds", s_peak), "%",
        "intact weak bonds outside the band at the peak, % of initial");
  std::vector<int> all(static_cast<std::size_t>(r.elements));
  for (int e = 0; e < r.elements; ++e) all[static_cast<std::size_t>(e)] = e;
  b.add("broken_0.3_pct", 100 - bonded_pct(all, s_03), "%",
        "bonds broken over the whole specimen at e11 = 0.3 %, % of the initial bonds");
  // Cracking order (§4.3): when 10 % of the initial weak (inter-granular) and
  // strong (intra-granular) bonds are broken, over the whole specimen.
  if (r.has("broken_inter") && r.has("broken_intra")) {
    const std::vector<double> wk0 = elements_sum(r, "weak_bonds", all);
    const std::vector<double> st0 = elements_sum(r, "strong_bonds", all);
    const std::vector<double> inter = elements_sum(r, "broken_inter", all);
    const std::vector<double> intra = elements_sum(r, "broken_intra", all);
    b.add("eps_inter_10",
          wk0.front() > 0 ? first_reach_pct(r.step_eps11, inter, 0.1 * wk0.front()) : kNaN, "%",
          "e11 when 10 % of the initial weak bonds are broken (inter-granular cracking)");
    b.add("eps_intra_10",
          st0.front() > 0 ? first_reach_pct(r.step_eps11, intra, 0.1 * st0.front()) : kNaN, "%",
          "e11 when 10 % of the initial strong bonds are broken (intra-granular cracking)");
  }
  if (r.has("released") && r.has("fragments")) {
    auto per_ve = [&](const std::vector<int>& els, const std::string& col) {
      return elements_sum(r, col, els).back() / (4.0 * static_cast<double>(els.size()));
    };
    b.add("released_band_end", per_ve(in, "released"), "",
          "released grains per VE in the band, end");
    b.add("released_out_end", per_ve(out, "released"), "", "released grains per VE outside, end");
  }
  // Fabric (Fig. 13): mean anisotropy of the region's points.
  if (!r.fabric.empty()) {
    auto aniso = [&](const std::vector<int>& els, std::size_t f) {
      std::vector<double> v;
      for (std::size_t p : points_of(els)) v.push_back(fabric_anisotropy(r.fabric[f][p]));
      return mean(v);
    };
    const std::size_t f_end = r.fabric.size() - 1;
    b.add("fabric_band_0", aniso(in, 0), "", "contact-normal anisotropy a in the band, first step");
    b.add("fabric_band_end", aniso(in, f_end), "", "the same at the end");
    b.add("fabric_out_end", aniso(out, f_end), "", "outside the band at the end");
  }
}

}  // namespace

double value_at(const std::vector<double>& x, const std::vector<double>& y, double x0) {
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (x[k] <= x0 + 1e-15 && x0 <= x[k + 1] + 1e-15) {
      const double d = x[k + 1] - x[k];
      const double t = d > 0 ? (x0 - x[k]) / d : 0.0;
      return y[k] + t * (y[k + 1] - y[k]);
    }
  return n == 1 && std::abs(x[0] - x0) < 1e-15 ? y[0] : kNaN;
}

double peak_width(const std::vector<double>& x, const std::vector<double>& y, int peak,
                  double fraction) {
  const int n = static_cast<int>(std::min(x.size(), y.size()));
  if (peak < 0 || peak >= n) return kNaN;
  const double level = fraction * y[static_cast<std::size_t>(peak)];
  auto cross = [&](int k, int j) {  // y[k] ≥ level > y[j], neighbours
    const double t = (y[static_cast<std::size_t>(k)] - level) /
                     (y[static_cast<std::size_t>(k)] - y[static_cast<std::size_t>(j)]);
    return x[static_cast<std::size_t>(k)] +
           t * (x[static_cast<std::size_t>(j)] - x[static_cast<std::size_t>(k)]);
  };
  int lo = peak, hi = peak;
  while (lo > 0 && y[static_cast<std::size_t>(lo - 1)] >= level) --lo;
  while (hi + 1 < n && y[static_cast<std::size_t>(hi) + 1] >= level) ++hi;
  const double left = lo > 0 ? cross(lo, lo - 1) : x[static_cast<std::size_t>(lo)];
  const double right = hi + 1 < n ? cross(hi, hi + 1) : x[static_cast<std::size_t>(hi)];
  return right - left;
}

double fabric_anisotropy(const std::array<double, 36>& h) {
  double total = 0, fxx = 0, fyy = 0, fxy = 0;
  for (std::size_t b = 0; b < 36; ++b) {
    const double t = (10.0 * static_cast<double>(b) + 5.0) * std::numbers::pi / 180.0;
    total += h[b];
    fxx += h[b] * std::cos(t) * std::cos(t);
    fyy += h[b] * std::sin(t) * std::sin(t);
    fxy += h[b] * std::cos(t) * std::sin(t);
  }
  if (!(total > 0)) return 0.0;
  fxx /= total, fyy /= total, fxy /= total;
  return 2.0 * std::hypot(fxx - fyy, 2.0 * fxy);  // 2 (λ1 − λ2)
}

double principal_axes_beta_deg(double beta) {
  if (!std::isfinite(beta)) return beta;
  double b = std::fmod(beta, 90.0);
  if (b > 45.0) b -= 90.0;
  if (b <= -45.0) b += 90.0;
  return b;
}

std::vector<Observable> run_observables(const RunData& r, int weak_element) {
  Builder b;
  double eps_peak = kNaN;
  macro_observables(r, b, eps_peak);
  if (!r.steps.empty() && r.has("eps_invariant") && r.elements > 0)
    gauss_observables(r, b, eps_peak, weak_element);
  return b.out;
}

}  // namespace femxdem::analysis
