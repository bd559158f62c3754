// Log axes for the plots (the Pareto plot of `femxdem-tradeoff`): the
// renderer draws linear axes only, so the data are mapped to log10 here and
// the decade ticks carry the data values as labels.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "femxdem/frame/plot.hpp"

namespace femxdem::frame {
namespace {

std::string decade_label(int k) {
  char buf[32];
  if (k >= -3 && k <= 4) {
    std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, k));
  } else {
    std::snprintf(buf, sizeof buf, "1e%d", k);
  }
  return buf;
}

// Axis range of log10 data, widened to whole decades, with a tick per decade
// (every second or more when there are many).
void log_axis(const std::vector<PlotSeries>& series, bool use_x, double& lo, double& hi,
              std::vector<Tick>& ticks) {
  double a = std::numeric_limits<double>::infinity(), b = -a;
  for (const auto& s : series)
    for (double v : use_x ? s.x : s.y)
      if (std::isfinite(v)) a = std::min(a, v), b = std::max(b, v);
  if (!(b >= a)) a = 0, b = 1;
  int k0 = static_cast<int>(std::floor(a + 1e-9)), k1 = static_cast<int>(std::ceil(b - 1e-9));
  if (k1 <= k0) k1 = k0 + 1;
  lo = k0;
  hi = k1;
  const int every = std::max(1, (k1 - k0 + 7) / 8);
  ticks.clear();
  for (int k = k0; k <= k1; k += every) ticks.push_back({static_cast<double>(k), decade_label(k)});
}

void to_log(std::vector<double>& v) {
  for (double& x : v)
    x = x > 0 && std::isfinite(x) ? std::log10(x) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

PlotFrame make_log_plot(std::string title, std::string xlabel, std::string ylabel,
                        std::vector<PlotSeries> series, bool log_x, bool log_y) {
  for (auto& s : series) {
    if (log_x) to_log(s.x);
    if (log_y) to_log(s.y);
  }
  PlotFrame p =
      make_plot(std::move(title), std::move(xlabel), std::move(ylabel), std::move(series));
  if (log_x) log_axis(p.series, true, p.xmin, p.xmax, p.xticks);
  if (log_y) log_axis(p.series, false, p.ymin, p.ymax, p.yticks);
  p.log_x = log_x;
  p.log_y = log_y;
  return p;
}

}  // namespace femxdem::frame
