// The explorer's view of a real macro run (frame/run_view.hpp) on the tiny
// FEM×DEM scene and on the elastic one: snapshot sizes, VEs, histories and the
// frame set the headless frames draw. No GL.
#include <catch2/catch.hpp>
#include <cmath>

#include "femxdem/dem_material.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/macro_scene.hpp"
#include "femxdem/non_coaxiality.hpp"
#include "femxdem/scene_registry.hpp"

using namespace femxdem;
using namespace femxdem::frame;

namespace {

struct TinyRun {
  MacroScene scene;
  std::unique_ptr<fem::Material> material;
  fem::BiaxialRun run;
  RunRecorder rec;
  explicit TinyRun(const char* name)
      : scene(parse_macro_scene(load_scene(name))),
        material(make_macro_material(scene)),
        run(fem::biaxial_start(scene.config, *material)) {
    rec.record(run, *material);
  }
  void step() {
    fem::biaxial_advance(run, *material);
    rec.record(run, *material);
  }
  RunSnapshot snapshot() const {
    RunSnapshot s;
    rec.fill(run, s);
    s.scene = scene.name;
    return s;
  }
};

}  // namespace

TEST_CASE("frame: run snapshot of femxdem-tiny is consistent with the run", "[frame][slow]") {
  TinyRun t("femxdem-tiny");
  RunSnapshot s0 = t.snapshot();
  const std::size_t np = 32;  // 2 × 4 elements, 4 Gauss points each
  REQUIRE(s0.gauss_count() == np);
  REQUIRE(s0.elements.size() == 8);
  CHECK(s0.nodes.size() == t.run.fem.x.size());
  CHECK(s0.step == 0);
  CHECK(s0.history.size() == 1);
  REQUIRE(s0.field_keys.size() == s0.fields.size());
  CHECK(s0.field_keys == std::vector<std::string>{"eps_invariant", "void_ratio", "broken_fraction",
                                                  "s22", "s11", "s12", "beta_deg"});
  for (const auto& f : s0.fields) {
    CAPTURE(f.name);
    CHECK(f.values.size() == np);
    CHECK(f.location == FieldLocation::Gauss);
  }
  REQUIRE(s0.ve);
  REQUIRE(s0.ve->size() == np);
  for (const auto& ve : *s0.ve) CHECK(ve.discs.size() == 60);
  CHECK(s0.ve_start_step.size() == np);

  t.step();
  t.step();
  const RunSnapshot s = t.snapshot();
  CHECK(s.step == 2);
  CHECK(s.eps11 == Approx(0.1));
  REQUIRE(s.history.size() == 3);
  CHECK(s.history.back()->eps11 == Approx(0.1));
  // The earlier snapshot still holds its own (shared, immutable) VEs.
  CHECK(s0.ve != s.ve);
  // Fields are the committed state: s22 is the axial stress of each point [kPa].
  const int s22 = run_field_index(s, "s22");
  REQUIRE(s22 >= 0);
  for (std::size_t p = 0; p < np; ++p)
    CHECK(s.fields[static_cast<std::size_t>(s22)].values[p] == Approx(1e-3 * t.run.fem.sigma[p](1, 1)));
  const int bf = run_field_index(s, "broken_fraction");
  for (double v : s.fields[static_cast<std::size_t>(bf)].values) CHECK((v >= 0 && v <= 1));
  // beta: the committed stress against the last step's strain increment sym(ΔF).
  const int beta = run_field_index(s, "beta_deg");
  REQUIRE(beta >= 0);
  for (std::size_t p = 0; p < np; ++p) {
    const Mat2 dF = t.run.fem.dF_last[p];
    const Mat2 sig = 0.5 * (t.run.fem.sigma[p] + t.run.fem.sigma[p].transpose());
    CHECK(s.fields[static_cast<std::size_t>(beta)].values[p] ==
          Approx(non_coaxiality_deg(sig, 0.5 * (dF + dF.transpose()))).margin(1e-6));
  }
  // The VE in the snapshot is the material's committed VE of that point.
  const auto* dem = dynamic_cast<const DemMaterial*>(t.material.get());
  REQUIRE(dem);
  for (std::int32_t p : {0, 9, 31}) {
    REQUIRE(s.has_ve(p));
    CHECK((*s.ve)[static_cast<std::size_t>(p)].step == dem->committed(p).step);
    CHECK((*s.ve)[static_cast<std::size_t>(p)].stress == dem->committed(p).stress);
  }
  // Global plot: every history row, current step marked last.
  REQUIRE(s.global.series.size() == 2);
  CHECK(s.global.series[0].x.size() == t.run.history.size());
  CHECK(s.global.series[0].current == static_cast<int>(t.run.history.size()) - 1);

  SECTION("views of a selected point") {
    const VeFrame vf = run_ve_frame(s, 9);
    CHECK(vf.title == "VE at element 3, gp 2");
    int wrapped = 0;
    for (const auto& d : vf.discs) wrapped += d.image ? 0 : 1;
    CHECK(wrapped == 60);
    const auto pp = run_point_plots(s, 9);
    REQUIRE(pp.size() == 3);  // stress, void ratio, contacts
    for (const auto& p : pp)
      for (const auto& se : p.series) {
        CHECK(se.x.size() == 3);
        CHECK(se.current == 2);
        CHECK(se.y[0] == se.y[0]);  // not NaN
      }
    CHECK(pp[0].series[1].y[2] == Approx(t.run.fem.sigma[9](1, 1) / s.sigma3));
    const FrameSet fs = run_frame_set(s, 0, {9, 4});
    REQUIRE(fs.macro);
    CHECK(fs.macro->gauss.back().color == colors::gauss_selected);
    CHECK(fs.ve.size() == 2);
    CHECK(fs.plots.size() == 4);
    CHECK(fs.plot_rows == 2);
    const MacroInput in = run_macro_input(s, 99, 9);  // out-of-range field: the first
    CHECK(in.field.name == "strain invariant [%]");
    CHECK(in.selected_gp == 9);
    CHECK_THROWS(run_ve_frame(s, 32));
    CHECK(run_point_plots(s, -1).empty());
  }
}

TEST_CASE("frame: run snapshot of an elastic scene has no VE and fewer fields", "[frame]") {
  TinyRun t("elastic-biaxial");
  t.step();
  const RunSnapshot s = t.snapshot();
  CHECK_FALSE(s.ve);
  CHECK_FALSE(s.has_ve(0));
  CHECK(s.field_keys == std::vector<std::string>{"eps_invariant", "s22", "s11", "s12", "beta_deg"});
  const auto pp = run_point_plots(s, 0);
  CHECK(pp.size() == 1);
  const FrameSet fs = run_frame_set(s, 0, {0});
  CHECK(fs.ve.empty());
  CHECK(fs.plots.size() == 2);
}
