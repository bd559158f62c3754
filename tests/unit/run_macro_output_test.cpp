// The analysis outputs of a macro run: "macro.output" settings (key and range
// errors), snapshots read back with their contacts, and the histogram of
// fabric.csv on a lattice with known normals.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/measures.hpp"
#include "femxdem/dem/packing_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/macro_output.hpp"
#include "femxdem/scene/reader.hpp"

using namespace femxdem;
using namespace dem_test;
using Catch::Matchers::Contains;

namespace {
MacroOutputSettings read(const std::string& text, int elements = 8) {
  SceneReader r(nlohmann::json::parse(text), "scene.json", "macro.output");
  MacroOutputSettings s = read_macro_output(r, elements);
  r.finish();
  return s;
}
}  // namespace

TEST_CASE("macro.output settings: shapes, ranges and defaults", "[analysis][output]") {
  MacroOutputSettings d = read("{}");
  CHECK(d.fabric);
  CHECK(!d.snapshots());
  MacroOutputSettings s =
      read(R"({"ve_snapshots": {"gauss": ["8:4", "1:1", "1:1"], "eps11": [0.06, 0.003]}})");
  CHECK(s.points == MacroOutputSettings::Points::List);
  CHECK(s.gauss == std::vector<int>{0, 31});
  CHECK(s.eps11 == std::vector<double>{0.003, 0.06});
  CHECK(read(R"({"fabric": false, "ve_snapshots": {"gauss": "band", "eps11": [0]}})").points ==
        MacroOutputSettings::Points::Band);
  CHECK(read(R"({"ve_snapshots": {"gauss": "all", "eps11": [0.01]}})").points ==
        MacroOutputSettings::Points::All);

  CHECK_THROWS_WITH(read(R"({"ve_snapshots": {"gauss": ["9:1"], "eps11": [0.01]}})"),
                    Contains("macro.output.ve_snapshots.gauss") && Contains("element 1 … 8"));
  CHECK_THROWS_WITH(read(R"({"ve_snapshots": {"gauss": ["1:0"], "eps11": [0.01]}})"),
                    Contains("gp 1 … 4"));
  CHECK_THROWS_WITH(read(R"({"ve_snapshots": {"gauss": "middle", "eps11": [0.01]}})"),
                    Contains("\"band\", \"all\""));
  CHECK_THROWS_WITH(read(R"({"ve_snapshots": {"gauss": "band", "eps11": [0.7]}})"),
                    Contains("macro.output.ve_snapshots.eps11") && Contains("[0, 0.5]"));
  CHECK_THROWS_WITH(read(R"({"ve_snapshots": {"gauss": "band"}})"),
                    Contains("eps11") && Contains("needed"));
  CHECK_THROWS_WITH(read(R"({"ve_snapshot": {}})"), Contains("ve_snapshot"));
  CHECK_THROWS_AS(read(R"({"ve_snapshots": {"gauss": "band", "eps11": [0.01], "k": 2}})"),
                  InputError);
}

TEST_CASE("a snapshot reads back with its force-carrying contacts", "[analysis][output]") {
  const double r = 0.5e-3;
  dem::VeState st = hex_lattice(6, 6, 2 * r * (1 - 1e-3), r, rotation(5 * pi / 180));
  st.discs.cluster[0] = st.discs.cluster[1] = 0;
  const dem::VeModel model = dem::make_ve_model(dem::DemSettings{}, st.discs);
  rebuild(model, st);
  dem::compute_forces(model, st, false);
  const auto path = std::filesystem::temp_directory_path() /
                    ("femxdem_snap_" + std::to_string(::getpid()) + ".txt");
  dem::save_snapshot(st, path.string());
  const dem::VeState back = dem::load_snapshot(path.string());
  std::filesystem::remove(path);
  CHECK(back.contacts.size() == static_cast<std::size_t>(active_contacts(st)));
  CHECK(dem::count_contacts(back).contacts == dem::count_contacts(st).contacts);
  // Branch vectors rebuilt from positions give the same normal histogram.
  CHECK(dem::contact_normal_histogram(back) == dem::contact_normal_histogram(st));
  // The lattice's normals are at 5° + k·60° (and opposite): 6 bins hold all.
  const auto h = dem::contact_normal_histogram(back);
  int filled = 0;
  for (int b : h) filled += b > 0;
  CHECK(filled == 6);
  CHECK(back.discs.cluster[1] == 0);
}
