#include "femxdem/render/text_check.hpp"

#include <algorithm>

namespace femxdem::render {

namespace {

// Half a pixel of slack: boxes are rounded to whole pixels, and two labels
// that touch (a tick label right-aligned where the y label starts) are not
// drawn over each other.
constexpr float kSlack = 0.5f;

}  // namespace

TextCheck check_text(const std::vector<TextBox>& boxes, int width, int height) {
  TextCheck c;
  const auto W = static_cast<float>(width), H = static_cast<float>(height);
  auto note = [&c](const std::string& s) {
    if (c.first.empty()) c.first = s;
  };
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const TextBox& a = boxes[i];
    ++c.strings;
    if (a.cut) ++c.cut, note("cut '" + a.s + "'");
    if (a.x0 < -kSlack || a.y0 < -kSlack || a.x1 > W + kSlack || a.y1 > H + kSlack)
      ++c.outside, note("outside '" + a.s + "'");
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const TextBox& b = boxes[j];
      const float dx = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
      const float dy = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
      if (dx > kSlack && dy > kSlack) ++c.overlapping, note("overlap '" + a.s + "' '" + b.s + "'");
    }
  }
  return c;
}

}  // namespace femxdem::render
