// The figures and numbers of `femxdem report` as frame data (no GL here).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "femxdem/analysis/fragments.hpp"
#include "femxdem/dem/packing_io.hpp"
#include "femxdem/frame/analysis_views.hpp"
#include "report.hpp"

namespace femxdem::cli {

namespace {

using analysis::Envelope;
using analysis::RunData;
using frame::PlotFrame;
using frame::PlotSeries;
using frame::Rgba;
namespace colors = frame::colors;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Rgba kPalette[] = {colors::ink,          colors::strong_bond, colors::weak_bond,
                             colors::cohesionless, colors::arrow,       {140, 60, 170, 255}};
Rgba palette(std::size_t k) {
  return kPalette[k % std::size(kPalette)];
}

std::string fmt(const char* f, double a) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
std::string el(int e) {
  return "EL" + std::to_string(e + 1);
}

std::vector<double> percent(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v) out.push_back(100 * x);
  return out;
}

// Per step: the values of `column` at the 4 Gauss points of element e.
Envelope element_envelope(const RunData& r, const std::string& column, int e) {
  std::vector<std::vector<double>> samples;
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const auto& v = r.at(column, s);
    samples.emplace_back(v.begin() + 4 * e, v.begin() + 4 * e + 4);
  }
  return analysis::envelope(samples);
}

// Per step: the element means of `column` over a list of elements.
Envelope elements_envelope(const RunData& r, const std::string& column,
                           const std::vector<int>& els) {
  std::vector<std::vector<double>> samples;
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const std::vector<double> m = r.element_mean(column, s);
    std::vector<double> pick;
    for (int e : els) pick.push_back(m[static_cast<std::size_t>(e)]);
    samples.push_back(pick);
  }
  return analysis::envelope(samples);
}

// Per step: the sum of `column` over the Gauss points of the elements.
std::vector<double> elements_sum(const RunData& r, const std::string& column,
                                 const std::vector<int>& els) {
  std::vector<double> out;
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const auto& v = r.at(column, s);
    double sum = 0;
    for (int e : els)
      for (int q = 0; q < 4; ++q) sum += v[static_cast<std::size_t>(4 * e + q)];
    out.push_back(sum);
  }
  return out;
}

std::vector<int> band_or(const analysis::Band& b, int fallback) {
  return b.empty() ? std::vector<int>{fallback} : b.elements;
}

std::vector<int> outside(const RunData& r, const std::vector<int>& band) {
  std::vector<int> out;
  for (int e = 0; e < r.elements; ++e)
    if (std::find(band.begin(), band.end(), e) == band.end()) out.push_back(e);
  return out;
}

PlotFrame message_panel(const std::string& title) {
  PlotFrame p = frame::make_plot(title, "", "", {});
  p.xticks.clear();
  p.yticks.clear();
  return p;
}

// Macro view of output step s with a Gauss-point field.
frame::MacroFrame macro_view(const RunData& r, std::size_t s, frame::MacroField field,
                             std::vector<frame::LineStrip> overlay, const std::string& title) {
  frame::MacroInput in;
  in.nodes = r.nodes(s);
  for (const auto& c : r.connectivity) in.elements.push_back(c);
  const auto& x = r.at("x", s);
  const auto& y = r.at("y", s);
  for (std::size_t p = 0; p < x.size(); ++p) in.gauss_points.emplace_back(x[p], y[p]);
  in.field = std::move(field);
  in.arrows = frame::biaxial_arrows(in.nodes);
  in.overlay = std::move(overlay);
  in.title = title;
  return frame::build_macro_frame(in);
}

std::string eps_title(const RunData& r, double eps_pct, std::size_t s, bool reached) {
  std::string t = "e11 = " + fmt("%.2f %%", 100 * r.step_eps11[s]);
  if (!reached) t += " (run ended before " + fmt("%.2f %%", eps_pct) + ")";
  return t;
}

