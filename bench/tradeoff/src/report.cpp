// Errors against the references, and the study's CSV, markdown and Pareto plot.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "femxdem/tradeoff.hpp"

namespace femxdem::tradeoff {
namespace {

const char* level_name(Level l) {
  return l == Level::ve ? "ve" : "macro";
}

// Scalar metrics with a seed mean and scatter, in this order. The band angle
// is not one of them: a mean of axes (1° and 179°) is not a direction, so it
// is compared with the baseline's only.
constexpr int kMetrics = 4;
double metric(const Metrics& m, int k) {
  const double v[kMetrics] = {m.peak_q, m.eps_peak, m.plateau_q, m.eps_v_end};
  return v[k];
}
void set_metric(Metrics& m, int k, double x) {
  double* v[kMetrics] = {&m.peak_q, &m.eps_peak, &m.plateau_q, &m.eps_v_end};
  *v[k] = x;
}

// Difference of two axis directions in degrees, in [0, 90].
double angle_diff(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 180.0);
  return d > 90 ? 180 - d : d;
}

Reference reference_of(const Study& study, const std::vector<Metrics>& results, Level level) {
  Reference ref;
  std::vector<const Metrics*> ms;
  for (std::size_t i = 0; i < study.points.size(); ++i)
    if (study.points[i].level == level && study.points[i].reference && !results[i].failed) {
      if (ms.empty()) ref.baseline_value = study.points[i].value;
      ms.push_back(&results[i]);
    }
  ref.points = static_cast<int>(ms.size());
  if (ms.empty()) return ref;
  ref.baseline = *ms.front();
  double wall = 0;
  for (const auto* m : ms) wall += m->wall_s;
  ref.wall_s = wall / ms.size();
  for (int k = 0; k < kMetrics; ++k) {
    double sum = 0;
    for (const auto* m : ms) sum += metric(*m, k);
    const double mean = sum / ms.size();
    double ss = 0;
    for (const auto* m : ms) ss += (metric(*m, k) - mean) * (metric(*m, k) - mean);
    set_metric(ref.mean, k, mean);
    set_metric(ref.scatter, k, ms.size() > 1 ? std::sqrt(ss / (ms.size() - 1)) : Metrics::nan);
  }
  return ref;
}

std::string fmt(double v, const char* f = "%.4g") {
  if (std::isnan(v)) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : sep) + e;
  return s;
}

