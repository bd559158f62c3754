// VE-view frame data: disc images, force chains by bond status, broken bonds,
// fragments and the deformed cell.
#include <catch2/catch.hpp>

#include "femxdem/error.hpp"
#include "femxdem/frame/ve.hpp"
#include "femxdem/frame/ve_legend.hpp"
#include "frame_test_helpers.hpp"

using namespace femxdem;
using namespace femxdem::frame;
using frame_test::add_bond;
using frame_test::add_contact;
using frame_test::add_disc;

namespace {
// 10 × 10 cell; discs 0–3 near the middle, disc 4 straddling the right edge
// and touching disc 5 across it.
dem::VeState small_state() {
  dem::VeState s;
  s.h << 10, 0, 0, 10;
  add_disc(s, 0.30, 0.50, 1.0, 0);   // 0 ┐ meso-grain 0
  add_disc(s, 0.50, 0.50, 1.0, 0);   // 1 ┘
  add_disc(s, 0.70, 0.50, 1.0, -1);  // 2 single
  add_disc(s, 0.50, 0.30, 1.0, 1);   // 3 meso-grain 1 of one disc
  add_disc(s, 0.95, 0.20, 1.0, -1);  // 4 crosses x = 10
  add_disc(s, 1.12, 0.20, 1.0, -1);  // 5 stored outside [0,1): wraps to 0.12
  const int strong = add_bond(s, 0, 1, true, false);
  const int weak = add_bond(s, 1, 2, false, false);
  add_bond(s, 1, 3, false, true);  // broken
  add_contact(s, 0, 1, 0, 0, strong, true, 4.0);
  add_contact(s, 1, 2, 0, 0, weak, true, -2.0);  // tension in a bond
  add_contact(s, 1, 3, 0, 0, -1, true, 1.0);     // the broken pair, now frictional
  add_contact(s, 2, 3, 0, 0, -1, false, 0.0);    // candidate, not touching
  add_contact(s, 4, 5, 0, 0, -1, true, 2.0);     // raw s5 − s4 = 0.17: touches across x = 10
  return s;
}
}  // namespace

TEST_CASE("contacts are coloured by status and sized by |fn|", "[frame]") {
  const dem::VeState s = small_state();
  const VeFrame f = build_ve_frame(s);
  CHECK(f.fn_max == 4.0);
  CHECK(f.counts.strong == 1);
  CHECK(f.counts.weak == 1);
  CHECK(f.counts.cohesionless == 2);
  CHECK(f.counts.active == 4);
  REQUIRE(f.contacts.size() >= 4);
  CHECK(f.contacts[0].color == colors::strong_bond);
  CHECK(f.contacts[1].color == colors::weak_bond);
  CHECK(f.contacts[2].color == colors::cohesionless);
  // Width ∝ |fn|: max width = 0.4 · mean radius (1.0) at fn = 4.
  CHECK(f.contacts[0].width == Approx(0.4));
  CHECK(f.contacts[1].width == Approx(0.2));  // |−2| / 4
  CHECK(f.contacts[2].width == Approx(0.1));
  // Segment between centres: discs 0 → 1 at x = 3 → 5, y = 5.
  CHECK(f.contacts[0].a.x == Approx(3));
  CHECK(f.contacts[0].b.x == Approx(5));
  CHECK(f.contacts[0].a.y == Approx(5));
}

TEST_CASE("a contact across the periodic edge is drawn at both ends", "[frame]") {
  const VeFrame f = build_ve_frame(small_state());
  // Disc 4 wraps to x = 9.5, disc 5 (stored at s = 1.12) to x = 1.2; the
  // branch from the raw coordinates is +1.7: one piece leaves the cell on the
  // right, the other enters it on the left.
  std::vector<Segment> cross;
  for (const auto& c : f.contacts)
    if (std::abs(c.a.y - 2.0f) < 1e-4f) cross.push_back(c);
  REQUIRE(cross.size() == 2);
  CHECK(cross[0].a.x == Approx(9.5));
  CHECK(cross[0].b.x == Approx(11.2));
  CHECK(cross[1].a.x == Approx(-0.5));
  CHECK(cross[1].b.x == Approx(1.2));
  CHECK(cross[0].width == Approx(0.2));
}

TEST_CASE("a short contact through the edge gets a second piece at the image", "[frame]") {
  dem::VeState s;
  s.h << 10, 0, 0, 10;
  add_disc(s, 0.95, 0.5, 1.0);
  add_disc(s, 0.12, 0.5, 1.0);
  add_contact(s, 0, 1, 1, 0, -1, true, 1.0);  // j's image at 1.12: branch (1.7, 0)
  const VeFrame f = build_ve_frame(s);
  REQUIRE(f.contacts.size() == 2);
  CHECK(f.contacts[0].a.x == Approx(9.5));
  CHECK(f.contacts[0].b.x == Approx(11.2));
  CHECK(f.contacts[1].a.x == Approx(-0.5));
  CHECK(f.contacts[1].b.x == Approx(1.2));
  // Disc 0 (x = 9.5, r = 1) straddles x = 10 and gets one image at x = −0.5;
  // disc 1 (x = 1.2) lies inside.
  REQUIRE(f.discs.size() == 3);
  int images = 0;
  for (const auto& d : f.discs)
    if (d.image) {
      ++images;
      CHECK(d.index == 0);
      CHECK(d.c.x == Approx(-0.5));
    }
  CHECK(images == 1);
}

