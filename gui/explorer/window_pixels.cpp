#include "window_pixels.hpp"

#include <cstring>
#include <vector>

#include "femxdem/render/gl.hpp"

namespace femxdem::explorer {

render::Image read_window(int w, int h) {
  render::Image img(w, h);
  std::vector<std::uint8_t> raw(img.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  // GL's rows are bottom-up; the alpha the widgets leave is not the picture's.
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::memcpy(&img.rgba[row * static_cast<std::size_t>(h - 1 - y)],
                &raw[row * static_cast<std::size_t>(y)], row);
  for (std::size_t k = 3; k < img.rgba.size(); k += 4) img.rgba[k] = 255;
  return img;
}

}  // namespace femxdem::explorer
