// Envelopes, contact status percentages, peak, plateau and the dilatancy
// angle against closed forms (analysis/series.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "femxdem/analysis/series.hpp"

using namespace femxdem::analysis;

TEST_CASE("envelope: mean, std, min, max per step, NaN skipped", "[analysis][series]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Envelope e = envelope({{1, 2, 3, 6}, {-1, nan, 1}, {nan}});
  CHECK(e.mean[0] == Approx(3.0));
  CHECK(e.stdev[0] == Approx(std::sqrt((4 + 1 + 0 + 9) / 4.0)));
  CHECK(e.min[0] == 1.0);
  CHECK(e.max[0] == 6.0);
  CHECK(e.mean[1] == Approx(0.0).margin(1e-15));
  CHECK(e.stdev[1] == Approx(1.0));
  CHECK(std::isnan(e.mean[2]));
}

TEST_CASE("contact status in percent of the initial contacts", "[analysis][series]") {
  const ContactStatusPercent p =
      contact_status_percent({200, 150, 100}, {80, 40, 0}, {100, 30, 0}, {20, 80, 100});
  CHECK(p.total == std::vector<double>{100, 75, 50});
  CHECK(p.strong == std::vector<double>{40, 20, 0});
  CHECK(p.weak == std::vector<double>{50, 15, 0});
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(p.strong[k] + p.weak[k] + p.unbonded[k] == Approx(p.total[k]));
}

TEST_CASE("peak and plateau of a response curve", "[analysis][series]") {
  std::vector<double> e, q;
  for (int k = 0; k <= 100; ++k) {
    e.push_back(0.001 * k);
    q.push_back(k <= 30 ? 0.1 * k : (k <= 60 ? 3.0 - 0.05 * (k - 30) : 1.5));
  }
  const Peak p = find_peak(e, q);
  CHECK(p.index == 30);
  CHECK(p.q_over_sigma3 == Approx(3.0));
  CHECK(p.eps11 == Approx(0.03));
  CHECK(plateau(e, q) == Approx(1.5));  // the last 20 % are all on the plateau
}

TEST_CASE("the smoothed peak ignores a one-row spike of an unconverged step",
          "[analysis][series]") {
  // Rising 0.1 per row to a flat top of 3.0 on rows 30–50; row 20 (q = 2.0)
  // jumps by 2.0. The raw peak is the spike; the ±2-row (±0.002) window mean
  // first reaches 3.0 at row 32, whose window 30–34 lies on the top.
  std::vector<double> e, q;
  for (int k = 0; k <= 60; ++k) {
    e.push_back(0.001 * k);
    q.push_back(k <= 30 ? 0.1 * k : (k <= 50 ? 3.0 : 3.0 - 0.05 * (k - 50)));
  }
  q[20] += 2.0;
  CHECK(find_peak(e, q).index == 20);
  const Peak p = find_smoothed_peak(e, q, 0.002);
  CHECK(p.index == 32);
  CHECK(p.q_over_sigma3 == Approx(3.0));
  CHECK(p.eps11 == Approx(0.032));
  // Cut sub-steps (half the spacing) put more rows in the window, not a
  // narrower strain range: a linear ramp's window mean is its centre value.
  std::vector<double> e2, q2;
  for (int k = 0; k <= 40; ++k) {
    e2.push_back(0.0005 * k);
    q2.push_back(k <= 20 ? 0.2 * k : 4.0);
  }
  const Peak r = find_smoothed_peak(e2, q2, 0.002);
  CHECK(r.q_over_sigma3 == Approx(4.0));
  CHECK(r.index == 24);  // window 20–28 (ε 1.0–1.4 %) the first on the flat top
}

TEST_CASE("dilatancy angle of a linear volumetric response", "[analysis][series]") {
  // εv = −a·ε1 (dilating): sin ψ = a/(2 + a); a = 2/3 gives sin ψ = 1/4.
  for (double a : {2.0 / 3.0, 0.0, -0.4}) {
    CAPTURE(a);
    std::vector<double> e, ev;
    for (int k = 0; k < 20; ++k) {
      e.push_back(0.0005 * k);
      ev.push_back(-a * 0.0005 * k);
    }
    const auto psi = dilatancy_angle_deg(e, ev, 5);
    CHECK(std::isnan(psi[0]));
    CHECK(std::isnan(psi[19]));
    CHECK(psi[10] == Approx(std::asin(a / (2 + a)) * 180 / std::numbers::pi).margin(1e-9));
  }
}