Figure figure(std::string file, std::string caption, int cols, int w = 500, int h = 420) {
  Figure f;
  f.file = std::move(file);
  f.caption = std::move(caption);
  f.cols = cols;
  f.panel_w = w;
  f.panel_h = h;
  return f;
}

}  // namespace

RunNumbers compute_numbers(const RunData& r) {
  RunNumbers n;
  n.peak = analysis::find_peak(r.eps11, r.q_over_sigma3);
  n.smoothed_peak = analysis::find_smoothed_peak(r.eps11, r.q_over_sigma3, kSmoothedPeakHalfWidth);
  for (std::size_t k = 1; k < r.converged.size(); ++k) {
    ++n.rows;
    n.flagged_rows += r.converged[k] == 0 ? 1 : 0;
  }
  n.plateau = analysis::plateau(r.eps11, r.q_over_sigma3);
  // A 5-row window, narrower for very short runs (at least 3 rows).
  const int rows = static_cast<int>(r.eps11.size());
  const std::vector<double> psi =
      analysis::dilatancy_angle_deg(r.eps11, r.eps_v, rows >= 5 ? 5 : 3);
  const int k = analysis::argmax_finite(psi);
  n.max_dilatancy_deg = k >= 0 ? psi[static_cast<std::size_t>(k)] : kNaN;
  n.dilatancy_eps11 = k >= 0 ? r.eps11[static_cast<std::size_t>(k)] : kNaN;
  if (r.steps.empty() || !r.has("eps_invariant")) return n;
  n.has_gauss = true;
  n.has_dem = r.has("void_ratio") && r.has("strong_bonds");
  const std::size_t last = r.steps.size() - 1;
  n.band = analysis::band_at(r, last);
  n.band_eps11 = r.step_eps11[last];
  const std::vector<double> inv = r.element_mean("eps_invariant", last);
  n.in_element = static_cast<int>(std::max_element(inv.begin(), inv.end()) - inv.begin());
  n.out_element = static_cast<int>(std::min_element(inv.begin(), inv.end()) - inv.begin());
  const std::vector<int> band = band_or(n.band, n.in_element), rest = outside(r, band);

  auto range = [&](const std::vector<int>& els, bool post, double& lo, double& hi) {
    lo = kNaN, hi = kNaN;
    if (els.empty() || !r.has("beta_deg")) return;
    const Envelope e = elements_envelope(r, "beta_deg", els);
    for (std::size_t s = 0; s < r.steps.size(); ++s) {
      if ((r.step_eps11[s] > n.peak.eps11) != post) continue;
      if (!std::isfinite(e.min[s])) continue;
      lo = std::isfinite(lo) ? std::min(lo, e.min[s]) : e.min[s];
      hi = std::isfinite(hi) ? std::max(hi, e.max[s]) : e.max[s];
    }
  };
  range(band, false, n.beta_pre_min, n.beta_pre_max);
  range(band, true, n.beta_post_min, n.beta_post_max);
  range(rest, false, n.beta_out_pre_min, n.beta_out_pre_max);
  range(rest, true, n.beta_out_post_min, n.beta_out_post_max);
  if (!n.has_dem) return n;
  const Envelope vin = elements_envelope(r, "void_ratio", band);
  n.void_in0 = vin.mean.front();
  n.void_in1 = vin.mean.back();
  if (!rest.empty()) {
    const Envelope vout = elements_envelope(r, "void_ratio", rest);
    n.void_out0 = vout.mean.front();
    n.void_out1 = vout.mean.back();
  } else {
    n.void_out0 = n.void_out1 = kNaN;
  }
  const std::vector<double> strong = elements_sum(r, "strong_bonds", band);
  const std::vector<double> weak = elements_sum(r, "weak_bonds", band);
  for (std::size_t s = 0; s < strong.size(); ++s)
    if (strong[s] + weak[s] == 0) {
      n.bonds_gone_eps11 = r.step_eps11[s];
      break;
    }
  const double b0 = strong.front() + weak.front();
  n.bonds_left_percent = b0 > 0 ? 100 * (strong.back() + weak.back()) / b0 : kNaN;
  return n;
}

