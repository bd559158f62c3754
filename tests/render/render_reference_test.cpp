// Reference images of small fixed frames without text, compared with a
// per-channel tolerance and a bound on the fraction of differing pixels.
// Regenerate with FEMXDEM_UPDATE_REFS=1 after an intended change (and look
// at them).
#include "femxdem/demo/demo_data.hpp"
#include "femxdem/offscreen/offscreen.hpp"
#include "render_test_util.hpp"

using namespace femxdem;

namespace {
render::Style no_text() {
  render::Style s;
  s.text = false;
  return s;
}
const frame::FrameSet& frames() {
  static const frame::FrameSet f = demo::demo_frame_set(0.6);
  return f;
}
}  // namespace

TEST_CASE("macro view matches its reference", "[gl]") {
  CHECK(render_test::matches_reference(offscreen::render_view(*frames().macro, 180, 280, no_text()),
                                       "macro_notext.png"));
}

TEST_CASE("VE view matches its reference", "[gl]") {
  CHECK(render_test::matches_reference(offscreen::render_view(frames().ve[0], 240, 220, no_text()),
                                       "ve_notext.png"));
}

TEST_CASE("plot view matches its reference", "[gl]") {
  CHECK(render_test::matches_reference(offscreen::render_view(frames().plots[0], 240, 160, no_text()),
                                       "plot_notext.png"));
}

TEST_CASE("the comparison catches a changed colour", "[gl]") {
  // Strong bonds drawn green instead of red: a small but real change.
  frame::VeFrame ve = frames().ve[0];
  int changed = 0;
  for (auto& c : ve.contacts)
    if (c.color == frame::colors::strong_bond) {
      c.color = frame::colors::cohesionless;
      ++changed;
    }
  REQUIRE(changed > 0);
  const auto good = offscreen::render_view(frames().ve[0], 240, 220, no_text());
  const auto bad = offscreen::render_view(ve, 240, 220, no_text());
  const auto d = render::compare_images(good, bad, 8);
  CAPTURE(d.differing, d.total);
  CHECK(d.fraction() > 0.005);  // fails the reference bound
  // And a single pixel changed by more than the tolerance is counted.
  auto one = good;
  auto c = one.at(100, 100);
  c.r = static_cast<std::uint8_t>(c.r > 127 ? c.r - 20 : c.r + 20);
  one.set(100, 100, c);
  CHECK(render::compare_images(good, one, 8).differing == 1);
  CHECK(render::compare_images(good, one, 30).differing == 0);
}

TEST_CASE("a whole frame set is its views side by side", "[gl]") {
  const auto& f = frames();
  const auto all = offscreen::render_frame(f, 600, 220, no_text());
  const auto ve = offscreen::render_view(f.ve[0], 200, 220, no_text());
  render::Image middle(200, 220);
  for (int y = 0; y < 220; ++y)
    for (int x = 0; x < 200; ++x) middle.set(x, y, all.at(200 + x, y));
  CHECK(render::compare_images(ve, middle, 0).differing == 0);
  std::string err;
  CHECK_FALSE(offscreen::render_frame_png(frame::FrameSet{}, 10, 10, "/tmp/x.png", &err));
  CHECK_THAT(err, Catch::Contains("no views"));
}
