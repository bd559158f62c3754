// The speed-accuracy study's pieces that have closed forms: the band-angle
// estimate, the log axes of the Pareto plot, the errors against a reference.
#include "femxdem/tradeoff.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace femxdem;
using namespace femxdem::tradeoff;

TEST_CASE("the band angle is the principal axis of the most strained points", "[tradeoff]") {
  // A line of strained points at angle a through a field of unstrained ones.
  for (double a : {0.0, 30.0, 45.0, 120.0, 150.0}) {
    INFO("angle " << a);
    std::vector<double> x, y, inv;
    const double t = a * std::acos(-1.0) / 180;
    for (int k = -3; k <= 3; ++k) {  // 7 strained points
      x.push_back(0.5 + 0.1 * k * std::cos(t));
      y.push_back(1.0 + 0.1 * k * std::sin(t));
      inv.push_back(0.05 + 0.001 * (k + 3));
    }
    for (int k = 0; k < 50; ++k) {  // 57 points: top 10 % = 6, all on the line
      x.push_back(0.02 * k);
      y.push_back(0.04 * (k % 7));
      inv.push_back(0.001);
    }
    CHECK(band_angle_estimate(x, y, inv) == Approx(a).margin(1e-9));
  }
  CHECK(std::isnan(band_angle_estimate({0, 1}, {0, 1}, {1, 1})));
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

TEST_CASE("errors are relative to the mean of the reference seeds; scatter is their deviation",
          "[tradeoff]") {
  Study study;
  study.points = {{Level::ve, "reference", "seed 1", "", {}, "", true},
                  {Level::ve, "reference", "seed 2", "", {}, "", true},
                  {Level::ve, "dem.time_step_factor", "0.4", "", {}, "", false}};
  auto metrics = [](double q, double e, double p, double v, double wall) {
    Metrics m;
    m.peak_q = q, m.eps_peak = e, m.plateau_q = p, m.eps_v_end = v, m.wall_s = wall;
    return m;
  };
  const std::vector<Metrics> results = {metrics(3.0, 0.01, 2.0, -0.02, 10),
                                        metrics(3.2, 0.012, 2.2, -0.03, 12),
                                        metrics(3.3, 0.011, 2.1, -0.025, 5.5)};
  Reference ve, macro;
  const auto rows = evaluate(study, results, ve, macro);
  CHECK(ve.points == 2);
  CHECK(ve.mean.peak_q == Approx(3.1));
  CHECK(ve.scatter.peak_q == Approx(std::sqrt(0.02)));
  CHECK(macro.points == 0);
  const Row& r = rows[2];
  CHECK(r.time_ratio == Approx(0.5));
  CHECK(r.err_peak_q == Approx(0.2 / 3.1));
  CHECK(r.err_eps_peak == Approx(0.0));
  CHECK(r.err_plateau_q == Approx(0.0));
  CHECK(r.err_eps_v == Approx(0.0));
  CHECK(r.error == Approx(0.2 / 3.1));
  CHECK(r.error_over_scatter == Approx(0.2 / std::sqrt(0.02)));
  // Each reference seed is one half-spread from the mean: its error is the scatter's.
  CHECK(rows[0].err_peak_q == Approx(0.1 / 3.1));
}