TEST_CASE("broken bonds are marked at the midpoint", "[frame]") {
  const VeFrame f = build_ve_frame(small_state());
  REQUIRE(f.broken.size() == 1);
  CHECK(f.counts.broken == 1);
  CHECK(f.broken[0].shape == MarkerShape::Cross);
  CHECK(f.broken[0].color == colors::broken_mark);
  CHECK(f.broken[0].pos.x == Approx(5));
  CHECK(f.broken[0].pos.y == Approx(4));
  VeFrameOptions later;
  later.broken_since_step = 11;  // the bond broke at step 10
  CHECK(build_ve_frame(small_state(), later).broken.empty());
}

TEST_CASE("fragments get palette colours, released grains white", "[frame]") {
  const dem::VeState s = small_state();
  VeFrame f = build_ve_frame(s);
  auto fill_of = [&](int disc) {
    for (const auto& d : f.discs)
      if (d.index == disc && !d.image) return d.fill;
    FAIL("disc not found");
    return Rgba{};
  };
  CHECK(fill_of(0) == fragment_color(0));
  CHECK(fill_of(1) == fragment_color(0));
  CHECK(fill_of(2) == colors::single_disc);
  CHECK(fill_of(3) == colors::released_grain);  // a meso-grain of one disc
  CHECK(f.counts.fragments == 2);
  CHECK(f.counts.released == 1);
  // Caller-supplied fragments: grain 0 split in two released discs.
  VeFrameOptions opt;
  opt.fragment = {5, 6, -1, 7, -1, -1};
  f = build_ve_frame(s, opt);
  CHECK(fill_of(0) == colors::released_grain);
  CHECK(f.counts.released == 3);
  // The palette is stable and never white.
  CHECK(fragment_color(3) == fragment_color(3 + 12));
  for (const auto& c : fragment_palette()) CHECK_FALSE(c == colors::released_grain);
}

TEST_CASE("the deformed cell outline follows h", "[frame]") {
  dem::VeState s = small_state();
  s.h << 10, 2, 0, 9;  // sheared
  const VeFrame f = build_ve_frame(s);
  REQUIRE(f.cell.points.size() == 4);
  CHECK(f.cell.closed);
  CHECK(f.cell.points[1].x == Approx(10));
  CHECK(f.cell.points[2].x == Approx(12));
  CHECK(f.cell.points[2].y == Approx(9));
  CHECK(f.cell.points[3].x == Approx(2));
  CHECK(f.bounds.xmax >= 12);
}

TEST_CASE("VE frame rejects inconsistent arrays", "[frame]") {
  dem::VeState s = small_state();
  s.contacts.fn.pop_back();
  CHECK_THROWS_AS(build_ve_frame(s), InputError);
  VeFrameOptions opt;
  opt.fragment = {1, 2};
  CHECK_THROWS_WITH(build_ve_frame(small_state(), opt), Catch::Contains("fragment"));
}

TEST_CASE("a VE given a scale is drawn at it, centred where the fitted one is", "[frame]") {
  VeFrame f = build_ve_frame(small_state());
  const VeLayout fit = ve_layout(f, 300, 200);
  f.pixels_per_unit = 0.5 * fit.xf.sx;
  const VeLayout half = ve_layout(f, 300, 200);
  CHECK(half.xf.sx == Approx(0.5 * fit.xf.sx));
  CHECK(half.xf.sy == Approx(-0.5 * fit.xf.sx));
  // The bounds' centre lands on the same pixel at both scales.
  const double cx = 0.5 * (f.bounds.xmin + f.bounds.xmax),
               cy = 0.5 * (f.bounds.ymin + f.bounds.ymax);
  CHECK(half.xf.to_pixel(cx, cy).x == Approx(fit.xf.to_pixel(cx, cy).x));
  CHECK(half.xf.to_pixel(cx, cy).y == Approx(fit.xf.to_pixel(cx, cy).y));
}

TEST_CASE("the VE legend explains every colour the VE view draws", "[frame]") {
  const VeFrame f = build_ve_frame(small_state());
  const auto legend = ve_legend(f);
  const auto has = [&](VeLegendSwatch sw, Rgba c) {
    for (const auto& e : legend)
      if (e.swatch == sw && (sw == VeLegendSwatch::Palette || e.color == c)) return true;
    return false;
  };
  for (const auto& c : f.contacts) CHECK(has(VeLegendSwatch::Line, c.color));
  for (const auto& m : f.broken) CHECK(has(VeLegendSwatch::Cross, m.color));
  for (const auto& d : f.discs) {
    const bool palette = !(d.fill == colors::single_disc) && !(d.fill == colors::released_grain);
    CHECK(has(palette ? VeLegendSwatch::Palette : VeLegendSwatch::Disc, d.fill));
  }
  // The contact counts of the small state: one strong, one weak, two without
  // a bond (the broken pair and the pair across the edge), one broken bond.
  std::vector<std::string> labels;
  for (const auto& e : legend) labels.push_back(e.label);
  CHECK(labels[0] == "strong bond 1");
  CHECK(labels[1] == "weak bond 1");
  CHECK(labels[2] == "no bond 2");
  CHECK(labels[3] == "broken bond 1");
  // No entry for a colour not drawn: a state without fragments lists no palette.
  dem::VeState plain;
  plain.h << 10, 0, 0, 10;
  add_disc(plain, 0.5, 0.5, 1.0, -1);
  for (const auto& e : ve_legend(build_ve_frame(plain))) CHECK(e.swatch != VeLegendSwatch::Palette);
}