std::vector<Figure> build_figures(const std::vector<RunData>& runs,
                                  const std::vector<std::string>& labels, const RunNumbers& n,
                                  const std::vector<double>& eps) {
  std::vector<Figure> figs;
  const RunData& r = runs.front();
  const std::string eps_label = "axial strain e11 [%]";

  {  // Fig. 5: specimen response, every run overlaid.
    Figure f = figure("fig05_response.png",
                      "Fig. 5: q/sigma3 and volumetric strain against e11 (every run)", 2);
    std::vector<PlotSeries> q, ev;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      q.push_back({labels[k], palette(k), percent(runs[k].eps11), runs[k].q_over_sigma3});
      ev.push_back({labels[k], palette(k), percent(runs[k].eps11), percent(runs[k].eps_v)});
    }
    f.panels.emplace_back(frame::make_plot("deviatoric stress", eps_label, "q/sigma3", q));
    f.panels.emplace_back(
        frame::make_plot("volumetric strain (contraction > 0)", eps_label, "e_v [%]", ev));
    figs.push_back(std::move(f));
  }
  const bool gauss = n.has_gauss, mesh = gauss && !r.connectivity.empty() && !r.mesh_files.empty();
  const std::string no_gauss = "no gauss.csv in " + r.dir;
  const std::string no_mesh = "no vtk/mesh_*.vtu files in " + r.dir;

  {  // Fig. 6: strain-invariant maps at the chosen strains, band outlined.
    Figure f = figure("fig06_strain_invariant.png",
                      "Fig. 6: second strain invariant on the deformed mesh, shear band outlined",
                      static_cast<int>(eps.size()), 330, 520);
    if (!mesh)
      f.skipped = gauss ? no_mesh : no_gauss;
    else {
      double hi = 0;
      for (double e : eps) {
        const auto& v = r.at("eps_invariant", r.step_at(e / 100));
        for (double x : v) hi = std::max(hi, 100 * x);
      }
      for (double e : eps) {
        bool reached = false;
        const std::size_t s = r.step_at(e / 100, &reached);
        frame::MacroField field{"strain invariant [%]",
                                frame::FieldLocation::Gauss,
                                percent(r.at("eps_invariant", s)),
                                frame::ColorMap::Viridis,
                                true,
                                0,
                                hi > 0 ? hi : 1};
        const analysis::Band b = analysis::band_at(r, s);
        f.panels.emplace_back(macro_view(
            r, s, field,
            frame::band_outline(r.nodes(s), r.connectivity, b.elements, {255, 40, 40, 255}),
            eps_title(r, e, s, reached)));
      }
    }
    figs.push_back(std::move(f));
  }
  {  // Fig. 9: principal stress crosses on the mesh (last chosen strain), β field.
    Figure f = figure("fig09_principal_stress.png",
                      "Fig. 9: principal stresses (red major, blue minor compression) over the "
                      "non-coaxiality angle beta",
                      1, 420, 620);
    if (!mesh)
      f.skipped = gauss ? no_mesh : no_gauss;
    else {
      bool reached = false;
      const double e = eps.empty() ? 100 * r.step_eps11.back() : eps.back();
      const std::size_t s = r.step_at(e / 100, &reached);
      std::vector<Vec2> at;
      std::vector<Mat2> sigma;
      const auto &x = r.at("x", s), &y = r.at("y", s), &s11 = r.at("s11", s), &s22 = r.at("s22", s),
                 &s12 = r.at("s12", s);
      for (std::size_t p = 0; p < x.size(); ++p) {
        at.emplace_back(x[p], y[p]);
        Mat2 m;
        m << s11[p], s12[p], s12[p], s22[p];
        sigma.push_back(m);
      }
      const std::vector<Vec2> nodes = r.nodes(s);
      double xmin = 1e300, xmax = -1e300;
      for (const Vec2& p : nodes) xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
      const double spacing = (xmax - xmin) / std::max(1.0, std::sqrt(r.elements / 2.0)) / 2;
      std::vector<frame::LineStrip> over = frame::stress_crosses(at, sigma, 0.9 * spacing);
      for (auto& l : frame::band_outline(nodes, r.connectivity, analysis::band_at(r, s).elements,
                                         colors::ink, 2))
        over.push_back(l);
      std::vector<double> beta =
          r.has("beta_deg") ? r.at("beta_deg", s) : std::vector<double>(x.size(), 0.0);
      double m = 1;
      for (double b : beta) m = std::max(m, std::fabs(b));
      frame::MacroField field{
          "beta [deg]", frame::FieldLocation::Gauss, beta, frame::ColorMap::CoolWarm, true, -m, m};
      f.panels.emplace_back(
          macro_view(r, s, field, over, "principal stresses, " + eps_title(r, e, s, reached)));
    }
    figs.push_back(std::move(f));
  }
  const bool beta = gauss && r.has("beta_deg");
  const std::vector<double> x = percent(r.step_eps11);
  const std::vector<int> band = gauss ? band_or(n.band, n.in_element) : std::vector<int>{};
  {  // Fig. 10: β of the element outside and inside the band.
    Figure f = figure("fig10_beta_in_out.png",
                      "Fig. 10: non-coaxiality beta, element mean over its 4 Gauss points with "
                      "min/max envelopes, "
                      "outside and inside the band",
                      2);
    if (!beta)
      f.skipped = gauss ? "gauss.csv has no beta_deg column" : no_gauss;
    else
      for (const auto& [e, where] : {std::pair{n.out_element, "outside the band"},
                                     std::pair{n.in_element, "inside the band"}})
        f.panels.emplace_back(
            frame::make_plot("beta, " + el(e) + " (" + where + ")", eps_label, "beta [deg]",
                             frame::envelope_series(x, element_envelope(r, "beta_deg", e), el(e),
                                                    palette(e == n.in_element ? 1 : 2))));
    figs.push_back(std::move(f));
  }
  {  // Fig. 11: β of band elements and the band mean.
    Figure f = figure("fig11_beta_band.png",
                      "Fig. 11: beta in the band elements (mean with min/max over the 4 Gauss "
                      "points) and over the band "
                      "(mean of the element means, min/max of the element means)",
                      3);
    if (!beta)
      f.skipped = gauss ? "gauss.csv has no beta_deg column" : no_gauss;
    else {
      for (std::size_t k = 0; k < band.size() && k < 5; ++k)
        f.panels.emplace_back(
            frame::make_plot("beta, " + el(band[k]), eps_label, "beta [deg]",
                             frame::envelope_series(x, element_envelope(r, "beta_deg", band[k]),
                                                    el(band[k]), palette(1))));
      f.panels.emplace_back(frame::make_plot(
          "beta over the band (" + std::to_string(band.size()) + " elements)", eps_label,
          "beta [deg]",
          frame::envelope_series(x, elements_envelope(r, "beta_deg", band), "band", palette(0))));
    }
    figs.push_back(std::move(f));
  }
  {  // Fig. 12: void ratio, element mean ± std.
    Figure f = figure(
        "fig12_void_ratio.png",
        "Fig. 12: void ratio per element (mean of its 4 VEs, dashed: +/- one standard deviation)",
        1, 600, 420);
    if (!n.has_dem)
      f.skipped = gauss ? "gauss.csv has no void_ratio column (not a DEM run)" : no_gauss;
    else {
      std::vector<PlotSeries> all;
      for (const auto& [e, k] : {std::pair{n.in_element, 1}, std::pair{n.out_element, 2}}) {
        Envelope v = element_envelope(r, "void_ratio", e);
        for (std::size_t s = 0; s < v.mean.size(); ++s) {
          v.min[s] = v.mean[s] - v.stdev[s];
          v.max[s] = v.mean[s] + v.stdev[s];
        }
        auto ser =
            frame::envelope_series(x, v, el(e) + (e == n.in_element ? " (band)" : " (outside)"),
                                   palette(static_cast<std::size_t>(k)));
        ser[1].label = "+/- std";
        all.insert(all.end(), ser.begin(), ser.end());
      }
      f.panels.emplace_back(frame::make_plot("void ratio", eps_label, "e", all));
    }
    figs.push_back(std::move(f));
  }
  {  // Fig. 13: polar histograms, initial vs the chosen strains.
    Figure f = figure("fig13_fabric.png",
                      "Fig. 13: contact-normal polar histograms (10 deg bins) at the first Gauss "
                      "point of the band element "
                      "(top) and the outside element (bottom); grey: initial",
                      static_cast<int>(eps.size()), 300, 320);
    if (!gauss)
      f.skipped = no_gauss;
    else if (r.fabric.empty())
      f.skipped = "no fabric.csv in " + r.dir + " (macro.output.fabric)";
    else {
      for (const auto& [e, k] : {std::pair{n.in_element, 1}, std::pair{n.out_element, 2}})
        for (double ep : eps) {
          bool reached = false;
          const std::size_t s = r.step_at(ep / 100, &reached);
          const int fi = r.fabric_index(s);
          const std::size_t p = 4 * static_cast<std::size_t>(e);
          std::vector<PlotSeries> roses{
              frame::rose_series(r.fabric.front()[p], "initial", {150, 150, 150, 255})};
          if (fi >= 0)
            roses.push_back(frame::rose_series(r.fabric[static_cast<std::size_t>(fi)][p],
                                               fmt("e11 %.2f %%", 100 * r.step_eps11[s]),
                                               palette(static_cast<std::size_t>(k))));
          f.panels.emplace_back(
              frame::polar_plot(el(e) + " gp 1, " + eps_title(r, ep, s, reached), roses));
        }
    }
    figs.push_back(std::move(f));
  }
  {  // Fig. 14: contact status in % of the initial contacts.
    Figure f = figure("fig14_contacts.png",
                      "Fig. 14: contacts by status in % of the initial number of contacts (sum "
                      "over the element's 4 VEs)",
                      2);
    if (!n.has_dem)
      f.skipped = gauss ? "gauss.csv has no contact columns (not a DEM run)" : no_gauss;
    else
      for (int e : {n.out_element, n.in_element}) {
        const std::vector<int> one{e};
        const auto c = analysis::contact_status_percent(
            elements_sum(r, "contacts", one), elements_sum(r, "strong_bonds", one),
            elements_sum(r, "weak_bonds", one), elements_sum(r, "unbonded", one));
        f.panels.emplace_back(
            frame::make_plot("contacts, " + el(e) + (e == n.in_element ? " (band)" : " (outside)"),
                             eps_label, "% of initial contacts",
                             {{"total", colors::ink, x, c.total},
                              {"strong bonds", colors::strong_bond, x, c.strong},
                              {"weak bonds", colors::weak_bond, x, c.weak},
                              {"unbonded", colors::cohesionless, x, c.unbonded}}));
      }
    figs.push_back(std::move(f));
  }
  {  // Fig. 16 (counts): cracking and fragmentation over time.
    Figure f = figure("fig16_cracking.png",
                      "Fig. 16: broken bonds (inter-/intra-granular), meso-grain fragments and "
                      "released grains (sum over the "
                      "element's 4 VEs)",
                      2);
    if (!n.has_dem)
      f.skipped = gauss ? "gauss.csv has no cracking columns (not a DEM run)" : no_gauss;
    else
      for (int e : {n.out_element, n.in_element}) {
        const std::vector<int> one{e};
        f.panels.emplace_back(frame::make_plot(
            "cracking, " + el(e) + (e == n.in_element ? " (band)" : " (outside)"), eps_label,
            "count",
            {{"inter-granular", colors::weak_bond, x, elements_sum(r, "broken_inter", one)},
             {"intra-granular", colors::strong_bond, x, elements_sum(r, "broken_intra", one)},
             {"fragments", colors::cohesionless, x, elements_sum(r, "fragments", one)},
             {"released", colors::arrow, x, elements_sum(r, "released", one)}}));
      }
    figs.push_back(std::move(f));
  }

  // Fig. 7 and 17 from the recorded VE snapshots: one inside, one outside
  // the band at each recorded strain nearest to the chosen ones.
  std::vector<double> targets;
  for (double e : eps) {
    double best = kNaN;
    for (const auto& sn : r.snapshots)
      if (!std::isfinite(best) || std::fabs(sn.target_eps11 - e / 100) < std::fabs(best - e / 100))
        best = sn.target_eps11;
    if (std::isfinite(best) && std::find(targets.begin(), targets.end(), best) == targets.end())
      targets.push_back(best);
  }
  Figure f7 = figure("fig07_ve.png",
                     "Fig. 7: VEs inside (left) and outside (right) the band, one row per strain: "
                     "force chains (width "
                     "~ normal force; red strong, "
                     "blue weak bond, green cohesionless), broken bonds as grey crosses",
                     2, 380, 380);
  Figure f17 = figure("fig17_fragments.png",
                      "Fig. 17: meso-grain fragments (one colour per fragment, stable across "
                      "strains), released grains white; inside (left) and outside (right) the band",
                      2, 380, 380);
  if (targets.empty()) {
    f7.skipped = f17.skipped =
        "no VE snapshots in " + r.dir + "/ve (set macro.output.ve_snapshots)";
  } else {
    for (double t : targets)
      for (bool in : {true, false}) {
        // The same VE at every strain where it was recorded (gauss "all",
        // bench/paper-runs.sh): the final band's most strained element,
        // resp. the least strained one — the band is not there yet at the
        // first strains. Otherwise a point inside (outside) that step's band.
        const analysis::SnapshotEntry* pick = nullptr;
        const int prefer = in ? n.in_element : n.out_element;
        for (const auto& sn : r.snapshots)
          if (sn.target_eps11 == t && sn.element - 1 == prefer && (!pick || sn.gp < pick->gp))
            pick = &sn;
        for (const auto& sn : r.snapshots)
          if (!pick && sn.target_eps11 == t && sn.in_band == in) pick = &sn;
        const std::string where = in ? "inside the band" : "outside the band";
        if (!pick) {
          f7.panels.emplace_back(
              message_panel("no snapshot " + where + fmt(" at e11 %.2f %%", 100 * t)));
          f17.panels.emplace_back(
              message_panel("no snapshot " + where + fmt(" at e11 %.2f %%", 100 * t)));
          continue;
        }
        const dem::VeState st = dem::load_snapshot(pick->file);
        const std::string point = el(pick->element - 1) + " gp" + std::to_string(pick->gp);
        const std::string title =
            point + (in ? " band " : " outside ") + fmt("%.2f %%", 100 * pick->eps11);
        frame::VeFrameOptions o;
        o.title = title;
        f7.note += (f7.note.empty() ? "Panels: " : "; ") + title;
        f7.panels.emplace_back(frame::build_ve_frame(st, o));
        o.fragment = analysis::fragment_identity(st);
        const analysis::FragmentCensus c = analysis::census(o.fragment, st.discs.cluster);
        o.title = point + ": " + std::to_string(c.fragments) + " fragments, " +
                  std::to_string(c.released) + " released";
        o.periodic_images = false;  // each fragment once
        frame::VeFrame v = frame::build_ve_frame(st, o);
        v.contacts.clear();  // the fragments' colours, unhidden
        f17.panels.emplace_back(std::move(v));
      }
  }
  f17.note = f7.note;
  figs.push_back(std::move(f7));
  figs.push_back(std::move(f17));
  std::sort(figs.begin(), figs.end(),
            [](const Figure& a, const Figure& b) { return a.file < b.file; });
  return figs;
}

}  // namespace femxdem::cli
