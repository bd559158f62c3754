#include "femxdem/fem/non_coaxiality.hpp"

#include <cmath>
#include <numbers>

namespace femxdem {
namespace {

double wrap_half_turn(double deg) {
  while (deg <= -90.0) deg += 180.0;
  while (deg > 90.0) deg -= 180.0;
  return deg;
}

bool isotropic(const Mat2& t) {
  const double dev = std::hypot(0.5 * (t(0, 0) - t(1, 1)), 0.5 * (t(0, 1) + t(1, 0)));
  const double scale =
      std::fabs(t(0, 0)) + std::fabs(t(1, 1)) + std::fabs(t(0, 1)) + std::fabs(t(1, 0));
  return !(dev > 1e-12 * scale);
}

}  // namespace

double major_compression_direction_deg(const Mat2& t) {
  // Compression positive: c = −t; the major eigenvector of c makes the angle
  // θ with 2θ = atan2(2c_xy, c_xx − c_yy).
  const double cxx = -t(0, 0), cyy = -t(1, 1), cxy = -0.5 * (t(0, 1) + t(1, 0));
  return wrap_half_turn(0.5 * std::atan2(2.0 * cxy, cxx - cyy) * 180.0 / std::numbers::pi);
}

double non_coaxiality_deg(const Mat2& stress, const Mat2& dstrain) {
  if (isotropic(stress) || isotropic(dstrain)) return 0.0;
  return wrap_half_turn(major_compression_direction_deg(stress) -
                        major_compression_direction_deg(dstrain));
}

}  // namespace femxdem