std::string csv_quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::vector<Row> evaluate(const Study& study, const std::vector<Metrics>& results,
                          Reference& ve_ref, Reference& macro_ref) {
  ve_ref = reference_of(study, results, Level::ve);
  macro_ref = reference_of(study, results, Level::macro);
  std::vector<Row> rows;
  for (std::size_t i = 0; i < study.points.size(); ++i) {
    Row r;
    r.point = study.points[i];
    r.m = results[i];
    const Reference& ref = r.point.level == Level::ve ? ve_ref : macro_ref;
    const Metrics& base = ref.baseline;
    if (ref.points > 0) r.time_ratio = r.m.wall_s / base.wall_s;
    if (!r.m.failed && ref.points > 0) {
      auto rel = [](double x, double x0, double floor) {
        return std::fabs(x - x0) / std::max(std::fabs(x0), floor);
      };
      r.err_peak_q = rel(r.m.peak_q, base.peak_q, 1e-12);
      r.err_eps_peak = rel(r.m.eps_peak, base.eps_peak, 1e-12);
      r.err_plateau_q = rel(r.m.plateau_q, base.plateau_q, 1e-12);
      r.err_eps_v = rel(r.m.eps_v_end, base.eps_v_end, 1e-3);
      if (!std::isnan(r.m.band_angle_deg) && !std::isnan(base.band_angle_deg))
        r.err_band_deg = angle_diff(r.m.band_angle_deg, base.band_angle_deg);
      // ε11 at the peak is measured and listed but kept out of `error` and
      // err/scatter: a DEM response often has two near-equal maxima (cgm2-ve
      // seed 1: 3.02 at 0.61 % and ≈ 3.0 near 4 %), and a knob that tips
      // their balance moves the argmax by 3 % of strain for a change of
      // q/σ3 below 1 %.
      r.error = std::max({r.err_peak_q, r.err_plateau_q, r.err_eps_v});
      if (ref.points > 1) {
        // A metric on which the seeds agree exactly (the macro problem's ε11
        // at the peak when every seed peaks at the target) has no scatter to
        // measure a difference in: it is left out, not divided by zero.
        double worst = Metrics::nan;
        for (int k : {0, 2, 3}) {  // peak q/σ3, plateau, εv (not ε11 at the peak: above)
          const double sd = metric(ref.scatter, k);
          if (!(sd > 0)) continue;
          const double d = std::fabs(metric(r.m, k) - metric(base, k)) / sd;
          worst = std::isnan(worst) ? d : std::max(worst, d);
        }
        r.error_over_scatter = worst;
      }
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string csv_table(const std::vector<Row>& rows) {
  std::ostringstream o;
  o << "level,knob,value,label,reference,preset,sets,wall_s,prep_s,time_ratio,peak_q,eps_peak,"
       "plateau_q,"
       "eps_v_end,band_angle_deg,newton_iterations,flagged_steps,cut_steps,capped,dem_steps,failed,"
       "err_peak_q,err_eps_peak,err_plateau_q,err_eps_v,err_band_deg,error,error_over_scatter,"
       "failure\n";
  for (const auto& r : rows) {
    const Metrics& m = r.m;
    o << level_name(r.point.level) << ',' << r.point.knob << ',' << csv_quote(r.point.value) << ','
      << csv_quote(r.point.label) << ',' << (r.point.reference ? 1 : 0) << ',' << r.point.preset
      << ',' << csv_quote(joined(r.point.sets, " ")) << ',' << fmt(m.wall_s, "%.3f") << ','
      << fmt(m.prep_s, "%.3f") << ',' << fmt(r.time_ratio) << ',' << fmt(m.peak_q, "%.6g") << ','
      << fmt(m.eps_peak, "%.6g") << ',' << fmt(m.plateau_q, "%.6g") << ','
      << fmt(m.eps_v_end, "%.6g") << ',' << fmt(m.band_angle_deg) << ',' << m.newton_iterations
      << ',' << m.flagged_steps << ',' << m.cut_steps << ',' << m.capped << ',' << m.dem_steps
      << ',' << (m.failed ? 1 : 0) << ',' << fmt(r.err_peak_q) << ',' << fmt(r.err_eps_peak) << ','
      << fmt(r.err_plateau_q) << ',' << fmt(r.err_eps_v) << ',' << fmt(r.err_band_deg) << ','
      << fmt(r.error) << ',' << fmt(r.error_over_scatter) << ',' << csv_quote(m.failure) << '\n';
  }
  return o.str();
}

std::string markdown_report(const Study& study, const std::vector<Row>& rows,
                            const Reference& ve_ref, const Reference& macro_ref,
                            const std::string& command, double total_wall_s, int jobs) {
  std::ostringstream o;
  o << "# Speed against accuracy: `" << command << "`\n\n";
  o << rows.size() << " points, " << jobs << " at a time (one thread each), "
    << fmt(total_wall_s, "%.0f")
    << " s in all (preparations included). Wall times exclude the preparation of the packing "
       "(shared by points with the same seed, VE size and bonds; `prep_s` in the CSV). Errors and "
       "time ratios are relative to the baseline of the same level, its first reference point "
       "(seed 1), whose packing the knob points share (εv: to max(|εv|, 0.1 %)); the other "
       "seeds' rows show what another packing alone changes. `error` is the largest of the "
       "relative errors of the peak q/σ3, the plateau and εv (ε11 at the peak, ill defined when "
       "the response has two near-equal maxima, is listed as its own difference `Δε11 peak`); "
       "`err/scatter` divides each difference from the baseline by the "
       "seed-to-seed standard deviation of the references (a metric on which they agree exactly "
       "is left out).\n\n";
  std::size_t reused = 0;
  std::string first, last;
  for (const auto& r : rows)
    if (r.m.reused) {
      ++reused;
      if (first.empty() || r.m.measured_at < first) first = r.m.measured_at;
      if (last.empty() || r.m.measured_at > last) last = r.m.measured_at;
    }
  if (reused > 0)
    o << reused << " of the " << rows.size()
      << " points were measured by an earlier invocation of the same study, resumed with "
         "`--resume` (finished between "
      << first << " and " << last
      << "); the time in all above is this invocation's. Their ratios hold if the machine was "
         "as idle then.\n\n";
  o << "Single VE: `" << study.ve_scene << "` with `" << joined(study.ve_reference, " ")
    << "`.\n\n";
  o << "Reduced macro problem: `" << study.macro_scene << "` with `"
    << joined(study.macro_reference, " ") << "`.\n\n";
  // Band axes are not averaged (a mean of 1° and 179° is not a direction):
  // the column lists each seed's.
  auto ref_line = [&](const char* what, Level level, const Reference& r) {
    std::string bands;
    for (const auto& row : rows)
      if (row.point.level == level && row.point.reference && !row.m.failed &&
          !std::isnan(row.m.band_angle_deg))
        bands += (bands.empty() ? "" : ", ") + fmt(row.m.band_angle_deg, "%.1f");
    o << "| " << what << " (" << r.points << " seeds) | " << fmt(r.wall_s, "%.2f") << " | "
      << fmt(r.mean.peak_q) << " ± " << fmt(r.scatter.peak_q, "%.2g") << " | "
      << fmt(100 * r.mean.eps_peak) << " ± " << fmt(100 * r.scatter.eps_peak, "%.2g") << " | "
      << fmt(r.mean.plateau_q) << " ± " << fmt(r.scatter.plateau_q, "%.2g") << " | "
      << fmt(100 * r.mean.eps_v_end) << " ± " << fmt(100 * r.scatter.eps_v_end, "%.2g") << " | "
      << bands << " | " << r.baseline_value << " |\n";
  };
  o << "| reference (mean ± std over the seeds) | wall [s] | peak q/σ3 | ε11 at peak [%] | plateau "
       "q/σ3 | εv at end [%] | band [°] (each seed) | baseline |\n";
  o << "|---|---|---|---|---|---|---|---|\n";
  ref_line("single VE", Level::ve, ve_ref);
  ref_line("reduced macro", Level::macro, macro_ref);
  o << "\n";
  for (Level level : {Level::ve, Level::macro}) {
    o << "## " << (level == Level::ve ? "Single-VE knobs" : "Macro knobs (reduced problem)")
      << "\n\n";
    o << "| knob | value | wall [s] | time ratio | peak q/σ3 | ε11 peak [%] | Δε11 peak [%] | "
         "plateau "
         "| εv end [%] | error | err/scatter | band [°] | Newton it. | flagged | cut | capped |\n";
    o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      if (r.point.level != level) continue;
      const Metrics& m = r.m;
      o << "| " << r.point.knob << " | " << r.point.value << " | " << fmt(m.wall_s, "%.2f") << " | "
        << fmt(r.time_ratio, "%.2f") << " | ";
      if (m.failed) {
        o << "failed: " << m.failure.substr(0, 120) << " | | | | | | | | | | | |\n";
        continue;
      }
      const Reference& ref = level == Level::ve ? ve_ref : macro_ref;
      o << fmt(m.peak_q) << " | " << fmt(100 * m.eps_peak) << " | "
        << fmt(100 * (m.eps_peak - ref.baseline.eps_peak), "%+.2f") << " | " << fmt(m.plateau_q)
        << " | " << fmt(100 * m.eps_v_end) << " | " << fmt(r.error, "%.3f") << " | "
        << fmt(r.error_over_scatter, "%.2f") << " | " << fmt(m.band_angle_deg, "%.1f") << " | "
        << (level == Level::macro ? std::to_string(m.newton_iterations) : "") << " | "
        << (level == Level::macro ? std::to_string(m.flagged_steps) : "") << " | "
        << (level == Level::macro ? std::to_string(m.cut_steps) : "") << " | " << m.capped
        << " |\n";
    }
    o << "\n";
  }
  return o.str();
}

frame::PlotFrame pareto_plot(const std::vector<Row>& rows) {
  struct Group {
    const char* label;
    frame::Rgba color;
    bool (*take)(const Row&);
  };
  const Group groups[] = {
      {"single VE: reference seeds",
       {110, 110, 110, 255},
       [](const Row& r) { return r.point.level == Level::ve && r.point.reference; }},
      {"single VE: knobs",
       {30, 80, 230, 255},
       [](const Row& r) {
         return r.point.level == Level::ve && !r.point.reference && r.point.preset.empty();
       }},
      {"macro: reference seeds",
       {180, 150, 110, 255},
       [](const Row& r) { return r.point.level == Level::macro && r.point.reference; }},
      {"macro: knobs",
       {200, 90, 0, 255},
       [](const Row& r) {
         return r.point.level == Level::macro && !r.point.reference && r.point.preset.empty();
       }},
      {"presets", {220, 30, 30, 255}, [](const Row& r) { return !r.point.preset.empty(); }},
  };
  std::vector<frame::PlotSeries> series;
  for (const auto& g : groups) {
    frame::PlotSeries s;
    s.label = g.label;
    s.color = g.color;
    s.line = false;
    s.marker_px = 8;
    for (const auto& r : rows) {
      if (!g.take(r) || r.m.failed || !(r.error > 0)) continue;
      s.x.push_back(r.time_ratio);
      s.y.push_back(r.error);
      // "M ": a macro preset or seed, told apart from the single VE's of the same label.
      const bool macro_twin =
          r.point.level == Level::macro && (!r.point.preset.empty() || r.point.reference);
      s.point_labels.push_back((macro_twin ? "M " : "") + r.point.label);
    }
    series.push_back(std::move(s));
  }
  return frame::make_log_plot("speed against accuracy (each level against its seed-1 baseline)",
                              "wall time / baseline wall time", "largest relative error",
                              std::move(series), true, true);
}

}  // namespace femxdem::tradeoff
