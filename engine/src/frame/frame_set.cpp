#include "femxdem/frame/frame_set.hpp"

#include <algorithm>

namespace femxdem::frame {

std::vector<Rect> frame_set_layout(const FrameSet& f, int width, int height) {
  std::vector<Rect> out;
  const int rows = std::max(1, f.plot_rows);
  const int full = static_cast<int>((f.macro ? 1 : 0) + f.ve.size());
  const int nplots = static_cast<int>(f.plots.size());
  const int n = full + (nplots + rows - 1) / rows;
  auto column = [&](int k, int y0, int y1) {
    const int x0 = width * k / n, x1 = width * (k + 1) / n;
    out.push_back({static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(x1),
                   static_cast<float>(y1)});
  };
  for (int k = 0; k < full; ++k) column(k, 0, height);
  for (int p = 0; p < nplots; ++p) {
    const int col = p / rows, row = p % rows;
    const int in_col = std::min(rows, nplots - col * rows);  // a last column may hold fewer
    column(full + col, height * row / in_col, height * (row + 1) / in_col);
  }
  return out;
}

}  // namespace femxdem::frame
