// macro.load_schedule (fem/biaxial.hpp): the nominal load steps of a
// schedule of [eps11_until, load_step] pairs, then macro.load_step. On the
// closed-form elastic scene every step converges uncut, so the strain each
// row reaches is the sum of the schedule's steps up to it, segment by
// segment, each segment's last step ending on its eps11_until.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "femxdem/error.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;

namespace {

LoadedScene elastic_with(const nlohmann::json& schedule, double target = 0.004,
                         double load_step = 0.001) {
  LoadedScene s = load_scene("elastic-biaxial");
  s.json["macro"]["axial_strain_target"] = target;
  s.json["macro"]["load_step"] = load_step;
  if (!schedule.is_null()) s.json["macro"]["load_schedule"] = schedule;
  return s;
}

std::string refusal(const nlohmann::json& schedule, double target = 0.004) {
  try {
    parse_macro_scene(elastic_with(schedule, target));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("load schedule: the strains reached are the schedule's sums", "[fem][load_schedule]") {
  // 0 → 0.001 in steps of 2.5e-4 (4), → 0.0017 in steps of 3e-4 (0.3, 0.3, then
  // the 0.1 left: 3), then macro.load_step 1e-3 to 0.004 (0.0027, 0.0037, 0.004: 3).
  const nlohmann::json schedule = nlohmann::json::parse("[[0.001, 2.5e-4], [0.0017, 3e-4]]");
  const std::vector<double> expected_steps = {2.5e-4, 2.5e-4, 2.5e-4, 2.5e-4, 3e-4,
                                              3e-4,   1e-4,   1e-3,   1e-3,   3e-4};
  MacroRun run(elastic_with(schedule));
  REQUIRE(run.run().nominal_steps_total == static_cast<int>(expected_steps.size()));
  REQUIRE(fem::nominal_step_count(run.scene().config) == 10);
  while (!fem::biaxial_finished(run.run())) run.advance();
  const std::vector<fem::MacroRecord>& h = run.run().history;
  REQUIRE(h.size() == expected_steps.size() + 1);  // step 0 and one row per step (none cut)
  double sum = 0;
  for (std::size_t k = 0; k < expected_steps.size(); ++k) {
    sum += expected_steps[k];
    INFO("row " << k + 1);
    CHECK(h[k + 1].load_step == Approx(expected_steps[k]).epsilon(1e-9));
    CHECK(h[k + 1].eps11 == Approx(sum).margin(1e-12));
  }
  // Each segment ends on its eps11_until, the run on the target.
  CHECK(h[4].eps11 == Approx(0.001).margin(1e-12));
  CHECK(h[7].eps11 == Approx(0.0017).margin(1e-12));
  CHECK(h.back().eps11 == Approx(0.004).margin(1e-12));
}

TEST_CASE("load schedule: without one, the steps are macro.load_step's", "[fem][load_schedule]") {
  const MacroScene s = parse_macro_scene(elastic_with(nullptr));
  CHECK(s.config.load_schedule.empty());
  CHECK(fem::nominal_step_count(s.config) == 4);
  for (int n = 0; n < 4; ++n) {
    CHECK(fem::nominal_step(s.config, n).start == 0.001 * n);
    CHECK(fem::nominal_step(s.config, n).size == std::min(0.001, 0.004 - 0.001 * n));
  }
  // A schedule that ends on the target leaves no steps of macro.load_step.
  const MacroScene all = parse_macro_scene(elastic_with(nlohmann::json::parse("[[0.004, 5e-4]]")));
  CHECK(fem::nominal_step_count(all.config) == 8);
  CHECK(fem::nominal_step(all.config, 7).start == Approx(0.0035));
  CHECK(fem::nominal_step(all.config, 7).size == Approx(5e-4));
}

TEST_CASE("load schedule: bad schedules are refused naming the key", "[fem][load_schedule]") {
  const auto refused = [](const std::string& schedule, const std::string& words) {
    const std::string m = refusal(nlohmann::json::parse(schedule));
    INFO(schedule << " -> " << m);
    CHECK(m.find("macro.load_schedule") != std::string::npos);
    CHECK(m.find(words) != std::string::npos);
  };
  refused("[[0.002, 1e-4], [0.001, 1e-4]]", "must increase");  // not increasing
  refused("[[0.001, 1e-4], [0.001, 1e-4]]", "must increase");  // repeated
  refused("[[0, 1e-4]]", "must increase");                     // not positive
  refused("[[-0.001, 1e-4]]", "must increase");
  refused("[[0.005, 1e-4]]", "at most macro.axial_strain_target");  // beyond the target (0.004)
  refused("[[0.001, 0]]", "load_step must be in (0, 0.5]");
  refused("[[0.001, -1e-4]]", "load_step must be in (0, 0.5]");
  refused("[[0.001, 1e-12]]", "more than 1000000");  // a billion steps
  refused("[[0.001]]", "pairs of numbers");
  refused("[0.001, 1e-4]", "pairs of numbers");
  refused("[[\"0.001\", 1e-4]]", "pairs of numbers");
  refused("{\"until\": 0.001}", "pairs of numbers");
  CHECK(refusal(nlohmann::json::parse("[[0.001, 2.5e-4], [0.002, 5e-4]]")).empty());
}

TEST_CASE("load schedule: the VE ramp-length check takes the largest step, a schedule's included",
          "[fem][load_schedule]") {
  LoadedScene s = load_scene("femxdem-tiny");  // a DEM scene: its VE ramp is checked
  s.json["macro"]["axial_strain_target"] = 0.004;
  s.json["macro"]["load_step"] = 5e-4;
  const MacroScene plain = parse_macro_scene(s);
  CHECK(plain.ve.increment == 5e-4);
  CHECK(plain.ve.increment_key == "macro.load_step");
  s.json["macro"]["load_schedule"] = nlohmann::json::parse("[[0.001, 2.5e-4], [0.003, 1e-3]]");
  const MacroScene scheduled = parse_macro_scene(s);
  CHECK(scheduled.ve.increment == 1e-3);
  CHECK(scheduled.ve.increment_key == "macro.load_schedule[1]");
}
