#pragma once
// Where the homogenised tangent predicts a band (docs/analysis.md
// "Localisation indicator"): read from gauss.csv's acoustic_det and
// critical_angle_deg (fem/bifurcation.hpp, scene key
// macro.output.bifurcation). Used by the report and the explorer's timeline.
#include <vector>

#include "femxdem/analysis/run_data.hpp"

namespace femxdem::analysis {

struct LocalisationOnset {
  bool available = false;  // gauss.csv has the indicator columns
  // The first output step (index into RunData::steps) at which
  // acoustic_det ≤ 0 at any point; −1 if it never is.
  int step_index = -1;
  std::vector<int> points;  // the points (4·e + g) with acoustic_det ≤ 0 there
  // The smallest acoustic_det over every point and step, and where.
  double min_det = 0;
  int min_step_index = -1, min_point = -1;
  // The predicted band inclination (band.csv's convention, [0°, 180°)):
  // critical_angle_deg of the point with the lowest acoustic_det at the
  // onset step (without an onset: of the overall minimum); NaN when
  // unavailable. mean_angle_deg: the axial mean over `points` (in a
  // symmetric specimen points may predict the two conjugate bands θ and
  // 180° − θ, whose mean is 0° or 90°: read it with the point's angle).
  int angle_point = -1;
  double angle_deg = 0, mean_angle_deg = 0;
};

LocalisationOnset localisation_onset(const RunData& run);

// Mean of axial angles (mod 180°) through their doubled-angle unit vectors,
// in [0°, 180°); NaN for none (or a mean that is undefined).
double axial_mean_deg(const std::vector<double>& deg);

// Distance of two inclinations on the 180° circle, in [0°, 90°].
double inclination_gap_deg(double a, double b);

}  // namespace femxdem::analysis
