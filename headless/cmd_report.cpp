// `femxdem report DIR [DIR...] [--out OUT] [--eps 0.3,1.15,6.0]`: the paper's
// figures as PNG (drawn headless with the explorer's renderer) and
// OUT/report.md with the measured numbers (docs/analysis.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "femxdem/analysis/localisation.hpp"
#include "femxdem/analysis/run_data.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/registry.hpp"
#include "report.hpp"
#include "report_ensemble.hpp"
#include "report_solver.hpp"
#include "run_folder.hpp"
#ifdef FEMXDEM_HAVE_OFFSCREEN
#include "femxdem/offscreen/offscreen.hpp"
#endif

namespace femxdem::cli {

namespace {

namespace fs = std::filesystem;

// The macro model of the run (its scene.json, the resolved scene it was run
// with): a classical band's width is the mesh's, a regularised one's is D's.
std::string macro_model(const std::string& dir) {
  const fs::path copy = fs::path(dir) / "scene.json";
  if (!fs::exists(copy)) return "unknown (no scene.json in the run folder)";
  try {
    const MacroScene scene = parse_macro_scene(load_scene(copy.string()));
    const fem::BiaxialConfig& c = scene.config;
    std::ostringstream s;
    s << c.nx << " x " << c.ny << " Q8 elements, ";
    if (c.regularisation == fem::Regularisation::SecondGradient)
      s << "local second gradient, D = " << c.second_gradient.modulus
        << " N (docs/second-gradient.md)";
    else
      s << "classical (first gradient): a band's width is set by the elements";
    return s.str();
  } catch (const std::exception& e) {
    return std::string("unknown (scene.json: ") + e.what() + ")";
  }
}

std::string num(double v, const char* f = "%.4g") {
  return format_number(v, f);
}

// Draws a figure's panels on a grid; false and *error if it cannot.
bool draw(const Figure& f, const std::string& path, std::string* error) {
#ifdef FEMXDEM_HAVE_OFFSCREEN
  try {
    const int cols = std::max(1, f.cols);
    const int rows = (static_cast<int>(f.panels.size()) + cols - 1) / cols;
    render::Image canvas(cols * f.panel_w, rows * f.panel_h);
    for (std::size_t k = 0; k < f.panels.size(); ++k) {
      const int c = static_cast<int>(k) % cols, r = static_cast<int>(k) / cols;
      const render::Image img = std::visit(
          [&](const auto& view) { return offscreen::render_view(view, f.panel_w, f.panel_h); },
          f.panels[k]);
      canvas.blit(img, c * f.panel_w, r * f.panel_h);
    }
    return render::write_png(canvas, path, error);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
#else
  (void)f;
  (void)path;
  if (error) *error = kNoRenderer;
  return false;
#endif
}

// Per output step: the band's element count, angle and widths (band.csv).
// Columns are only ever added at the end: readers of older files index
// them by name or position.
void write_band_csv(const analysis::RunData& r, const fs::path& path) {
  AtomicFile f(path.string());
  f.stream().precision(10);
  f.stream() << "step,eps11,band_elements,angle_deg,width,length,threshold,segments,segment_"
                "elements,width_fwhm,fwhm_lines\n";
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const analysis::Band b = analysis::band_at(r, s);
    const analysis::FwhmWidth w = analysis::width_fwhm_at(r, s, b);
    f.stream() << r.steps[s] << ',' << r.step_eps11[s] << ',' << b.elements.size() << ','
               << b.angle_deg << ',' << b.width << ',' << b.length << ',' << b.threshold << ','
               << b.segments << ',' << b.segment.size() << ',' << w.width << ',' << w.lines << '\n';
  }
  f.commit();
}

// The localisation indicator's prediction against the measured band
// (macro.output.bifurcation; analysis/localisation.hpp): Markdown table
// rows, none when gauss.csv lacks the indicator.
std::string localisation_rows(const analysis::RunData& r, const RunNumbers& n) {
  const analysis::LocalisationOnset o = analysis::localisation_onset(r);
  if (!o.available) return {};
  std::ostringstream md;
  auto point = [](int p) {
    return "element " + std::to_string(p / 4 + 1) + " gp " + std::to_string(p % 4 + 1);
  };
  if (o.step_index >= 0) {
    const auto s = static_cast<std::size_t>(o.step_index);
    md << "| predicted band onset: first step with acoustic_det <= 0 at a point | step "
       << r.steps[s] << ", e11 = " << num(100 * r.step_eps11[s]) << " %, " << o.points.size()
       << " point" << (o.points.size() == 1 ? "" : "s") << " |\n";
    md << "| predicted band angle at the onset [deg] (lowest acoustic_det there: "
       << point(o.angle_point) << "; its mirror 180 - a; axial mean over the points) | "
       << num(o.angle_deg) << " (" << num(180 - o.angle_deg) << "); mean " << num(o.mean_angle_deg)
       << " |\n";
  } else {
    md << "| predicted band onset: first step with acoustic_det <= 0 at a point | not reached "
          "(lowest acoustic_det "
       << num(o.min_det) << " at step "
       << (o.min_step_index >= 0
               ? std::to_string(r.steps[static_cast<std::size_t>(o.min_step_index)])
               : std::string("-"))
       << (o.min_point >= 0 ? ", " + point(o.min_point) : std::string()) << ") |\n";
    md << "| predicted band angle at the lowest acoustic_det [deg] (its mirror 180 - a) | "
       << num(o.angle_deg) << " (" << num(180 - o.angle_deg) << ") |\n";
  }
  md << "| predicted vs measured band angle [deg] (the nearer of a and 180 - a) | "
     << num(std::min(analysis::inclination_gap_deg(o.angle_deg, n.band.angle_deg),
                     analysis::inclination_gap_deg(180 - o.angle_deg, n.band.angle_deg)))
     << " (measured " << num(n.band.angle_deg) << ") |\n";
  return md.str();
}

// width_fwhm for report.md: metres, elements (cell = the main segment's mean
// element area, square-rooted) and the lines it is the median of, or why
// there is none.
std::string fwhm_cell(const analysis::FwhmWidth& w, const analysis::Band& b) {
  if (!w.reason.empty()) return "none: " + w.reason;
  const double cell = b.segment.empty() ? std::numeric_limits<double>::quiet_NaN()
                                        : std::sqrt(b.area / static_cast<double>(b.segment.size()));
  return num(w.width) + " (" + num(w.width / cell) + " elements; median of " +
         std::to_string(w.lines) + " of " + std::to_string(w.tried) + " lines)";
}

std::string element_list(const std::vector<int>& els) {
  std::string s;
  for (int e : els) s += (s.empty() ? "" : ", ") + std::to_string(e + 1);
  return s.empty() ? "none" : s;
}

// The first line of a marker file (its reason), for messages.
std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line.size() > 240 ? line.substr(0, 240) + "..." : line;
}

// What the markers of a run folder say (run_folder.hpp): "" for a finished
// run, else why its files are no result. A folder whose run failed holds no
// macro.csv: it is refused even with --allow-incomplete, naming failed/.
std::string unfinished(const std::string& arg) {
  fs::path dir(arg);
  std::error_code ec;
  if (fs::is_regular_file(dir, ec)) dir = dir.parent_path();  // a checkpoint file
  if (dir.empty()) dir = ".";
  if (fs::exists(dir / kFailedMarker, ec))
    return "the run failed, these are its partial outputs (" + first_line(dir / kFailedMarker) +
           ")";
  if (fs::exists(dir / kIncompleteMarker, ec))
    return "the run has not finished (" + (dir / kIncompleteMarker).string() +
           ": it is running, or was killed or stopped; continue it with --resume " +
           (dir / "checkpoint.bin").string() + ")";
  const fs::path failed = dir / kFailedFolder / kFailedMarker;
  // The advice names the folder that holds them: --allow-incomplete on DIR
  // itself was advised here and then refused by this very check.
  if (!fs::exists(dir / "macro.csv", ec) && fs::exists(failed, ec)) {
    const fs::path partial = dir / kFailedFolder;
    throw InputError(
        "report: " + dir.string() + ": the run failed (" + first_line(failed) + "); " +
        (fs::exists(partial / "macro.csv", ec)
             ? "its partial outputs are in " + partial.string() + " (femxdem report " +
                   partial.string() + " --allow-incomplete reports them)"
             : "it failed before writing macro.csv, so there is nothing to report (its partial "
               "files are in " +
                   partial.string() + ")"));
  }
  return "";
}

}  // namespace

