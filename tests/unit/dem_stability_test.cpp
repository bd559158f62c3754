// Failures the user must be told about: a time step above the critical one,
// non-finite motion, runaway overlaps.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/error.hpp"

using namespace femxdem;
using namespace dem_test;
using Catch::Matchers::Contains;

namespace {

dem::VeState two_discs(double overlap_ratio) {
  const double r = 0.5e-3;
  return make_state(mat(5e-3, 0, 0, 5e-3),
                    {{2e-3, 2.5e-3, r}, {2e-3 + 2 * r - overlap_ratio * r, 2.5e-3, r}});
}

}  // namespace

TEST_CASE("the critical time step is that of the stiffest two-disc oscillator",
          "[dem][stability]") {
  // Equal discs of mass m: normal ω² = 2kn/m, tangential with rotation
  // ω² = 6kt/m (1/m + r²/I = 3/m per disc), rolling ω² = 2kr/I with
  // I = m r²/2 and kr = kn·(0.1·2r)². With kt = kn the tangential mode is the
  // stiffest: dt_crit = 2/√(6kn/m), i.e. a time_step_factor of 2/√6 ≈ 0.8165.
  dem::VeState st = two_discs(0.0);
  dem::DemSettings s;
  const dem::VeModel m = dem::make_ve_model(s, st.discs);
  const double mass = s.density * pi * 0.25e-6;
  const double kn = s.stiffness_level * s.sigma3;
  CHECK(m.dt_critical == Approx(2 / std::sqrt(6 * kn / mass)).epsilon(1e-12));
  CHECK(m.dt == Approx(0.1 * std::sqrt(mass / kn)).epsilon(1e-12));
  // With kt = 0.1·kn the normal mode rules: dt_crit = 2/√(2kn/m).
  s.kt_over_kn = 0.1;
  CHECK(dem::make_ve_model(s, st.discs).dt_critical ==
        Approx(2 / std::sqrt(2 * kn / mass)).epsilon(1e-12));
}

TEST_CASE("a time step above the critical one is refused, naming dem.time_step_factor",
          "[dem][stability]") {
  dem::VeState st = two_discs(0.0);
  dem::DemSettings s;
  const double factor = GENERATE(0.82, 1.0, 5.0);  // > 2/√6 = 0.8165
  CAPTURE(factor);
  s.time_step_factor = factor;
  CHECK_THROWS_AS(dem::make_ve_model(s, st.discs), InputError);
  CHECK_THROWS_WITH(dem::make_ve_model(s, st.discs), Contains("dem.time_step_factor"));
  s.time_step_factor = 0.81;  // just below: accepted
  CHECK_NOTHROW(dem::make_ve_model(s, st.discs));
}

TEST_CASE("the allowed time_step_factor does not depend on sigma3", "[dem][stability]") {
  // The largest factor is dt_crit / sqrt(m/kn), a ratio of the stiffnesses:
  // the same at any confining pressure, and what the message offers.
  dem::VeState st = two_discs(0.0);
  dem::DemSettings s;
  s.time_step_factor = 5.0;
  std::string at_normal, at_tiny;
  try {
    dem::make_ve_model(s, st.discs);
  } catch (const InputError& e) {
    at_normal = e.what();
  }
  s.sigma3 = 1e-200;
  try {
    dem::make_ve_model(s, st.discs);
  } catch (const InputError& e) {
    at_tiny = e.what();
  }
  // kt = kn, so the tangential mode rules: 2/sqrt(6) (see the test above).
  std::ostringstream range;
  range << "allowed range (0, " << 2 / std::sqrt(6.0) << "]";
  CHECK_THAT(at_normal, Contains(range.str()));
  CHECK_THAT(at_tiny, Contains(range.str()));
}

TEST_CASE("a sigma3 or density too small for a finite time step is named, not the factor",
          "[dem][stability]") {
  dem::VeState st = two_discs(0.0);
  dem::DemSettings s;
  s.sigma3 = 5e-324;  // inside (0, 1e12]: kn = 5e-321, sqrt(m/kn) = inf
  CHECK_THROWS_WITH(dem::make_ve_model(s, st.discs), Contains("sigma3 = ") &&
                                                         Contains("not a finite positive number") &&
                                                         !Contains("time_step_factor ="));
  s = dem::DemSettings{};
  s.density = 5e-324;  // m = 0: sqrt(m/kn) = 0
  CHECK_THROWS_WITH(dem::make_ve_model(s, st.discs), Contains("dem.density"));
}

TEST_CASE("a non-finite velocity stops ve_step, naming the disc", "[dem][stability]") {
  const double r = 0.5e-3;
  dem::VeState st = hex_lattice(6, 4, 2 * r * (1 - 1e-4), r);
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  dem::VeWorkspace ws;
  dem::ve_step(model, st, ws, dem::CellMotion{});
  const double bad =
      GENERATE(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity());
  const int which = GENERATE(0, 1, 2);  // vx, vy, omega
  CAPTURE(bad, which);
  (which == 0 ? st.discs.vx : which == 1 ? st.discs.vy : st.discs.omega)[17] = bad;
  CHECK_THROWS_AS(dem::ve_step(model, st, ws, dem::CellMotion{}), SimulationError);
  dem::VeState again = hex_lattice(6, 4, 2 * r * (1 - 1e-4), r);
  (which == 0 ? again.discs.vx : which == 1 ? again.discs.vy : again.discs.omega)[17] = bad;
  CHECK_THROWS_WITH(dem::ve_step(model, again, ws, dem::CellMotion{}), Contains("disc 17"));
}

TEST_CASE("a runaway overlap stops the run, naming the contact and its discs", "[dem][stability]") {
  // max_overlap_ratio = 0.5 by default: an overlap of 0.6·r is a runaway,
  // 0.4·r is not.
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, two_discs(0.0).discs);
  dem::VeWorkspace ws;
  dem::VeState ok = two_discs(0.4);
  CHECK_NOTHROW(dem::ve_step(model, ok, ws, dem::CellMotion{}));
  dem::VeState bad = two_discs(0.6);
  CHECK_THROWS_AS(dem::ve_step(model, bad, ws, dem::CellMotion{}), SimulationError);
  dem::VeState bad2 = two_discs(0.6);
  CHECK_THROWS_WITH(dem::ve_step(model, bad2, ws, dem::CellMotion{}), Contains("discs 0 and 1"));
  dem::VeState bad3 = two_discs(0.6);
  CHECK_THROWS_WITH(dem::ve_step(model, bad3, ws, dem::CellMotion{}), Contains("contact 0"));
  // Through the driver too: an increment that squeezes the cell by 30%
  // drives the overlaps past the limit.
  const double r = 0.5e-3;
  dem::VeState lattice = hex_lattice(6, 4, 2 * r * (1 - 1e-4), r);
  dem::DriverSettings driver;
  driver.inertial_number = 1.0;  // violent on purpose
  driver.min_ramp_steps = 1;
  CHECK_THROWS_WITH(dem::apply_increment(model, lattice, ws, mat(-0.3, 0, 0, -0.3), driver),
                    Contains("runaway overlap"));
  dem::VeState lattice2 = hex_lattice(6, 4, 2 * r * (1 - 1e-4), r);
  CHECK_THROWS_AS(dem::apply_increment(model, lattice2, ws, mat(-0.3, 0, 0, -0.3), driver),
                  SimulationError);
}
