// Elastic moduli of a frictionless triangular lattice against the closed
// form for nearest-neighbour linear springs k (per unit thickness):
//   C11 = C22 = 3√3·k/4,  C12 = C66 = √3·k/4  (λ = μ = √3k/4).
// Derivation: C_abcd = (1/A_site)·Σ_{3 bonds} k·a²·n_a n_b n_c n_d with
// A_site = (√3/2)·a²; Σ n_x⁴ = 9/8, Σ n_x² n_y² = 3/8 over 0°, 60°, 120°.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/measures.hpp"

using namespace femxdem;
using namespace dem_test;

TEST_CASE("a frictionless triangular lattice has the closed-form spring-lattice moduli",
          "[dem][lattice]") {
  const double r = 0.5e-3;
  // Pre-compression η = δ0/a = 1e-5 keeps every contact closed under strains
  // of 1e-6. The Love–Weber increment is Δσ = C:Δε plus prestress terms
  // (rotation/stretch of the pre-loaded branch vectors, change of area), of
  // relative order fn0/(k·a) = δ0/a = 1e-5, plus a geometric non-linearity of
  // relative order |Δε| = 1e-6. Round-off: σ0 ~ 1e3 Pa, Δσ ~ 1e2 Pa, far above
  // 1e-16·σ0. So 1e-3 (the required tolerance) has a margin of ~50.
  const double eta = 1e-5;
  const double eps = 1e-6;
  const int nx = 6, ny = 6;                       // 36 sites; ny even for periodicity
  const double cell_angle = GENERATE(0.0, 0.37);  // the lattice is isotropic
  dem::VeState st = hex_lattice(nx, ny, 2 * r * (1 - eta), r, rotation(cell_angle));
  dem::DemSettings s;
  s.friction = 0.0;
  s.rolling = false;
  s.bonds = false;
  const dem::VeModel model = dem::make_ve_model(s, st.discs);
  const double k = model.contact.kn;
  const double C11 = 3 * std::sqrt(3.0) * k / 4, C12 = std::sqrt(3.0) * k / 4, C66 = C12;
  dem::VeWorkspace ws;
  dem::rebuild_neighbors(model, st, ws);
  dem::compute_forces(model, st, false);
  REQUIRE(dem::count_contacts(st).contacts == 3 * nx * ny);  // 6 neighbours per site

  const auto [name, f00, f01, f10, f11] =
      GENERATE(table<const char*, double, double, double, double>({
          {"uniaxial x extension", 1, 0, 0, 0},
          {"uniaxial x compression", -1, 0, 0, 0},
          {"uniaxial y", 0, 0, 0, 1},
          {"biaxial", 1, 0, 0, 1},
          {"biaxial compression", -1, 0, 0, -1},
          {"pure shear (symmetric)", 0, 0.5, 0.5, 0},
          {"simple shear", 0, 1, 0, 0},
          {"mixed", 0.3, -0.8, 0.2, -0.6},
      }));
  CAPTURE(name, cell_angle);
  const Mat2 dF = eps * mat(f00, f01, f10, f11);
  const Mat2 e = 0.5 * (dF + dF.transpose());  // small strain
  // Isotropic plane elasticity: σ = λ tr(ε) I + 2μ ε with λ = C12, μ = C66.
  const Mat2 expected = C12 * e.trace() * Mat2::Identity() + 2 * C66 * e;
  REQUIRE(C11 == Approx(C12 + 2 * C66));  // isotropy of the triangular lattice

  const Mat2 sigma0 = st.stress;
  // Isotropic prestress: σ0 = −p·I.
  CHECK(std::fabs(sigma0(0, 1)) <= 1e-9 * std::fabs(sigma0(0, 0)));
  CHECK(sigma0(0, 0) == Approx(sigma0(1, 1)).epsilon(1e-9));
  dem::DriverSettings driver;
  const dem::IncrementReport rep = dem::apply_increment(model, st, ws, dF, driver);
  CHECK_FALSE(rep.capped);
  const Mat2 dsigma = st.stress - sigma0;
  const double scale = C11 * eps;
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      INFO("component " << a << c << ": dsigma " << dsigma(a, c) << " expected " << expected(a, c));
      CHECK(std::fabs(dsigma(a, c) - expected(a, c)) <= 1e-3 * scale);
    }
  // The lattice deformed affinely: no disc moved in reduced coordinates
  // beyond round-off (every disc stays in equilibrium by symmetry).
  CHECK(dem::unbalanced_force_ratio(st) < 1e-9);
}
