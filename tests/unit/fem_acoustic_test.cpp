// The localisation indicator (fem/acoustic.hpp, fem/bifurcation.hpp):
// closed-form acoustic tensors, the minimiser against a tangent with a
// known loss-of-ellipticity direction, and a biaxial run with the linear
// elastic law, whose normalised indicator must stay 1.
#include <unistd.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "fem_test_helpers.hpp"
#include "femxdem/fem/acoustic.hpp"
#include "femxdem/fem/bifurcation.hpp"
#include "femxdem/fem/linear_elastic.hpp"

using namespace femxdem;
using namespace femxdem::fem;
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Lame {
  double lambda, mu;
};
Lame lame(double E, double nu) {
  return {E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))};
}

// C_iso + s·(t⊗m)⊗(t⊗m), m = (cos α, sin α), t = (−sin α, cos α): a plane
// with normal m that is softer in shear by s (s < 0). A(n) gains
// s·(m·n)²·t⊗t, so det A(n) = μ(λ+2μ)[1 + s(m·n)²((t·n)²/(λ+2μ) + (t·n⊥)²/μ)],
// smallest at n = m, where it is μ(λ+2μ)(1 + s/μ): zero at s = −μ.
Tangent4 weak_plane(double E, double nu, double alpha_deg, double s) {
  Tangent4 L = linear_elastic_tangent(E, nu);
  const double a = alpha_deg * kDeg;
  const double m[2] = {std::cos(a), std::sin(a)}, t[2] = {-std::sin(a), std::cos(a)};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l)
          L(pair_index(i, j), pair_index(k, l)) += s * t[i] * m[j] * t[k] * m[l];
  return L;
}

// Distance of two angles on the 180°-periodic circle.
double angle_gap(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("isotropic elasticity: det A(n) = mu(lambda + 2mu) in every direction", "[fem]") {
  const double E = 7.5e8, nu = 0.3;
  const auto [lambda, mu] = lame(E, nu);
  const double expected = mu * (lambda + 2 * mu);
  Mat2 sigma;
  sigma << -2.0e6, 3.0e5, 3.0e5, -1.0e6;  // a prestress: its nominal terms cancel in A(n)
  const Tangent4 L = nominal_tangent(linear_elastic_tangent(E, nu), sigma);
  for (double theta_deg = 0; theta_deg < 360; theta_deg += 7.3)
    CHECK(acoustic_det(L, theta_deg * kDeg) == Approx(expected).epsilon(1e-12));
  const AcousticMinimum m = minimise_acoustic_det(L);
  CHECK(m.det == Approx(expected).epsilon(1e-12));
  CHECK(m.normal_deg >= 0);
  CHECK(m.normal_deg < 180);
  CHECK(m.band_deg == Approx(std::fmod(m.normal_deg + 90, 180)).margin(1e-9));
}

TEST_CASE("nominal tangent: L = C + sigma_ij delta_kl - sigma_il delta_jk", "[fem]") {
  // Against the nominal stress P = J sigma F^-T of a material whose Cauchy
  // stress does not change (C = 0), differentiated numerically.
  Mat2 sigma;
  sigma << -3.0, 0.7, 0.7, -1.0;
  const Tangent4 L = nominal_tangent(Tangent4::Zero(), sigma);
  const double h = 1e-7;
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < 2; ++l) {
      Mat2 F = Mat2::Identity();
      F(k, l) += h;
      const Mat2 P = F.determinant() * sigma * F.inverse().transpose();
      const Mat2 dP = (P - sigma) / h;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          CHECK(L(pair_index(i, j), pair_index(k, l)) == Approx(dP(i, j)).margin(1e-6));
    }
}

