#include "femxdem/fem/acoustic.hpp"

#include <cmath>
#include <numbers>

namespace femxdem::fem {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;

// θ in degrees, wrapped into [0, 180).
double wrap180(double deg) {
  double w = std::fmod(deg, 180.0);
  if (w < 0) w += 180.0;
  return w >= 180.0 ? 0.0 : w;
}
}  // namespace

Tangent4 nominal_tangent(const Tangent4& C, const Mat2& sigma) {
  Tangent4 L = C;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l)
          L(pair_index(i, j), pair_index(k, l)) +=
              (k == l ? sigma(i, j) : 0.0) - (j == k ? sigma(i, l) : 0.0);
  return L;
}

Mat2 acoustic_tensor(const Tangent4& L, double theta) {
  const double n[2] = {std::cos(theta), std::sin(theta)};
  Mat2 A = Mat2::Zero();
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int l = 0; l < 2; ++l) A(i, k) += n[j] * L(pair_index(i, j), pair_index(k, l)) * n[l];
  return A;
}

double acoustic_det(const Tangent4& L, double theta) {
  const Mat2 A = acoustic_tensor(L, theta);
  return A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
}

AcousticMinimum minimise_acoustic_det(const Tangent4& L) {
  // The sweep: the first of equal samples wins, so the answer does not
  // depend on anything but L.
  const int samples = static_cast<int>(std::lround(180.0 / kSweepDeg));
  int best = 0;
  double best_det = acoustic_det(L, 0.0);
  for (int s = 1; s < samples; ++s) {
    const double d = acoustic_det(L, s * kSweepDeg * kRad);
    if (d < best_det) {
      best_det = d;
      best = s;
    }
  }
  // Golden section on [θ_best − 1 step, θ_best + 1 step] (the minimum of a
  // smooth function sampled on a grid lies within one step of the best sample).
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = (best - 1) * kSweepDeg, b = (best + 1) * kSweepDeg;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = acoustic_det(L, c * kRad), fd = acoustic_det(L, d * kRad);
  while (b - a > kRefineTolDeg) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - phi * (b - a);
      fc = acoustic_det(L, c * kRad);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + phi * (b - a);
      fd = acoustic_det(L, d * kRad);
    }
  }
  AcousticMinimum m;
  double theta = 0.5 * (a + b);
  m.det = acoustic_det(L, theta * kRad);
  // A flat det (isotropy): keep the sample if the refinement found nothing lower.
  if (!(m.det < best_det)) {
    theta = best * kSweepDeg;
    m.det = best_det;
  }
  m.normal_deg = wrap180(theta);
  m.band_deg = wrap180(theta + 90.0);
  return m;
}

}  // namespace femxdem::fem
