#pragma once
// The figures and numbers of `femxdem report` (the paper's Figs. 5-17 and the
// table of report.md, docs/analysis.md) from finished macro runs, as frame
// data (no GL): `femxdem report` draws them with the shared renderer and
// writes report.md; any front end that reads run folders (the explorer) can
// build and draw the same figures.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "femxdem/analysis/band_width.hpp"
#include "femxdem/analysis/run_data.hpp"
#include "femxdem/analysis/series.hpp"
#include "femxdem/frame/macro.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/frame/ve.hpp"

namespace femxdem::report {

using Panel = std::variant<frame::MacroFrame, frame::VeFrame, frame::PlotFrame>;

// One PNG: panels on a grid, row by row, each panel_w × panel_h pixels.
struct Figure {
  std::string file;     // e.g. "fig05_response.png"
  std::string caption;  // one line for report.md
  int cols = 1, panel_w = 500, panel_h = 420;
  std::vector<Panel> panels;
  std::string skipped;  // non-empty: not drawn, and why
  std::string note;     // a line under the figure in report.md (e.g. which VEs it shows)
};

// Half-width of the strain window of the smoothed peak: two nominal load
// steps of the paper scenes (5e-4) either side.
inline constexpr double kSmoothedPeakHalfWidth = 0.001;

// The report's line colours, one per run or group (cycling).
frame::Rgba report_palette(std::size_t k);

// A number for report.md: printf format f, "n/a" when not finite.
std::string format_number(double v, const char* f = "%.4g");

// The numbers of report.md for one run.
struct RunNumbers {
  analysis::Peak peak;
  analysis::Peak smoothed_peak;    // mean over ε11 ± kSmoothedPeakHalfWidth
  int rows = 0, flagged_rows = 0;  // macro.csv rows after step 0; accepted unconverged
  double plateau = 0;
  double max_dilatancy_deg = 0, dilatancy_eps11 = 0;  // ψ max and the ε11 there
  analysis::Band band;                                // at the last output step
  analysis::FwhmWidth band_fwhm;  // its width from the strain-increment profile (band_width.hpp)
  double band_eps11 = 0;
  int in_element = -1, out_element = -1;  // 0-based representative elements
  double beta_pre_min = 0, beta_pre_max = 0, beta_post_min = 0, beta_post_max = 0;  // band elements
  double beta_out_pre_min = 0, beta_out_pre_max = 0, beta_out_post_min = 0, beta_out_post_max = 0;
  double void_in0 = 0, void_in1 = 0, void_out0 = 0, void_out1 = 0;  // band / outside, first / last
  double bonds_gone_eps11 = -1;   // first ε11 with no intact bond in the band, −1 never
  double bonds_left_percent = 0;  // intact bonds in the band at the end, % of initial
  bool has_gauss = false, has_dem = false;
};
RunNumbers compute_numbers(const analysis::RunData& run);

// Every figure (some possibly `skipped`); runs[0] is the main run, all are
// overlaid in Fig. 5. eps: the strains [%] of the map/VE figures.
std::vector<Figure> build_figures(const std::vector<analysis::RunData>& runs,
                                  const std::vector<std::string>& labels, const RunNumbers& n,
                                  const std::vector<double>& eps);

}  // namespace femxdem::report
