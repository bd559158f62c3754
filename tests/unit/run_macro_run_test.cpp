// The macro-run object every front end drives (run/macro_run.hpp): opening
// a scene and a checkpoint, the DEM material without a cast, and the stop
// flag that ends a step between VE calls.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <string>

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/checkpoint.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/fingerprint.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;

namespace {

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST_CASE("MacroRun: a DEM scene gives its DEM material, a closed-form one none", "[run]") {
  const MacroRun tiny(load_scene("femxdem-tiny"));
  REQUIRE(tiny.dem_material() != nullptr);
  CHECK(static_cast<const fem::Material*>(tiny.dem_material()) == &tiny.material());
  CHECK(tiny.material().ve_source() != nullptr);
  CHECK(tiny.run().fem.step == 0);
  CHECK(tiny.fingerprint() == scene_fingerprint(tiny.loaded().json));
  const MacroRun elastic(load_scene("elastic-biaxial"));
  CHECK(elastic.dem_material() == nullptr);
  CHECK(elastic.material().ve_source() == nullptr);
  CHECK_THROWS_AS(MacroRun(load_scene("cgm2-ve-small")), InputError);  // not a macro scene
}

TEST_CASE("MacroRun: a front end's view of the DEM material reads the material the Newton uses",
          "[run]") {
  MacroRun tiny(load_scene("femxdem-tiny"));
  DemRunView* view = tiny.dem_view();
  REQUIRE(view != nullptr);
  const dem::VeSource* ves = tiny.material().ve_source();
  REQUIRE(ves != nullptr);
  CHECK(&view->ves() == ves);  // the committed VEs the Newton's material holds
  CHECK(view->point_count() == tiny.run().problem.mesh.gauss_count());
  int weak = 0;
  for (int p = 0; p < view->point_count(); ++p) weak += view->weak(p) ? 1 : 0;
  CHECK(weak == 4);  // the imperfection element's four Gauss points
  CHECK(view->stats().ve_calls == 0);

  // Paths are queued only once a front end turns recording on, one entry per
  // committed sub-step with one path per point, and taking them empties the queue.
  view->committed_paths().record(true);
  tiny.advance();
  const auto paths = view->committed_paths().take();
  REQUIRE_FALSE(paths.empty());
  for (const auto& commit : paths)
    CHECK(commit.size() == static_cast<std::size_t>(view->point_count()));
  CHECK(static_cast<std::int64_t>(paths.size()) == tiny.run().fem.step);
  CHECK(view->committed_paths().take().empty());
  CHECK(view->stats().ve_calls == ves->ve_calls());
  CHECK(view->stats().ve_calls > 0);

  const MacroRun elastic(load_scene("elastic-biaxial"));
  CHECK(elastic.dem_view() == nullptr);
}

TEST_CASE("MacroRun: reopened from its checkpoint it is the run that wrote it", "[run]") {
  const LoadedScene loaded = load_scene("femxdem-tiny");
  MacroRun a(loaded);
  a.advance();
  const std::string dir = (std::filesystem::temp_directory_path() / "femxdem_macro_run").string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/checkpoint.bin";
  a.write_checkpoint(path);
  const CheckpointFile ck = read_checkpoint(path, a.fingerprint(), a.name());
  MacroRunStart start;
  start.checkpoint = &ck;
  MacroRun b(loaded, start);
  CHECK(b.run().fem.step == a.run().fem.step);
  CHECK(same_bits(b.run().fem.u, a.run().fem.u));
  a.advance();
  b.advance();
  CHECK(same_bits(b.run().fem.u, a.run().fem.u));
  CHECK(b.dem_material()->stats().ve_calls == a.dem_material()->stats().ve_calls);
  std::filesystem::remove_all(dir);
}

TEST_CASE("MacroRun: after a stop no VE call is made", "[run]") {
  MacroRun run(load_scene("femxdem-tiny"));
  run.advance();
  const auto calls = run.dem_material()->stats().ve_calls;
  // Asked to stop while the next step is in progress (as its first Newton
  // attempt ends): that step either ends there or gives up at its next VE
  // batch; either way nothing is computed after it.
  run.run().on_attempt = [&](const fem::StepReport&, double, fem::AttemptOutcome) {
    run.request_stop();
  };
  try {
    run.advance();
  } catch (const RunStopped&) {
  }
  CHECK(run.stop_requested());
  const auto after_stop = run.dem_material()->stats().ve_calls;
  CHECK(after_stop > calls);  // the first attempt's calls were made
  CHECK_THROWS_AS(run.advance(), RunStopped);
  CHECK(run.dem_material()->stats().ve_calls == after_stop);
}

TEST_CASE("MacroRun: a stop before a step computes nothing", "[run]") {
  MacroRun run(load_scene("femxdem-tiny"));
  run.request_stop();
  CHECK_THROWS_AS(run.advance(), RunStopped);
  CHECK(run.dem_material()->stats().ve_calls == 0);
  CHECK(run.run().history.size() == 1);  // step 0 only
  CHECK(run.run().fem.step == 0);
}

TEST_CASE(
    "DemMaterial: with the stop flag raised a trial batch throws RunStopped and changes nothing",
    "[run]") {
  MacroRun run(load_scene("femxdem-tiny"));
  DemMaterial& m = *run.dem_material();
  std::atomic<bool> stop{true};
  m.set_stop_flag(&stop);
  std::vector<Mat2> dF(4, Mat2::Zero()), sigma(4);
  dF[0](0, 0) = 1e-4;
  CHECK_THROWS_AS(m.trial(fem::point_requests(dF), sigma), RunStopped);
  CHECK(m.stats().ve_calls == 0);
  stop = false;
  m.trial(fem::point_requests(dF), sigma);  // lowered again, it computes
  CHECK(m.stats().ve_calls == 4);
}
