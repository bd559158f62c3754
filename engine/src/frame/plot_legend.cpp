// Legend placement of a plot (see plot_legend.hpp).
#include "femxdem/frame/plot_legend.hpp"

#include <algorithm>
#include <cmath>

namespace femxdem::frame {

namespace {

constexpr float kPad = 4;      // inside the box, around the entries
constexpr float kMargin = 2;   // between the box and the axes frame
constexpr float kSwatch = 34;  // swatch (8 … 26) and gap before the label

// Curve samples inside `b`: every data point and every ~3 px along drawn
// lines, since a curve of three points crosses a corner between them.
std::size_t samples_inside(const PlotFrame& f, const ViewTransform& xf, const Rect& b) {
  std::size_t hidden = 0;
  const auto inside = [&](V2 q) {
    return q.x >= b.x0 && q.x <= b.x1 && q.y >= b.y0 && q.y <= b.y1;
  };
  for (const auto& se : f.series) {
    const std::size_t n = std::min(se.x.size(), se.y.size());
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(se.x[k]) || !std::isfinite(se.y[k])) continue;
      const V2 q = xf.to_pixel(se.x[k], se.y[k]);
      hidden += inside(q);
      if (!se.line || k + 1 >= n || !std::isfinite(se.x[k + 1]) || !std::isfinite(se.y[k + 1]))
        continue;
      const V2 r = xf.to_pixel(se.x[k + 1], se.y[k + 1]);
      const int steps = std::min(400, static_cast<int>(std::hypot(r.x - q.x, r.y - q.y) / 3));
      for (int i = 1; i < steps; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(steps);
        hidden += inside({q.x + u * (r.x - q.x), q.y + u * (r.y - q.y)});
      }
    }
  }
  return hidden;
}

}  // namespace

LegendLayout legend_layout(const PlotFrame& f, const PlotLayout& l,
                           const std::vector<float>& label_width, float row_height) {
  LegendLayout out;
  std::vector<std::size_t> labelled;
  float entry_w = 0;
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    if (f.series[i].label.empty()) continue;
    labelled.push_back(i);
    entry_w = std::max(entry_w, kSwatch + (i < label_width.size() ? label_width[i] : 0.0f));
  }
  if (labelled.empty() || row_height <= 0) return out;
  const Rect a = l.axes;
  const auto n = static_cast<int>(labelled.size());
  // As many rows as fit in the axes (at least one), then columns.
  const float room_h = a.height() - 2 * kMargin - 2 * kPad;
  const int max_rows = std::max(1, static_cast<int>(std::floor(room_h / row_height)));
  out.rows = std::min(n, max_rows);
  out.columns = (n + out.rows - 1) / out.rows;
  out.rows = (n + out.columns - 1) / out.columns;  // balance the columns
  const float room_w = a.width() - 2 * kMargin - 2 * kPad;
  const float col_w = std::max(1.0f, std::min(entry_w, room_w / static_cast<float>(out.columns)));
  const float bw = static_cast<float>(out.columns) * col_w + 2 * kPad;
  const float bh = std::min(static_cast<float>(out.rows) * row_height + 2 * kPad,
                            std::max(1.0f, a.height() - 2 * kMargin));
  const float left = a.x0 + kMargin, right = a.x1 - kMargin - bw;
  const float top = a.y0 + kMargin, bottom = a.y1 - kMargin - bh;
  const Rect corners[4] = {{left, top, left + bw, top + bh},
                           {right, top, right + bw, top + bh},
                           {left, bottom, left + bw, bottom + bh},
                           {right, bottom, right + bw, bottom + bh}};
  out.hidden = SIZE_MAX;
  for (int c = 0; c < 4; ++c) {  // ties keep the earlier corner (top left first)
    const std::size_t h = samples_inside(f, l.xf, corners[c]);
    if (h < out.hidden) out.hidden = h, out.corner = c;
  }
  out.box = corners[out.corner];
  for (int k = 0; k < n; ++k) {
    const int col = k / out.rows, row = k % out.rows;
    out.entries.push_back({labelled[static_cast<std::size_t>(k)],
                           out.box.x0 + kPad + static_cast<float>(col) * col_w,
                           out.box.y0 + kPad + static_cast<float>(row) * row_height, col_w});
  }
  return out;
}

}  // namespace femxdem::frame
