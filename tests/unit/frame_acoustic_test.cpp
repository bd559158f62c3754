// The localisation indicator in the explorer's data (frame/run_view.hpp):
// the acoustic_det and critical_angle_deg fields of a run with
// macro.output.bifurcation, and the timeline's band onset. No GL.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "femxdem/frame/run_view.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;
using namespace femxdem::frame;

namespace {

RunSnapshot elastic_snapshot(bool bifurcation, int steps) {
  LoadedScene loaded = load_scene("elastic-biaxial");
  loaded.json["macro"]["output"]["bifurcation"] = bifurcation;
  MacroRun macro(loaded);
  RunRecorder rec;
  rec.record(macro.run(), macro.material());
  for (int k = 0; k < steps; ++k) {
    macro.advance();
    rec.record(macro.run(), macro.material());
  }
  RunSnapshot s;
  rec.fill(macro.run(), s);
  return s;
}

// s with history entry k's acoustic_det set to `v` at point 7.
void set_det(RunSnapshot& s, std::size_t k, double v) {
  const int f = run_field_index(s, "acoustic_det");
  auto rec = std::make_shared<StepRecord>(*s.history[k]);
  rec->fields[static_cast<std::size_t>(f)].values[7] = v;
  s.history[k] = rec;
}

}  // namespace

TEST_CASE("frame: the localisation indicator is a field only with macro.output.bifurcation",
          "[frame]") {
  const RunSnapshot off = elastic_snapshot(false, 2);
  CHECK(run_field_index(off, "acoustic_det") < 0);
  CHECK(band_onset_index(off) == -1);

  RunSnapshot on = elastic_snapshot(true, 2);
  REQUIRE(on.field_keys.size() == off.field_keys.size() + 2);
  CHECK(on.field_keys[on.field_keys.size() - 2] == "acoustic_det");
  CHECK(on.field_keys.back() == "critical_angle_deg");
  REQUIRE(on.history.size() == 3);
  const int det = run_field_index(on, "acoustic_det");
  const int angle = run_field_index(on, "critical_angle_deg");
  for (const auto& rec : on.history) {  // linear elasticity: det A(n) never changes
    for (double v : rec->fields[static_cast<std::size_t>(det)].values)
      CHECK(v == Approx(1.0).margin(1e-6));
    for (double a : rec->fields[static_cast<std::size_t>(angle)].values) {
      CHECK(a >= 0);
      CHECK(a < 180);
    }
  }
  // The other fields are those of the run without it.
  for (std::size_t f = 0; f < off.fields.size(); ++f)
    CHECK(on.fields[f].values == off.fields[f].values);
  CHECK(band_onset_index(on) == -1);

  // The onset is the first step with a value <= 0; NaN (not computed) is none.
  set_det(on, 1, std::numeric_limits<double>::quiet_NaN());
  CHECK(band_onset_index(on) == -1);
  set_det(on, 2, -0.25);
  CHECK(band_onset_index(on) == 2);
  set_det(on, 1, 0.0);
  CHECK(band_onset_index(on) == 1);
}
