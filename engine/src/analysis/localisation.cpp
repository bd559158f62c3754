#include "femxdem/analysis/localisation.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace femxdem::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRad = std::numbers::pi / 180.0;
}  // namespace

double axial_mean_deg(const std::vector<double>& deg) {
  double c = 0, s = 0;
  int n = 0;
  for (double d : deg) {
    if (!std::isfinite(d)) continue;
    c += std::cos(2 * d * kRad);
    s += std::sin(2 * d * kRad);
    ++n;
  }
  if (n == 0 || std::hypot(c, s) < 1e-12 * n) return kNaN;
  double m = 0.5 * std::atan2(s, c) / kRad;
  if (m < 0) m += 180.0;
  return m >= 180.0 ? 0.0 : m;
}

double inclination_gap_deg(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

LocalisationOnset localisation_onset(const RunData& run) {
  LocalisationOnset o;
  o.angle_deg = o.mean_angle_deg = kNaN;
  o.min_det = kNaN;
  if (!run.has("acoustic_det") || !run.has("critical_angle_deg")) return o;
  o.available = true;
  for (std::size_t s = 0; s < run.steps.size(); ++s) {
    const std::vector<double>& det = run.at("acoustic_det", s);
    for (std::size_t p = 0; p < det.size(); ++p) {
      if (!std::isfinite(det[p])) continue;
      if (o.min_point < 0 || det[p] < o.min_det) {
        o.min_det = det[p];
        o.min_step_index = static_cast<int>(s);
        o.min_point = static_cast<int>(p);
      }
      if (o.step_index < 0 && det[p] <= 0) o.step_index = static_cast<int>(s);
      if (o.step_index == static_cast<int>(s) && det[p] <= 0)
        o.points.push_back(static_cast<int>(p));
    }
  }
  if (o.step_index >= 0) {
    const auto s = static_cast<std::size_t>(o.step_index);
    const std::vector<double>& det = run.at("acoustic_det", s);
    const std::vector<double>& angle = run.at("critical_angle_deg", s);
    std::vector<double> a;
    for (int p : o.points) {
      a.push_back(angle[static_cast<std::size_t>(p)]);
      if (o.angle_point < 0 ||
          det[static_cast<std::size_t>(p)] < det[static_cast<std::size_t>(o.angle_point)])
        o.angle_point = p;
    }
    o.mean_angle_deg = axial_mean_deg(a);
  } else {
    o.angle_point = o.min_point;
  }
  if (o.angle_point >= 0) {
    const auto s = static_cast<std::size_t>(o.step_index >= 0 ? o.step_index : o.min_step_index);
    o.angle_deg = run.at("critical_angle_deg", s)[static_cast<std::size_t>(o.angle_point)];
  }
  return o;
}

}  // namespace femxdem::analysis
