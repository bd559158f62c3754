// The speed-accuracy study's pieces that have closed forms: the band-angle
// estimate, the log axes of the Pareto plot, the errors against a reference.
#include "femxdem/tradeoff.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <tuple>

using namespace femxdem;
using namespace femxdem::tradeoff;

TEST_CASE("the band angle is that of the main segment of the most strained points", "[tradeoff]") {
  // Gauss-point-like cells of a 1 × 2 specimen on a 10 × 20 grid; strained
  // points on a grid diagonal or line, and a shorter parallel copy elsewhere.
  const analysis::Box box{0, 0, 1, 2};
  auto field = [](const std::vector<std::pair<int, int>>& hot) {
    std::vector<double> x, y, inv;
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 10; ++i) {
        x.push_back(0.05 + 0.1 * i);
        y.push_back(0.05 + 0.1 * j);
        inv.push_back(0.001 * (1 + (i * 7 + j * 3) % 5));
      }
    for (auto [i, j] : hot) inv[static_cast<std::size_t>(j * 10 + i)] = 0.05;
    return std::tuple{x, y, inv};
  };
  struct Case {
    double angle;
    std::vector<std::pair<int, int>> hot;
  };
  std::vector<Case> cases;
  Case rise{45, {}}, fall{135, {}}, flat{0, {}}, up{90, {}};
  for (int k = 0; k < 8; ++k) {
    rise.hot.push_back({1 + k, 2 + k});
    fall.hot.push_back({8 - k, 3 + k});
    flat.hot.push_back({1 + k, 10});
    up.hot.push_back({4, 5 + k});
  }
  // The reflected copies: 3 points, parallel, far away.
  for (int k = 0; k < 3; ++k) {
    rise.hot.push_back({5 + k, 15 + k});
    fall.hot.push_back({9 - k, 15 + k});
  }
  for (const Case& c : {rise, fall, flat, up}) {
    INFO("angle " << c.angle);
    auto [x, y, inv] = field(c.hot);
    CHECK(band_angle_estimate(x, y, inv, box) == Approx(c.angle).margin(1e-9));
  }
  CHECK(std::isnan(band_angle_estimate({0, 1}, {0, 1}, {1, 1}, box)));
}

TEST_CASE("log axes: decades as ticks labelled with the data values, non-positive points dropped",
          "[tradeoff]") {
  frame::PlotSeries s;
  s.x = {0.5, 2, 30, -1};
  s.y = {1e-3, 0.02, 0.2, 0.1};
  const frame::PlotFrame p = frame::make_log_plot("t", "x", "y", {s}, true, true);
  CHECK(p.xmin == Approx(-1));
  CHECK(p.xmax == Approx(2));
  CHECK(p.ymin == Approx(-3));
  CHECK(p.ymax == Approx(0));
  REQUIRE(p.xticks.size() == 4);
  CHECK(p.xticks[0].label == "0.1");
  CHECK(p.xticks[1].label == "1");
  CHECK(p.xticks[3].label == "100");
  CHECK(p.yticks[0].label == "0.001");
  CHECK(p.series[0].x[1] == Approx(std::log10(2.0)));
  CHECK(std::isnan(p.series[0].x[3]));
}

namespace {

Metrics metrics(double q, double e, double p, double v, double wall = 1) {
  Metrics m;
  m.peak_q = q, m.eps_peak = e, m.plateau_q = p, m.eps_v_end = v, m.wall_s = wall;
  return m;
}

// Two reference seeds and one knob point of one level; results in that order.
Study two_seeds_and(Level level, const std::string& knob, const std::string& value) {
  Study study;
  study.points = {{level, "reference", "seed 1", "", {}, "", true},
                  {level, "reference", "seed 2", "", {}, "", true},
                  {level, knob, value, "", {}, "", false}};
  return study;
}

}  // namespace

TEST_CASE("errors are relative to the seed-1 baseline, and scatter is the seeds' deviation",
          "[tradeoff]") {
  const Study study = two_seeds_and(Level::ve, "dem.time_step_factor", "0.4");
  const std::vector<Metrics> results = {metrics(3.0, 0.01, 2.0, -0.02, 10),
                                        metrics(3.2, 0.012, 2.2, -0.03, 12),
                                        metrics(3.3, 0.011, 2.1, -0.025, 5.5)};
  Reference ve, macro;
  const auto rows = evaluate(study, results, ve, macro);
  CHECK(ve.points == 2);
  CHECK(ve.mean.peak_q == Approx(3.1));
  CHECK(ve.scatter.peak_q == Approx(std::sqrt(0.02)));
  CHECK(ve.baseline.peak_q == 3.0);
  CHECK(ve.baseline_value == "seed 1");
  CHECK(macro.points == 0);
  const Row& r = rows[2];
  CHECK(r.time_ratio == Approx(0.55));  // against seed 1's 10 s, not the mean 11 s
  CHECK(r.err_peak_q == Approx(0.3 / 3.0));
  CHECK(r.err_eps_peak == Approx(0.1));
  CHECK(r.err_plateau_q == Approx(0.05));
  CHECK(r.err_eps_v == Approx(0.25));
  CHECK(r.error == Approx(0.25));
  // Peak: 0.3 from the baseline over a scatter of √0.02 (the others: 1/√2).
  CHECK(r.error_over_scatter == Approx(0.3 / std::sqrt(0.02)));
  // The baseline is exact against itself; seed 2 shows what another packing does.
  CHECK(rows[0].error == 0.0);
  CHECK(rows[0].error_over_scatter == 0.0);
  CHECK(rows[1].err_peak_q == Approx(0.2 / 3.0));
  CHECK(rows[1].error_over_scatter == Approx(std::sqrt(2.0)));  // two samples: |Δ| = √2·sd
}

TEST_CASE("ε11 at the peak is measured but kept out of error and err/scatter", "[tradeoff]") {
  const Study study = two_seeds_and(Level::ve, "driver.inertial_number", "0.005");
  // The knob tips a double-humped response: the same peak q, its argmax 6× later.
  const std::vector<Metrics> results = {metrics(3.0, 0.006, 2.0, -0.02),
                                        metrics(3.2, 0.012, 2.2, -0.03),
                                        metrics(3.0, 0.036, 2.0, -0.02)};
  Reference ve, macro;
  const Row r = evaluate(study, results, ve, macro)[2];
  CHECK(r.err_eps_peak == Approx(5.0));
  CHECK(r.error == 0.0);
  CHECK(r.error_over_scatter == 0.0);
}

TEST_CASE("err/scatter leaves out a metric on which the reference seeds agree exactly",
          "[tradeoff]") {
  const Study study = two_seeds_and(Level::macro, "macro.load_step", "0.001");
  // Both seeds peak at the same ε11 (zero scatter); the knob's peak is elsewhere.
  const std::vector<Metrics> results = {metrics(3.0, 0.01, 2.0, -0.02),
                                        metrics(3.2, 0.01, 2.2, -0.03),
                                        metrics(3.1, 0.009, 2.3, -0.025)};
  Reference ve, macro;
  const auto rows = evaluate(study, results, ve, macro);
  REQUIRE(macro.scatter.eps_peak == 0.0);
  const Row& r = rows[2];
  CHECK(std::isfinite(r.error_over_scatter));
  // The largest of the others: the plateau, 0.3 from seed 1 over a scatter of √0.02.
  CHECK(r.error_over_scatter == Approx(0.3 / std::sqrt(0.02)));
  CHECK(r.err_eps_peak == Approx(0.1));  // the relative error still counts it
}
