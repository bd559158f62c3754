// The band width from the profile across it (analysis/band_width.hpp) on
// synthetic Gauss-point fields of known full width at half maximum: a
// Gaussian or a tent of the strain across a straight band at a known angle,
// on the 5 × 10 and 10 × 20 Q8 meshes of the paper's and the teaching
// scenes' 1 × 2 specimen.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "femxdem/analysis/band.hpp"
#include "femxdem/analysis/band_width.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/mesh.hpp"
#include "femxdem/fem/q8.hpp"

using namespace femxdem;
using namespace femxdem::analysis;

namespace {

constexpr double kW = 1.0, kH = 2.0;  // specimen [m]

struct MeshData {
  std::vector<Vec2> nodes;
  std::vector<std::array<std::int32_t, 8>> elements;
  std::vector<Vec2> gauss;      // [4·elements] positions, kGauss2x2 order
  std::vector<Vec2> centroids;  // [elements] map of ξ = η = 0
};

MeshData mesh_data(int nx, int ny) {
  const fem::Mesh m = fem::make_structured_mesh(kW, kH, nx, ny);
  MeshData d;
  d.nodes = m.x0;
  for (const fem::Element& el : m.elements) {
    std::array<std::int32_t, 8> c{};
    for (std::size_t a = 0; a < 8; ++a) c[a] = el[a];
    d.elements.push_back(c);
    const fem::NodeCoords xe = fem::element_coordinates(m.x0, el);
    for (const fem::GaussPoint& g : fem::kGauss2x2)
      d.gauss.push_back(xe.transpose() * fem::q8_shape(g.xi, g.eta));
    d.centroids.push_back(xe.transpose() * fem::q8_shape(0, 0));
  }
  return d;
}

// A profile f(s) of the signed distance s from the line through the
// specimen's centre at angle_deg, sampled at the Gauss points.
std::vector<double> profile_field(const MeshData& d, double angle_deg,
                                  const std::function<double(double)>& f) {
  const double a = angle_deg * std::numbers::pi / 180;
  const Vec2 normal(-std::sin(a), std::cos(a)), centre(kW / 2, kH / 2);
  std::vector<double> v;
  for (const Vec2& p : d.gauss) v.push_back(f((p - centre).dot(normal)));
  return v;
}

// A Gaussian of full width at half maximum w: exp(−4 ln 2 (s/w)²).
std::function<double(double)> gaussian(double w) {
  return [w](double s) { return std::exp(-4 * std::log(2.0) * (s / w) * (s / w)); };
}
// A tent of full width at half maximum w: max(0, 1 − |s|/w).
std::function<double(double)> tent(double w) {
  return [w](double s) { return std::max(0.0, 1 - std::fabs(s) / w); };
}

// The band as the detector would give it for a straight band through the
// centre: the exact angle, and as main segment the elements whose centroid
// is within half a cell of the centre line (the elements the band crosses
// in their middle).
Band exact_band(const MeshData& d, double angle_deg, double cell) {
  const double a = angle_deg * std::numbers::pi / 180;
  const Vec2 normal(-std::sin(a), std::cos(a)), centre(kW / 2, kH / 2);
  Band b;
  b.angle_deg = angle_deg;
  for (std::size_t e = 0; e < d.centroids.size(); ++e)
    if (std::fabs((d.centroids[e] - centre).dot(normal)) < 0.5 * cell)
      b.elements.push_back(static_cast<int>(e));
  b.segment = b.elements;
  b.segments = 1;
  return b;
}

}  // namespace

// Tolerance: 10 % of the width w when w spans at least 1.75 elements (h),
// a quarter element below. The field between the Gauss points is the
// bilinear through an element's four values, extrapolated past them towards
// the element's sides; an element that straddles the peak then overshoots
// it by O((h/w)² of its curvature), which raises the half maximum and
// narrows the width: measured (a Python model of the same construction)
// −12 % for a tent of 1.25 elements at 45°, within ±10 % from 1.75 elements
// on, within ±4 % from 2.5 Gaussian elements.
namespace {
double tolerance(double w, double h) {
  return w >= 1.75 * h - 1e-12 ? 0.1 * w : 0.25 * h;
}
}  // namespace

TEST_CASE("band width fwhm: Gaussian and tent profiles across bands at 0, 45 and 60 degrees",
          "[analysis][band][fwhm]") {
  for (auto [nx, ny] : {std::pair{5, 10}, std::pair{10, 20}}) {
    const MeshData d = mesh_data(nx, ny);
    const double h = kW / nx;
    for (double angle : {0.0, 45.0, 60.0}) {
      // 1.25, 1.75 and 2.5 elements of the coarse mesh; 2.5 to 5 of the fine one.
      for (double w : {0.25, 0.35, 0.5}) {
        for (int shape = 0; shape < 2; ++shape) {
          CAPTURE(nx, ny, angle, w, shape);
          const std::vector<double> v = profile_field(d, angle, shape == 0 ? gaussian(w) : tent(w));
          const Band b = exact_band(d, angle, h);
          REQUIRE(b.segment.size() >= 2);
          const FwhmWidth r = band_width_fwhm(d.nodes, d.elements, v, b);
          CHECK(r.reason.empty());
          CHECK(r.tried == static_cast<int>(b.segment.size()));
          CHECK(r.lines >= 2);
          CHECK(r.width == Approx(w).margin(tolerance(w, h)));
        }
      }
    }
  }
}

