// The band onset of the localisation indicator (analysis/localisation.hpp)
// on a synthetic run: the first step with acoustic_det <= 0, its points,
// the predicted angle of the lowest point there; the axial mean and the
// inclination gap of angles on the 180° circle.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "femxdem/analysis/localisation.hpp"

using namespace femxdem::analysis;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 2 elements (8 points), 4 output steps; det 1 everywhere, angle 30°, but
// where `edit` says.
RunData indicator_run() {
  RunData r;
  r.elements = 2;
  r.steps = {0, 1, 2, 3};
  r.step_eps11 = {0, 0.001, 0.002, 0.003};
  r.gauss["acoustic_det"].assign(4, std::vector<double>(8, 1.0));
  r.gauss["critical_angle_deg"].assign(4, std::vector<double>(8, 30.0));
  return r;
}

}  // namespace

TEST_CASE("localisation onset: the first step with acoustic_det <= 0", "[analysis]") {
  RunData r = indicator_run();
  auto& det = r.gauss["acoustic_det"];
  auto& angle = r.gauss["critical_angle_deg"];
  SECTION("never: the lowest value and its angle") {
    det[1][5] = 0.2;
    det[3][2] = 0.1;
    angle[3][2] = 61.0;
    det[2][0] = kNaN;  // a step whose probes failed counts for nothing
    const LocalisationOnset o = localisation_onset(r);
    CHECK(o.available);
    CHECK(o.step_index == -1);
    CHECK(o.points.empty());
    CHECK(o.min_det == 0.1);
    CHECK(o.min_step_index == 3);
    CHECK(o.min_point == 2);
    CHECK(o.angle_deg == 61.0);
  }
  SECTION("at step 2: its points, the lowest one's angle, the axial mean") {
    det[2][1] = 0.0;  // zero counts: ellipticity is lost
    det[2][6] = -0.5;
    angle[2][1] = 170.0;
    angle[2][6] = 10.0;
    det[3][4] = -2.0;  // lower, but later
    const LocalisationOnset o = localisation_onset(r);
    CHECK(o.step_index == 2);
    CHECK(o.points == std::vector<int>{1, 6});
    CHECK(o.angle_point == 6);
    CHECK(o.angle_deg == 10.0);
    CHECK(o.mean_angle_deg == Approx(0.0).margin(1e-9));  // 170° and 10° straddle 0°, not 90°
    CHECK(o.min_det == -2.0);
  }
  SECTION("a run without the columns") {
    RunData plain;
    const LocalisationOnset o = localisation_onset(plain);
    CHECK_FALSE(o.available);
    CHECK(o.step_index == -1);
    CHECK(std::isnan(o.angle_deg));
  }
}

TEST_CASE("angles on the 180 degree circle: axial mean and gap", "[analysis]") {
  CHECK(axial_mean_deg({40.0, 50.0}) == Approx(45.0));
  CHECK(axial_mean_deg({175.0, 15.0}) == Approx(5.0));
  CHECK(std::isnan(axial_mean_deg({})));
  CHECK(std::isnan(axial_mean_deg({0.0, 90.0})));  // opposite axes: no mean
  CHECK(inclination_gap_deg(10.0, 170.0) == Approx(20.0));
  CHECK(inclination_gap_deg(45.0, 135.0) == Approx(90.0));
  CHECK(inclination_gap_deg(60.0, 60.0) == 0.0);
}
