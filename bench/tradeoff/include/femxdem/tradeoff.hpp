#pragma once
// The speed-accuracy study of issue 6 (`femxdem-tradeoff`,
// docs/speed-accuracy.md): each knob varied around a reference, each study
// point run and measured (wall time, peak q/σ3, ε11 at the peak, plateau
// q/σ3, εv at the end, band angle, Newton iterations, flagged steps), errors
// taken against the reference, and the results written as CSV, markdown and
// a Pareto plot (error against time).
//
// Two problems: the single-VE biaxial test (cgm2-ve to 6 %), whose reference
// is run with several seeds so that a knob's error can be compared with the
// packing scatter; and a reduced macro problem (cgm2 physics on a 2 × 4 mesh
// with small VEs, to ε11 = 2 %). Every packing is prepared once, with the
// reference's DEM and driver settings, and shared by the points that use the
// same packing (same seed, VE size and bonds): a knob of the loading then
// acts on the same packing, and its error is the knob's alone.
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "femxdem/analysis/band.hpp"
#include "femxdem/frame/plot.hpp"
#include "femxdem/scene/registry.hpp"

namespace femxdem::tradeoff {

enum class Level { ve, macro };
enum class Subset { smoke, quick, full };

struct Point {
  Level level = Level::ve;
  std::string knob;               // what is varied, e.g. "ve.discs", or "reference", "preset"
  std::string value;              // its value, as text
  std::string label;              // short label on the plot
  std::vector<std::string> sets;  // --set overrides on top of the reference scene
  std::string preset;             // applied (as --preset) before `sets`
  bool reference = false;         // a seed of the reference
};

struct Metrics {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double wall_s = 0;       // the test (or macro run), preparation excluded
  double prep_s = 0;       // preparation of the packing (shared, listed once per packing)
  double peak_q = nan;     // max q/σ3
  double eps_peak = nan;   // ε11 at that maximum (fraction)
  double plateau_q = nan;  // mean q/σ3 over the last sixth of the target strain (5–6 % of 6 %)
  double eps_v_end = nan;  // εv at the target (fraction, contraction positive)
  double band_angle_deg = nan;      // macro: band_angle_estimate of the final state
  long long newton_iterations = 0;  // macro: total over the run
  int flagged_steps = 0;            // macro: steps accepted unconverged
  int cut_steps = 0;                // macro: sub-steps taken with the load step cut
  long long capped = 0;             // relaxations that hit max_relax_steps
  long long dem_steps = 0;
  bool failed = false;  // the run stopped (SimulationError); `failure` says why
  std::string failure;
  std::string measured_at;  // UTC time the point finished (ISO 8601)
  bool reused = false;      // read back from an earlier invocation (--resume), not run now
};

struct Study {
  std::string ve_scene = "cgm2-ve", macro_scene = "cgm2";
  std::vector<std::string> ve_reference, macro_reference;  // overrides of the base scenes
  std::vector<Point> points;
};

Study make_study(Subset subset);
// The scene of a point: base scene, reference overrides, then the point's
// preset and overrides.
LoadedScene point_scene(const Study& study, const Point& p);

// Runs every point, `jobs` at a time (each on one thread: wall times are
// measured side by side in one run). A point whose simulation fails is
// reported as failed; bad input throws InputError before anything runs.
// Points with a value in `done` (an earlier invocation's result, same size
// as study.points or empty) are not run, and their packings not prepared
// unless another point needs them. `progress` (if set) is called after each
// point run now, from the worker thread, serialised, with its index.
std::vector<Metrics> run_study(
    const Study& study, int jobs,
    const std::function<void(std::size_t index, std::size_t done, std::size_t total, const Point&,
                             const Metrics&)>& progress = {},
    const std::vector<std::optional<Metrics>>& done = {});

// A point's result on disk (results_io.cpp), for `femxdem-tradeoff --resume`.
// The fingerprint is the point's scene and the reference's (what the
// simulation reads): a result is reused only for the very same point.
// Reading throws InputError (naming `where` and the field) for a file that
// is not a point result, and gives nullopt for another point's.
std::string point_fingerprint(const Study& study, const Point& p);
nlohmann::json point_result_json(const Study& study, const Point& p, const Metrics& m);
std::optional<Metrics> point_result_from_json(const Study& study, const Point& p,
                                              const nlohmann::json& j, const std::string& where);

// Band angle of a macro state: analysis::detect_band (docs/analysis.md) with
// every Gauss point a cell of equal area — the main segment of the points
// whose strain invariant exceeds mean + 1 std, in degrees from the
// horizontal, in [0, 180); NaN when that segment has fewer than 2 points.
// Gauss points, not elements: the study's meshes (2 × 4) have too few
// elements for a band of several.
double band_angle_estimate(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& invariant, const analysis::Box& specimen);

// Errors of each point against the baseline of its level: the level's first
// reference point (seed 1), whose packing every knob point shares. Against
// the mean of the seeds instead, every knob would inherit seed 1's own
// distance from that mean and look as wrong as seed 1 does. The other seeds'
// rows then show what merely another packing changes, and err/scatter puts
// each difference on that scale.
struct Row {
  Point point;
  Metrics m;
  double time_ratio = Metrics::nan;          // wall / the baseline's wall
  double err_peak_q = Metrics::nan;          // |Δ| / |baseline|
  double err_eps_peak = Metrics::nan;        // |Δ| / |baseline|
  double err_plateau_q = Metrics::nan;       // |Δ| / |baseline|
  double err_eps_v = Metrics::nan;           // |Δ| / max(|baseline|, 1e-3)
  double err_band_deg = Metrics::nan;        // |Δ| in degrees (macro), on the circle of axes
  double error = Metrics::nan;               // max rel. error: peak q, plateau, εv (plot's y)
  double error_over_scatter = Metrics::nan;  // max over those three of |Δ| / seed std
};
struct Reference {
  Metrics mean;     // mean over the reference points (not of the band angle: NaN)
  Metrics scatter;  // sample standard deviation over them (NaN with one point)
  int points = 0;
  double wall_s = Metrics::nan;  // mean over the reference points
  Metrics baseline;              // the first reference point that did not fail
  std::string baseline_value;    // its Point::value, e.g. "seed 1"
};
std::vector<Row> evaluate(const Study& study, const std::vector<Metrics>& results,
                          Reference& ve_ref, Reference& macro_ref);

std::string csv_table(const std::vector<Row>& rows);
std::string markdown_report(const Study& study, const std::vector<Row>& rows,
                            const Reference& ve_ref, const Reference& macro_ref,
                            const std::string& command, double total_wall_s, int jobs);
// Error against time ratio, both logarithmic, one labelled marker per point.
frame::PlotFrame pareto_plot(const std::vector<Row>& rows);

}  // namespace femxdem::tradeoff
