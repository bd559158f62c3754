// The explorer's instruments without GL: the VE read-out under the cursor
// (frame/ve_pick.hpp) and the history of a field at chosen points with the
// plots' CSV (frame/point_history.hpp), on a real femxdem-tiny run.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/frame/point_history.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/frame/ve_pick.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;
using namespace femxdem::frame;

namespace {

struct Tiny {
  MacroScene scene = parse_macro_scene(load_scene("femxdem-tiny"));
  std::unique_ptr<fem::Material> material = make_macro_material(scene);
  fem::BiaxialRun run = fem::biaxial_start(scene.config, *material);
  RunRecorder rec;
  // void_ratio of every point at every step, as gauss.csv's writer takes it
  // (fem::biaxial_gauss_records: the material's scalars), not the recorder.
  std::vector<std::vector<double>> void_ratio;
  Tiny() {
    rec.record(run, *material);
    keep();
  }
  void keep() {
    const auto names = material->scalar_names();
    std::size_t col = 0;
    while (col < names.size() && names[col] != "void_ratio") ++col;
    REQUIRE(col < names.size());
    std::vector<double> v;
    for (const fem::GaussRecord& g : fem::biaxial_gauss_records(run, *material))
      v.push_back(g.scalars[col]);
    void_ratio.push_back(v);
  }
  void step() {
    fem::biaxial_advance(run, *material);
    rec.record(run, *material);
    keep();
  }
  const DemMaterial& dem() const { return dynamic_cast<const DemMaterial&>(*material); }
};

int field_index(const RunSnapshot& s, const std::string& key) {
  for (std::size_t k = 0; k < s.field_keys.size(); ++k)
    if (s.field_keys[k] == key) return static_cast<int>(k);
  return -1;
}

// The fields of one CSV line (quoted fields with commas, "" for a quote).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
      out.back() += '"';
      ++k;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("frame: the VE read-out names the disc under the cursor and its contacts",
          "[frame][instruments]") {
  Tiny t;
  t.step();  // forces in the contacts
  const dem::VeState& s = t.dem().committed(9);
  const VeFrame f = build_ve_frame(s);
  const auto& ct = s.contacts;
  int discs_checked = 0, directions_checked = 0;
  for (const Disc& d : f.discs) {
    if (d.image) continue;
    // At the centre: that disc, its contacts counted from the state, the
    // one with the largest |fn| read out with its forces and bond.
    const VeReadout r = ve_readout(f, s, d.c);
    REQUIRE(r.hit);
    CHECK(r.disc == d.index);
    int n = 0;
    double fn_max = -1;
    std::vector<std::size_t> mine;
    for (std::size_t k = 0; k < ct.size(); ++k)
      if (ct.active[k] && (ct.i[k] == d.index || ct.j[k] == d.index)) {
        ++n;
        mine.push_back(k);
        fn_max = std::max(fn_max, std::fabs(ct.fn[k]));
      }
    CHECK(r.contacts == n);
    if (n == 0) {
      CHECK(r.contact == -1);
      continue;
    }
    REQUIRE(r.contact >= 0);
    const auto k = static_cast<std::size_t>(r.contact);
    CHECK(std::fabs(ct.fn[k]) == fn_max);
    CHECK(r.fn == ct.fn[k]);
    CHECK(r.ft == ct.ft[k]);
    CHECK((r.i == d.index || r.j == d.index));
    if (ct.bond[k] >= 0)
      CHECK(r.bond ==
            (s.bonds.strong[static_cast<std::size_t>(ct.bond[k])] ? "strong bond" : "weak bond"));
    else
      CHECK((r.bond == "no bond" || r.bond == "broken bond"));
    ++discs_checked;
    // Towards each contact (0.8 radius along its branch): that contact,
    // where no other of the disc's contacts is within 30° of it.
    for (std::size_t a : mine) {
      const auto branch = [&](std::size_t c) {
        const auto ci = static_cast<std::size_t>(ct.i[c]), cj = static_cast<std::size_t>(ct.j[c]);
        Vec2 b = s.h * (Vec2(s.discs.sx[cj] + ct.shx[c], s.discs.sy[cj] + ct.shy[c]) -
                        Vec2(s.discs.sx[ci], s.discs.sy[ci]));
        return ct.i[c] == d.index ? b.normalized() : Vec2(-b.normalized());
      };
      const Vec2 u = branch(a);
      bool alone = true;
      for (std::size_t b : mine)
        if (b != a && u.dot(branch(b)) > std::cos(30.0 * 3.14159265358979 / 180)) alone = false;
      if (!alone) continue;
      const V2 p{static_cast<float>(d.c.x + 0.8 * d.r * u.x()),
                 static_cast<float>(d.c.y + 0.8 * d.r * u.y())};
      const VeReadout q = ve_readout(f, s, p);
      if (q.disc != d.index) continue;  // an overlapping neighbour drawn nearer
      CHECK(q.contact == static_cast<std::int32_t>(a));
      ++directions_checked;
    }
  }
  CHECK(discs_checked >= 20);
  CHECK(directions_checked >= 20);
  // Off every disc (beyond the cell): nothing.
  CHECK_FALSE(ve_readout(f, s, V2{1e3f, 1e3f}).hit);
  CHECK(ve_readout_text(ve_readout(f, s, V2{1e3f, 1e3f})).empty());
}

TEST_CASE("frame: the history of a field at two points, and the plots as CSV",
          "[frame][instruments]") {
  Tiny t;
  for (int k = 0; k < 3; ++k) t.step();
  RunSnapshot s;
  t.rec.fill(t.run, s);
  const int field = field_index(s, "void_ratio");
  REQUIRE(field >= 0);
  const PlotFrame p = run_field_history_plot(s, field, 9, 20);
  REQUIRE(p.series.size() == 2);
  CHECK(p.title == s.fields[static_cast<std::size_t>(field)].name);
  CHECK(p.series[0].label == "element 3, gp 2");
  CHECK(p.series[1].label == "element 6, gp 1");
  CHECK(p.series[0].dash_px == 0);
  CHECK(p.series[1].dash_px > 0);  // the compared point dashed, as on the other plots
  for (const PlotSeries& se : p.series) {
    REQUIRE(se.y.size() == t.void_ratio.size());
    CHECK(se.current == 3);  // the step shown (the last)
  }
  for (std::size_t k = 0; k < t.void_ratio.size(); ++k) {
    INFO("step " << k);
    CHECK(p.series[0].y[k] == Approx(t.void_ratio[k][9]).epsilon(1e-12));
    CHECK(p.series[1].y[k] == Approx(t.void_ratio[k][20]).epsilon(1e-12));
  }
  // x is ε11 in % of each recorded step, as the macro history has it.
  CHECK(p.series[0].x.front() == 0);
  CHECK(p.series[0].x.back() == Approx(100 * t.run.history.back().eps11).epsilon(1e-12));
  // The step shown moves the marker, not the data.
  RunSnapshot at1 = snapshot_at_step(s, 1);
  CHECK(run_field_history_plot(at1, field, 9).series.at(0).current == 1);
  // A node field (the out-of-balance force), a field or point out of range: no series.
  const int oob = field_index(s, "out_of_balance");
  REQUIRE(oob >= 0);
  CHECK(run_field_history_plot(s, oob, 9).series.empty());
  CHECK(run_field_history_plot(s, 99, 9).series.empty());
  CHECK(run_field_history_plot(s, field, 999).series.empty());
  CHECK(run_field_history_plot(s, field, 9, 9).series.size() == 1);  // compared with itself

  // The CSV gives every plotted value back, bit for bit, labels with commas quoted.
  const std::string text = plots_csv({p, run_global_plot(s)});
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  CHECK(line == "plot,series,index,x,y");
  std::size_t rows = 0, matched = 0;
  while (std::getline(lines, line)) {
    const std::vector<std::string> v = csv_fields(line);
    REQUIRE(v.size() == 5);
    ++rows;
    if (v[0] != p.title) continue;
    const PlotSeries& se = v[1] == p.series[0].label ? p.series[0] : p.series[1];
    REQUIRE((v[1] == p.series[0].label || v[1] == p.series[1].label));
    const std::size_t k = std::stoul(v[2]);
    CHECK(std::strtod(v[3].c_str(), nullptr) == se.x[k]);
    CHECK(std::strtod(v[4].c_str(), nullptr) == se.y[k]);
    ++matched;
  }
  CHECK(matched == 2 * t.void_ratio.size());
  std::size_t expected = matched;
  for (const PlotSeries& se : run_global_plot(s).series) expected += se.x.size();
  CHECK(rows == expected);
}
