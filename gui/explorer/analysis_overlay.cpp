#include "analysis_overlay.hpp"

#include "femxdem/frame/analysis_views.hpp"

namespace femxdem::explorer {

analysis::Band AnalysisOverlay::band(const frame::RunSnapshot& s) const {
  const int f = frame::run_field_index(s, "eps_invariant");
  if (f < 0 || s.gauss_points.empty()) return {};
  return analysis::detect_band_on_mesh(s.nodes, s.elements, s.gauss_points,
                                       s.fields[static_cast<std::size_t>(f)].values, band_k);
}

void AnalysisOverlay::decorate(const frame::RunSnapshot& s, frame::MacroInput& in) const {
  if (!show_band || s.nodes.empty()) return;
  for (auto& l : frame::band_outline(s.nodes, s.elements, band(s).elements, {255, 40, 40, 255}, 3))
    in.overlay.push_back(std::move(l));
}

std::optional<frame::PlotFrame> AnalysisOverlay::polar(const frame::RunSnapshot& s,
                                                       std::int32_t gp) const {
  if (!show_polar || !s.has_ve(gp)) return std::nullopt;
  std::vector<frame::PlotSeries> roses;
  if (s.normals_initial && static_cast<std::size_t>(gp) < s.normals_initial->size())
    roses.push_back(frame::rose_series((*s.normals_initial)[static_cast<std::size_t>(gp)],
                                       "initial", {150, 150, 150, 255}));
  roses.push_back(
      frame::rose_series(frame::contact_rose(s.ve_of(gp)), "now", frame::colors::strong_bond));
  return frame::polar_plot("contact normals at " + frame::gauss_point_label(gp), std::move(roses));
}

}  // namespace femxdem::explorer