int report_command(const ReportOptions& o) {
  if (o.dirs.empty()) throw InputError("report: give at least one run folder");
  for (double e : o.eps)
    if (!std::isfinite(e) || e < 0 || e > 50)
      throw InputError("--eps: e11 values are in percent, in [0, 50]; got " + std::to_string(e));
  // A failed or unfinished run is no result: refused, or reported with a
  // warning that no reader of report.md can miss.
  std::vector<std::string> warnings;
  for (const auto& d : o.dirs) {
    const std::string why = unfinished(d);
    if (why.empty()) continue;
    if (!o.allow_incomplete)
      throw InputError("report: " + d + ": " + why +
                       "; --allow-incomplete reports the steps it has, marked as incomplete");
    warnings.push_back(d + ": " + why);
    std::fprintf(stderr, "femxdem: report: WARNING: %s: %s\n", d.c_str(), why.c_str());
  }
  if (!o.out.empty()) check_output_folder(o.out);
  std::vector<analysis::RunData> runs;
  std::vector<std::string> labels;
  for (const auto& d : o.dirs) {
    runs.push_back(analysis::load_run(d));
    // A failed run's outputs are in its folder's failed/: named by that folder.
    const fs::path dir = fs::path(runs.back().dir).lexically_normal();
    const fs::path leaf = dir.filename().empty() ? dir.parent_path() : dir;
    labels.push_back(leaf.filename() == kFailedFolder
                         ? leaf.parent_path().filename().string() + " (failed)"
                         : leaf.filename().string());
  }
  // Runs in folders of the same name are told apart by their whole path.
  const std::vector<std::string> names = labels;
  for (std::size_t k = 0; k < labels.size(); ++k)
    if (std::count(names.begin(), names.end(), names[k]) > 1) labels[k] = runs[k].dir;
  const fs::path out = o.out.empty() ? fs::path(runs.front().dir) : fs::path(o.out);
  check_output_folder(out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError("--out " + out.string() + ": cannot create: " + ec.message());

  const analysis::RunData& r = runs.front();
  const RunNumbers n = compute_numbers(r);
  std::vector<Figure> figs = build_figures(runs, labels, n, o.eps);
  const std::vector<ReportedRun> reported = reported_runs(runs, labels);
  const bool ensembles = has_ensembles(reported);
  if (ensembles) figs.insert(figs.begin(), ensemble_figure(runs, reported));
  for (Figure& f : figs) {  // --panel-scale
    f.panel_w = static_cast<int>(std::lround(f.panel_w * o.panel_scale));
    f.panel_h = static_cast<int>(std::lround(f.panel_h * o.panel_scale));
  }
  // Every file the report writes, before the first is written: a FIFO or a
  // symlink in the place of one is refused, not replaced (exit 2).
  for (const char* file : {"band.csv", "observables.json", "report.md"})
    refuse_non_regular_output((out / file).string(), "--out");
  for (const Figure& f : figs) refuse_non_regular_output((out / f.file).string(), "--out");
  if (n.has_gauss) write_band_csv(r, out / "band.csv");

  std::ostringstream md;
  md << "# femxdem report: " << labels.front() << "\n\n";
  for (const auto& w : warnings)
    md << "> **WARNING: NOT A FINISHED RUN.** " << w
       << ". The numbers and figures below cover only the steps it has.\n\n";
  md << "Run folder" << (runs.size() > 1 ? "s" : "") << ":";
  for (const auto& x : runs) md << " `" << x.dir << "`";
  md << ". Definitions and how to read each figure: docs/analysis.md.\n\n";
  md << "## Numbers (" << labels.front() << ")\n\n| quantity | value |\n|---|---|\n";
  md << "| macro model | " << macro_model(r.dir) << " |\n";
  md << "| peak q/sigma3 | " << num(n.peak.q_over_sigma3, "%.6g") << " |\n";
  md << "| e11 at peak [%] | " << num(100 * n.peak.eps11) << " |\n";
  md << "| peak of the mean q/sigma3 over e11 +/- " << num(100 * kSmoothedPeakHalfWidth)
     << " % (robust to one flagged step's scatter); e11 there [%] | "
     << num(n.smoothed_peak.q_over_sigma3, "%.6g") << "; " << num(100 * n.smoothed_peak.eps11)
     << " |\n";
  if (n.rows > 0)
    md << "| steps accepted unconverged (flagged) / all steps | " << n.flagged_rows << " / "
       << n.rows << " |\n";
  md << "| plateau q/sigma3 (mean over the last 20 % of the loading) | " << num(n.plateau)
     << " |\n";
  md << "| max dilatancy angle psi [deg] (sin psi = -de_v/dgamma, 5-row window) | "
     << num(n.max_dilatancy_deg) << " at e11 = " << num(100 * n.dilatancy_eps11) << " % |\n";
  if (n.has_gauss) {
    md << "| shear band at e11 = " << num(100 * n.band_eps11)
       << " % (invariant > mean + 1 std) | elements " << element_list(n.band.elements) << " |\n";
    md << "| connected segments of the band; the main one (largest area) | " << n.band.segments
       << "; elements " << element_list(n.band.segment) << " |\n";
    md << "| band angle from horizontal [deg] (main segment) | " << num(n.band.angle_deg) << " |\n";
    md << "| band width [m] (main segment: area / length) | " << num(n.band.width) << " |\n";
    md << "| band width_fwhm [m] (full width at half maximum of the strain-increment invariant "
          "along lines normal to the main segment, median) | "
       << fwhm_cell(n.band_fwhm, n.band) << " |\n";
    md << "| beta range in the band before / after the peak [deg] | " << num(n.beta_pre_min)
       << " … " << num(n.beta_pre_max) << " / " << num(n.beta_post_min) << " … "
       << num(n.beta_post_max) << " |\n";
    md << "| beta range outside the band before / after the peak [deg] | "
       << num(n.beta_out_pre_min) << " … " << num(n.beta_out_pre_max) << " / "
       << num(n.beta_out_post_min) << " … " << num(n.beta_out_post_max) << " |\n";
    md << "| representative elements (most / least strained at the end) | EL" << n.in_element + 1
       << " / EL" << n.out_element + 1 << " |\n";
  }
  if (n.has_gauss) md << localisation_rows(r, n);
  if (n.has_dem) {
    md << "| void ratio in the band, initial → final (jump) | " << num(n.void_in0) << " → "
       << num(n.void_in1) << " (" << num(n.void_in1 - n.void_in0) << ") |\n";
    md << "| void ratio outside the band, initial → final (jump) | " << num(n.void_out0) << " → "
       << num(n.void_out1) << " (" << num(n.void_out1 - n.void_out0) << ") |\n";
    md << "| e11 at which every bond in the band is broken [%] | "
       << (n.bonds_gone_eps11 >= 0 ? num(100 * n.bonds_gone_eps11)
                                   : "not reached (" + num(n.bonds_left_percent, "%.1f") +
                                         " % of the bonds intact at the end)")
       << " |\n";
  }
  if (runs.size() > 1) {
    md << "\n## All runs\n\n| run | peak q/sigma3 | e11 at peak [%] | smoothed peak (e11 [%]) "
          "| plateau | max psi [deg] | flagged / steps |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const RunNumbers m = compute_numbers(runs[k]);
      md << "| " << labels[k] << " | " << num(m.peak.q_over_sigma3, "%.6g") << " | "
         << num(100 * m.peak.eps11) << " | " << num(m.smoothed_peak.q_over_sigma3, "%.6g") << " ("
         << num(100 * m.smoothed_peak.eps11) << ") | " << num(m.plateau) << " | "
         << num(m.max_dilatancy_deg) << " | " << m.flagged_rows << " / " << m.rows << " |\n";
    }
  }
  md << solver_markdown(r);
  if (ensembles) md << ensemble_markdown(reported);
  write_observables_json(out / "observables.json", runs, reported);
  md << "\nEvery run's observables of the paper's §3–4 (docs/fidelity.md): "
        "[observables.json](observables.json).\n";
  if (n.has_gauss) md << "\nThe band at every output step: [band.csv](band.csv).\n";
  md << "\n## Figures\n\n";
  int drawn = 0;
  for (const Figure& f : figs) {
    std::string why = f.skipped;
    if (why.empty()) {
      std::string err;
      if (draw(f, (out / f.file).string(), &err)) {
        ++drawn;
        md << "### " << f.caption << "\n\n![" << f.file << "](" << f.file << ")\n\n";
        if (!f.note.empty()) md << f.note << ".\n\n";
        continue;
      }
      why = "could not be drawn: " + err;
    }
    md << "### " << f.caption << "\n\nSkipped: " << why << ".\n\n";
    std::fprintf(stderr, "femxdem: report: %s skipped: %s\n", f.file.c_str(), why.c_str());
  }
  AtomicFile report((out / "report.md").string());
  report.stream() << md.str();
  report.commit();
  std::printf("report: %s (%d figures)\n", (out / "report.md").string().c_str(), drawn);
  return 0;
}

Command add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "fem-biaxial: the paper's figures (PNG) and report.md from finished runs (docs/analysis.md)");
  cmd->add_option("dirs", o->dirs, "Output folders of macro runs (or their checkpoint files)")
      ->required();
  cmd->add_option("--out", o->out, "Folder for the figures and report.md (default: the first DIR)");
  cmd->add_option("--eps", o->eps, "e11 [%] of the maps and VE figures (default 0.3,1.15,6.0)")
      ->delimiter(',');
  cmd->add_option("--panel-scale", o->panel_scale, "Panel size factor (default 1)")
      ->check(CLI::Range(0.5, 3.0));
  cmd->add_flag("--allow-incomplete", o->allow_incomplete,
                "Report a run that failed or has not finished (refused otherwise), with a "
                "warning in report.md and on stderr");
  return {cmd, [o] { return report_command(*o); }};
}

}  // namespace femxdem::cli
