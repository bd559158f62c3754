// driver.average_last_steps: the stress an increment reports is the mean of
// the last steps of its fixed relaxation; the trajectory itself is untouched.
#include <catch2/catch.hpp>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/prepare.hpp"
#include "femxdem/error.hpp"
#include "femxdem/scene/registry.hpp"
#include "femxdem/scene/ve_scene.hpp"

using namespace femxdem;
using namespace dem_test;

TEST_CASE("the averaged stress is the mean of the last relaxation steps", "[dem][driver]") {
  dem::PackingSettings packing;
  packing.discs = 60;
  packing.seed = 3;
  dem::BondSettings bonds;
  bonds.clusters = 2;
  bonds.cluster_size = 8;
  dem::DemSettings dem;
  dem::DriverSettings driver;
  const dem::VeState prepared = dem::prepare_ve(packing, bonds, dem, driver);
  const dem::VeModel model = dem::make_ve_model(dem, prepared.discs);
  const Mat2 dF = mat(-2e-3, 5e-4, 0.0, 1e-3);

  driver.check_every = 50;
  driver.fixed_relax_steps = 200;
  driver.average_last_steps = 0;
  dem::VeState plain = prepared;
  dem::VeWorkspace ws_plain;
  dem::apply_increment(model, plain, ws_plain, dF, driver);

  driver.average_last_steps = 50;
  dem::VeState averaged = prepared;
  dem::VeWorkspace ws_avg;
  dem::apply_increment(model, averaged, ws_avg, dF, driver);

  // The same increment stopped 50 steps early, then those 50 steps by hand.
  driver.average_last_steps = 0;
  driver.fixed_relax_steps = 150;
  dem::VeState by_hand = prepared;
  dem::VeWorkspace ws_hand;
  dem::apply_increment(model, by_hand, ws_hand, dF, driver);
  Mat2 sum = Mat2::Zero();
  for (int k = 0; k < 50; ++k) {
    dem::ve_step(model, by_hand, ws_hand, dem::CellMotion{});
    sum += by_hand.stress;
  }
  const Mat2 mean = sum / 50.0;

  // Same trajectory: positions are bit-identical with and without averaging.
  CHECK(std::memcmp(plain.discs.sx.data(), averaged.discs.sx.data(),
                    plain.discs.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(by_hand.discs.sx.data(), averaged.discs.sx.data(),
                    plain.discs.size() * sizeof(double)) == 0);
  // The plain increment reports the last step's stress, the averaged one the mean.
  CHECK((plain.stress - by_hand.stress).norm() == 0);
  const double scale = mean.norm();
  REQUIRE(scale > 0);
  CHECK((averaged.stress - mean).norm() <= 1e-12 * scale);
  // The ringing the average removes is really there (the test could fail).
  CHECK((plain.stress - mean).norm() > 1e-6 * scale);
}

TEST_CASE("driver.average_last_steps needs a fixed relaxation at least as long",
          "[dem][driver][scene]") {
  LoadedScene s = load_scene("cgm2-ve-small");
  s.json["driver"]["fixed_relax_steps"] = 0;
  s.json["driver"]["average_last_steps"] = 100;
  CHECK_THROWS_WITH(parse_ve_scene(s), Catch::Contains("driver.average_last_steps") &&
                                           Catch::Contains("fixed_relax_steps > 0"));
  s.json["driver"]["fixed_relax_steps"] = 50;
  CHECK_THROWS_WITH(parse_ve_scene(s), Catch::Contains("driver.average_last_steps") &&
                                           Catch::Contains("[0, driver.fixed_relax_steps = 50]"));
  s.json["driver"]["fixed_relax_steps"] = 200;
  CHECK(parse_ve_scene(s).driver.average_last_steps == 100);
}
