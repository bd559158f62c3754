// The legibility check of a view's text (femxdem/render/text_check.hpp) on
// boxes laid out by hand: what it counts as cut, outside and overlapping,
// and that boxes which only touch (a y tick label right-aligned where the y
// label starts) are clear.
#include <catch2/catch.hpp>

#include "femxdem/render/text_check.hpp"

using femxdem::render::check_text;
using femxdem::render::TextBox;

TEST_CASE("text check: boxes inside and apart are clear", "[text]") {
  const std::vector<TextBox> boxes{{2, 3, 60, 16, "title", false},
                                   {20, 20, 56, 33, "0.5", false},
                                   {56, 20, 120, 33, "stress", false}};  // touches "0.5"
  const auto c = check_text(boxes, 200, 100);
  CHECK(c.strings == 3);
  CHECK(c.clear());
  CHECK(c.first.empty());
}

TEST_CASE("text check: a cut, an outside and an overlapping string are counted", "[text]") {
  const std::vector<TextBox> boxes{{2, 3, 60, 16, "Newton iteratio..", true},
                                   {180, 50, 202, 63, "0.15", false},  // 2 px past the right edge
                                   {10, 40, 50, 53, "1.0", false},
                                   {10, 46, 50, 59, "1e-4", false}};  // 7 px under "1.0"
  const auto c = check_text(boxes, 200, 100);
  CHECK(c.cut == 1);
  CHECK(c.outside == 1);
  CHECK(c.overlapping == 1);
  CHECK_FALSE(c.clear());
  CHECK(c.first == "cut 'Newton iteratio..'");
  // Half a pixel either way is rounding, not a problem.
  const auto d =
      check_text({{-0.4f, 0, 10, 13.4f, "a", false}, {9.6f, 0, 20, 13, "b", false}}, 20, 13);
  CHECK(d.clear());
}