TEST_CASE("a plane softened in shear: the minimiser finds its normal and det", "[fem]") {
  const double E = 1.0e9, nu = 0.25;
  const auto [lambda, mu] = lame(E, nu);
  // Angles off the 1° sweep grid, near both ends of [0°, 180°) and on it.
  for (double alpha : {37.3, 0.4, 179.62, 90.0, 123.456789}) {
    for (double s_over_mu : {-0.5, -1.0, -1.3}) {
      const AcousticMinimum m = minimise_acoustic_det(weak_plane(E, nu, alpha, s_over_mu * mu));
      INFO("alpha = " << alpha << ", s/mu = " << s_over_mu);
      CHECK(angle_gap(m.normal_deg, alpha) < 1e-5);
      CHECK(angle_gap(m.band_deg, alpha + 90) < 1e-5);
      CHECK(m.normal_deg >= 0);
      CHECK(m.normal_deg < 180);
      CHECK(m.band_deg >= 0);
      CHECK(m.band_deg < 180);
      CHECK(m.det == Approx(mu * (lambda + 2 * mu) * (1 + s_over_mu)).margin(1e-9 * mu * mu));
      if (s_over_mu < -1) CHECK(m.det < 0);  // past the loss of ellipticity
    }
  }
}

TEST_CASE("biaxial run with bifurcation: linear elasticity stays at acoustic_det = 1", "[fem]") {
  const fs::path base =
      fs::temp_directory_path() / ("femxdem_acoustic_" + std::to_string(::getpid()));
  fs::remove_all(base);
  BiaxialConfig c = fem_test::tight_config(2, 4, 0.003, 0.001);
  c.weak_element = 3;  // a softer element: the tangent differs between points, not the indicator
  LinearElasticParams p;
  p.E = 1000.0;
  p.nu = 0.3;
  p.initial_pressure = 1.0;
  p.weak_factor = 0.5;
  auto run_with = [&](bool bifurcation, const fs::path& dir) {
    LinearElastic mat(p);
    BiaxialRun run = biaxial_start(c, mat);
    run.bifurcation = bifurcation;
    biaxial_run(run, mat, dir.string());
    return run.output.acoustic_reference;
  };
  const std::vector<double> ref_off = run_with(false, base / "off");
  const std::vector<double> ref_on = run_with(true, base / "on");
  CHECK(ref_off.empty());
  REQUIRE(ref_on.size() == 32);
  // The reference of a point is its μ(λ+2μ), the weak element's with E/2.
  const auto [lambda, mu] = lame(p.E, p.nu);
  CHECK(ref_on[0] == Approx(mu * (lambda + 2 * mu)).epsilon(1e-6));
  CHECK(ref_on[4 * 2] == Approx(0.25 * mu * (lambda + 2 * mu)).epsilon(1e-6));

  const auto off = lines(base / "off" / "gauss.csv");
  const auto on = lines(base / "on" / "gauss.csv");
  REQUIRE(on.size() == off.size());
  REQUIRE(on.size() == 1 + 4 * 32);  // steps 0 … 3
  CHECK(on[0] == off[0] + ",acoustic_det,critical_angle_deg");
  for (std::size_t r = 1; r < on.size(); ++r) {
    // Every other column as without the indicator, byte for byte.
    CHECK(on[r].rfind(off[r] + ",", 0) == 0);
    const std::vector<std::string> f = split(on[r]);
    REQUIRE(f.size() == split(off[r]).size() + 2);
    const double det = std::stod(f[f.size() - 2]), angle = std::stod(f.back());
    CHECK(det == Approx(1.0).margin(1e-6));
    CHECK(angle >= 0);
    CHECK(angle < 180);
  }
  // macro.csv: the same but for the wall times.
  const auto macro_off = lines(base / "off" / "macro.csv");
  const auto macro_on = lines(base / "on" / "macro.csv");
  REQUIRE(macro_on.size() == macro_off.size());
  const auto header = split(macro_on[0]);
  for (std::size_t r = 0; r < macro_on.size(); ++r) {
    auto a = split(macro_on[r]), b = split(macro_off[r]);
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      if (header[k] != "wall_s") CHECK(a[k] == b[k]);
  }
  const std::string vtu = [&] {
    std::ifstream in(base / "on" / "vtk" / "gauss_000003.vtu");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  CHECK(vtu.find("Name=\"acoustic_det\"") != std::string::npos);
  fs::remove_all(base);
}