// The width reads the field, not the mesh: five widths between one and two
// elements of the coarse mesh come out in their order, each within the
// tolerance, where the elements' area / length (Band::width) of the same
// segment is one value for all.
TEST_CASE("band width fwhm is not quantised by the element size", "[analysis][band][fwhm]") {
  const MeshData d = mesh_data(5, 10);
  const Band b = exact_band(d, 45.0, 0.2);
  double last = 0;
  for (double w : {0.25, 0.28, 0.3, 0.32, 0.35}) {
    CAPTURE(w);
    const FwhmWidth r = band_width_fwhm(d.nodes, d.elements, profile_field(d, 45, gaussian(w)), b);
    CHECK(r.width == Approx(w).margin(tolerance(w, 0.2)));
    CHECK(r.width > last);
    last = r.width;
  }
}

// A band one element thick (every Gauss point of a row of elements at 1,
// the rest at 0, the classical first-gradient picture): the field says one
// element, and the measure says so, within one sample spacing (cell / 20)
// each side (a sample that falls on the element's side reads the band's
// value, and the crossing is placed half a spacing beyond it).
TEST_CASE("band width fwhm of a one-element band is the element", "[analysis][band][fwhm]") {
  for (auto [nx, ny] : {std::pair{5, 10}, std::pair{10, 20}}) {
    CAPTURE(nx, ny);
    const MeshData d = mesh_data(nx, ny);
    const double h = kW / nx;
    std::vector<double> v(d.gauss.size(), 0.0);
    const int row = ny / 2;
    for (int i = 0; i < nx; ++i)
      for (int g = 0; g < 4; ++g) v[static_cast<std::size_t>(4 * (row * nx + i) + g)] = 1.0;
    const Band b = detect_band_on_mesh(d.nodes, d.elements, d.gauss, v);
    REQUIRE(b.segment.size() == static_cast<std::size_t>(nx));
    CHECK(b.angle_deg == Approx(0).margin(1e-9));
    const FwhmWidth r = band_width_fwhm(d.nodes, d.elements, v, b);
    CHECK(r.lines == nx);
    CHECK(r.width == Approx(h).margin(2 * h / 20));
  }
}

// End to end as band.csv does it: the detector's band (its own angle and
// main segment) on a Gaussian at 45° over a small background.
TEST_CASE("band width fwhm on the detector's band", "[analysis][band][fwhm]") {
  for (auto [nx, ny] : {std::pair{5, 10}, std::pair{10, 20}}) {
    CAPTURE(nx, ny);
    const MeshData d = mesh_data(nx, ny);
    const double w = 0.35;
    const std::vector<double> v = profile_field(d, 45, gaussian(w));
    const Band b = detect_band_on_mesh(d.nodes, d.elements, d.gauss, v);
    REQUIRE(b.segment.size() >= 2);
    // The detector's angle on the 5 × 10 cells is 50°: lines 5° off the
    // normal read the width 1/cos 5° = 0.4 % wider, well inside the tolerance.
    CHECK(b.angle_deg == Approx(45).margin(8));
    const FwhmWidth r = band_width_fwhm(d.nodes, d.elements, v, b);
    CHECK(r.lines >= 2);
    CHECK(r.width == Approx(w).margin(tolerance(w, kW / nx)));
  }
}

TEST_CASE("band width fwhm: no band, no width", "[analysis][band][fwhm]") {
  const MeshData d = mesh_data(5, 10);
  const std::vector<double> uniform(d.gauss.size(), 0.01);
  // The detector finds no band in a homogeneous field.
  const Band none = detect_band_on_mesh(d.nodes, d.elements, d.gauss, uniform);
  REQUIRE(none.empty());
  FwhmWidth r = band_width_fwhm(d.nodes, d.elements, uniform, none);
  CHECK(std::isnan(r.width));
  CHECK(r.reason == "no band");
  // Given a band anyway, a uniform field never falls to half its maximum.
  r = band_width_fwhm(d.nodes, d.elements, uniform, exact_band(d, 45, 0.2));
  CHECK(std::isnan(r.width));
  CHECK(r.lines == 0);
  CHECK_FALSE(r.reason.empty());
  // A main segment of one element has no angle, hence no normal.
  Band one;
  one.elements = one.segment = {7};
  one.angle_deg = std::numeric_limits<double>::quiet_NaN();
  r = band_width_fwhm(d.nodes, d.elements, profile_field(d, 0, gaussian(0.3)), one);
  CHECK(std::isnan(r.width));
  CHECK_FALSE(r.reason.empty());
  // A field of the wrong size is refused.
  CHECK_THROWS_AS(band_width_fwhm(d.nodes, d.elements, std::vector<double>(5, 1.0), one),
                  InputError);
}
