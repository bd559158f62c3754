#include "femxdem/frame/frame_set.hpp"

namespace femxdem::frame {

std::vector<Rect> frame_set_layout(const FrameSet& f, int width, int height) {
  std::vector<Rect> out;
  const int n = static_cast<int>(f.views());
  for (int k = 0; k < n; ++k) {
    // Integer pixel edges so each view is an exact sub-image.
    const int x0 = width * k / n, x1 = width * (k + 1) / n;
    out.push_back({static_cast<float>(x0), 0, static_cast<float>(x1), static_cast<float>(height)});
  }
  return out;
}

}  // namespace femxdem::frame
