// History plots of a field at chosen points, and plots as CSV
// (frame/point_history.hpp).
#include "femxdem/frame/point_history.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace femxdem::frame {
namespace {

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

PlotFrame run_field_history_plot(const RunSnapshot& s, int field, std::int32_t gp,
                                 std::int32_t other) {
  const bool in_range = field >= 0 && static_cast<std::size_t>(field) < s.fields.size() &&
                        gp >= 0 && static_cast<std::size_t>(gp) < s.gauss_count();
  const std::string name = in_range ? s.fields[static_cast<std::size_t>(field)].name : "";
  std::vector<PlotSeries> series;
  if (in_range && s.fields[static_cast<std::size_t>(field)].location == FieldLocation::Gauss &&
      !s.history.empty()) {
    const int cur = s.shown_index();
    const auto one = [&](std::int32_t p, Rgba color, float dash) {
      PlotSeries se;
      se.label = gauss_point_label(p);
      se.color = color;
      se.current = cur;
      se.dash_px = dash;
      for (const auto& r : s.history) {
        se.x.push_back(r->eps11);
        const bool has = static_cast<std::size_t>(field) < r->fields.size() &&
                         static_cast<std::size_t>(p) < r->fields[field].values.size();
        se.y.push_back(has ? r->fields[field].values[static_cast<std::size_t>(p)]
                           : std::numeric_limits<double>::quiet_NaN());
      }
      return se;
    };
    series.push_back(one(gp, {200, 40, 120, 255}, 0));
    if (other >= 0 && other != gp && static_cast<std::size_t>(other) < s.gauss_count())
      series.push_back(one(other, {0, 150, 170, 255}, 6));
  }
  // The field's name as the title (the y label would repeat it), kept short
  // enough for a plot cell beside six others.
  return make_plot(name, "e11 [%]", "", std::move(series));
}

std::string plots_csv(const std::vector<PlotFrame>& plots) {
  std::string out = "plot,series,index,x,y\n";
  for (const PlotFrame& p : plots)
    for (const PlotSeries& se : p.series)
      for (std::size_t k = 0; k < se.x.size() && k < se.y.size(); ++k)
        out += csv_text(p.title) + "," + csv_text(se.label) + "," + std::to_string(k) + "," +
               number(se.x[k]) + "," + number(se.y[k]) + "\n";
  return out;
}

}  // namespace femxdem::frame
