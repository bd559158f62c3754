// β of eqs. 17–19 against constructed tensors with known principal axes.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "femxdem/fem/non_coaxiality.hpp"

using namespace femxdem;

namespace {
// A tensor (tension positive) whose major compression of magnitude `major`
// points at `deg` from x, with minor compression `minor`.
Mat2 with_major_axis(double deg, double major, double minor) {
  const double a = deg * std::numbers::pi / 180.0;
  Mat2 r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  Mat2 d = Mat2::Zero();
  d(0, 0) = -major;
  d(1, 1) = -minor;
  return r * d * r.transpose();
}
}  // namespace

TEST_CASE("major compression direction of rotated tensors", "[analysis]") {
  for (double deg : {-89.0, -60.0, -45.0, -44.9, -10.0, 0.0, 30.0, 44.9, 45.0, 45.1, 89.0, 90.0}) {
    CAPTURE(deg);
    const double expected = deg <= -90 ? deg + 180 : (deg > 90 ? deg - 180 : deg);
    CHECK(major_compression_direction_deg(with_major_axis(deg, 3.0, 1.0)) ==
          Approx(expected).margin(1e-9));
  }
  // The biaxial test's initial state: major compression vertical (90°).
  Mat2 s;
  s << -1e5, 0, 0, -3e5;
  CHECK(major_compression_direction_deg(s) == Approx(90.0));
}

TEST_CASE("non-coaxiality angle beta, including the branch near ±45°", "[analysis]") {
  struct Case {
    double stress_deg, strain_deg, beta;
  };
  for (const Case c : {Case{90, 90, 0}, Case{92, 90, 2}, Case{88, 90, -2}, Case{44, 46, -2},
                       Case{46, 44, 2}, Case{-44, 44, -88}, Case{-46, 46, 88}, Case{89, -89, -2},
                       Case{-89, 89, 2}, Case{10, -20, 30}}) {
    CAPTURE(c.stress_deg, c.strain_deg);
    const Mat2 s = with_major_axis(c.stress_deg, 4e5, 1e5);
    const Mat2 de = with_major_axis(c.strain_deg, 1e-4, -2e-4);  // dilatant increment
    CHECK(non_coaxiality_deg(s, de) == Approx(c.beta).margin(1e-9));
  }
  // Eq. 17 directly: tan 2θ = 2σ13/(σ33 − σ11) in compression-positive paper axes.
  const Mat2 s = with_major_axis(80.0, 4e5, 1e5);
  const double th =
      0.5 * std::atan2(2 * (-s(0, 1)), (-s(0, 0)) - (-s(1, 1))) * 180 / std::numbers::pi;
  CHECK(th == Approx(80.0 - 180.0 * (80.0 > 90.0)));
  CHECK(non_coaxiality_deg(Mat2::Identity() * -1e5, with_major_axis(30, 1, 0)) == 0.0);
}
