// Determinism the macro solver relies on: a copied VeState re-run through the
// same increment gives bit-identical arrays (Newton iterations and tangent
// perturbations re-run increments from a committed copy).
#include <catch2/catch.hpp>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/prepare.hpp"

using namespace femxdem;
using namespace dem_test;

TEST_CASE("re-running an increment from a copied state is bit-identical", "[dem][determinism]") {
  dem::PackingSettings packing;
  packing.discs = 120;
  packing.seed = 8;
  dem::BondSettings bonds;
  bonds.clusters = 4;
  bonds.cluster_size = 10;
  dem::DemSettings dem;
  dem::DriverSettings driver;
  const dem::VeState prepared = dem::prepare_ve(packing, bonds, dem, driver);
  const dem::VeModel model = dem::make_ve_model(dem, prepared.discs);

  // Load the packing first so it carries contact histories, sliding and
  // (possibly) broken bonds: a shear + compression increment large enough to
  // move things around.
  dem::VeState committed = prepared;
  dem::VeWorkspace ws_main;
  const Mat2 dF1 = mat(-2e-3, 3e-3, 0.0, 1e-3);
  dem::apply_increment(model, committed, ws_main, dF1, driver);

  const Mat2 dF = mat(-5e-4, 1e-3, -2e-4, 2e-4);
  SECTION("same workspace, reused") {
    dem::VeState a = committed, b = committed;
    dem::apply_increment(model, a, ws_main, dF, driver);
    dem::apply_increment(model, b, ws_main, dF, driver);
    const std::string diff = state_differences(a, b);
    INFO("differing fields: " << diff);
    CHECK(diff.empty());
    CHECK(a.step > committed.step);
  }
  SECTION("fresh workspaces, and a workspace dirtied by another state") {
    dem::VeState a = committed, b = committed;
    dem::VeWorkspace fresh, dirty;
    dem::VeState other = prepared;
    dem::apply_increment(model, other, dirty, mat(1e-3, 0, 0, -1e-3), driver);
    dem::apply_increment(model, a, fresh, dF, driver);
    dem::apply_increment(model, b, dirty, dF, driver);
    const std::string diff = state_differences(a, b);
    INFO("differing fields: " << diff);
    CHECK(diff.empty());
  }
  SECTION("with the lateral stress servo of the biaxial test") {
    dem::StressControl lateral;
    lateral.held = {true, false};
    lateral.target = {-dem.sigma3, 0.0};
    dem::VeState a = committed, b = committed;
    dem::VeWorkspace wa, wb;
    const Mat2 axial = mat(0, 0, 0, -1e-3);
    dem::apply_increment(model, a, wa, axial, driver, lateral);
    dem::apply_increment(model, b, wb, axial, driver, lateral);
    const std::string diff = state_differences(a, b);
    INFO("differing fields: " << diff);
    CHECK(diff.empty());
  }
  SECTION("the committed copy is untouched by runs on its copies") {
    const dem::VeState snapshot = committed;
    dem::VeState a = committed;
    dem::apply_increment(model, a, ws_main, dF, driver);
    CHECK(state_differences(snapshot, committed).empty());
    CHECK_FALSE(state_differences(a, committed).empty());
  }
}

TEST_CASE("observing forces with ve_evaluate_forces does not change the trajectory",
          "[dem][determinism]") {
  // ve_evaluate_forces is documented as evaluating forces "without moving
  // anything ... so the history is unchanged": a run observed between steps
  // must stay bit-identical to an unobserved one.
  const double r = 0.5e-3;
  dem::VeState st = hex_lattice(6, 6, 2 * r * (1 - 2e-4), r);
  dem::DemSettings s;
  s.bonds = false;
  const dem::VeModel model = dem::make_ve_model(s, st.discs);
  dem::VeWorkspace ws;
  dem::rebuild_neighbors(model, st, ws);
  // Slow simple shear of the cell: the contacts build up tangential forces.
  dem::CellMotion shear;
  shear.E = mat(1, 1e-6, 0, 1);
  shear.spin = -0.5e-6;
  for (int k = 0; k < 50; ++k) dem::ve_step(model, st, ws, shear);
  dem::VeState observed = st;
  dem::ve_evaluate_forces(model, observed);
  CHECK(same_bits(observed.stress, st.stress) ==
        false);  // it did evaluate (st.stress is one step old)
  for (int k = 0; k < 50; ++k) {
    dem::ve_step(model, st, ws, shear);
    dem::ve_step(model, observed, ws, shear);
  }
  const std::string diff = state_differences(st, observed);
  INFO("differing fields: " << diff);
  CHECK(diff.empty());
}
