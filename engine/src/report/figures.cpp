// The figures and numbers of `femxdem report` as frame data (no GL here):
// femxdem/report/figures.hpp.
#include "femxdem/report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

#include "femxdem/analysis/element_series.hpp"
#include "femxdem/analysis/fragments.hpp"
#include "femxdem/dem/packing_io.hpp"
#include "femxdem/frame/analysis_views.hpp"

namespace femxdem::report {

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

using analysis::band_or;
using analysis::element_envelope;
using analysis::elements_envelope;
using analysis::elements_sum;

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

frame::Rgba report_palette(std::size_t k) {
  return palette(k);
}

std::string format_number(double v, const char* f) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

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
  n.band_fwhm = analysis::width_fwhm_at(r, last, n.band);
  n.band_eps11 = r.step_eps11[last];
  const std::vector<double> inv = r.element_mean("eps_invariant", last);
  n.in_element = static_cast<int>(std::max_element(inv.begin(), inv.end()) - inv.begin());
  n.out_element = static_cast<int>(std::min_element(inv.begin(), inv.end()) - inv.begin());
  const std::vector<int> band = band_or(n.band, n.in_element),
                         rest = analysis::outside_elements(r, band);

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

namespace {

const std::string kEpsLabel = "axial strain e11 [%]";

// What the figures of the main run share: its data and numbers, the chosen
// strains, which of its files are there, and the band elements.
struct FigureInput {
  FigureInput(const RunData& run, const RunNumbers& numbers, const std::vector<double>& strains)
      : r(run),
        n(numbers),
        eps(strains),
        gauss(n.has_gauss),
        mesh(gauss && !r.connectivity.empty() && !r.mesh_files.empty()),
        no_gauss(std::filesystem::exists(std::filesystem::path(r.dir) / "gauss.csv")
                     ? "gauss.csv in " + r.dir + " holds no rows (its header only)"
                     : "no gauss.csv in " + r.dir),
        no_mesh("no vtk/mesh_*.vtu files in " + r.dir),
        x(percent(r.step_eps11)),
        band(gauss ? band_or(n.band, n.in_element) : std::vector<int>{}) {}
  const RunData& r;
  const RunNumbers& n;
  const std::vector<double>& eps;       // [%]
  const bool gauss;                     // gauss.csv read
  const bool mesh;                      // and the mesh (vtk/mesh_*.vtu)
  const std::string no_gauss, no_mesh;  // why a figure needing them is skipped
  const std::vector<double> x;          // ε11 [%] of each output step
  const std::vector<int> band;          // the final band's elements (or the most strained one)
};

// Fig. 5: specimen response, every run overlaid.
Figure fig05_response(const std::vector<RunData>& runs, const std::vector<std::string>& labels) {
  Figure f = figure("fig05_response.png",
                    "Fig. 5: q/sigma3 and volumetric strain against e11 (every run)", 2);
  std::vector<PlotSeries> q, ev;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    q.push_back({labels[k], palette(k), percent(runs[k].eps11), runs[k].q_over_sigma3});
    ev.push_back({labels[k], palette(k), percent(runs[k].eps11), percent(runs[k].eps_v)});
  }
  f.panels.emplace_back(frame::make_plot("deviatoric stress", kEpsLabel, "q/sigma3", q));
  f.panels.emplace_back(
      frame::make_plot("volumetric strain (contraction > 0)", kEpsLabel, "e_v [%]", ev));
  return f;
}

// Fig. 6: strain-invariant maps at the chosen strains, band outlined.
Figure fig06_strain_invariant(const FigureInput& d) {
  const RunData& r = d.r;
  Figure f = figure("fig06_strain_invariant.png",
                    "Fig. 6: second strain invariant on the deformed mesh, shear band outlined",
                    static_cast<int>(d.eps.size()), 330, 520);
  if (!d.mesh) {
    f.skipped = d.gauss ? d.no_mesh : d.no_gauss;
    return f;
  }
  double hi = 0;
  for (double e : d.eps) {
    const auto& v = r.at("eps_invariant", r.step_at(e / 100));
    for (double x : v) hi = std::max(hi, 100 * x);
  }
  for (double e : d.eps) {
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
    f.panels.emplace_back(
        macro_view(r, s, field,
                   frame::band_outline(r.nodes(s), r.connectivity, b.elements, {255, 40, 40, 255}),
                   eps_title(r, e, s, reached)));
  }
  return f;
}

// Fig. 9: principal stress crosses on the mesh (last chosen strain), β field.
Figure fig09_principal_stress(const FigureInput& d) {
  const RunData& r = d.r;
  Figure f = figure("fig09_principal_stress.png",
                    "Fig. 9: principal stresses (red major, blue minor compression) over the "
                    "non-coaxiality angle beta",
                    1, 420, 620);
  if (!d.mesh) {
    f.skipped = d.gauss ? d.no_mesh : d.no_gauss;
    return f;
  }
  bool reached = false;
  const double e = d.eps.empty() ? 100 * r.step_eps11.back() : d.eps.back();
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
  for (auto& l :
       frame::band_outline(nodes, r.connectivity, analysis::band_at(r, s).elements, colors::ink, 2))
    over.push_back(l);
  std::vector<double> beta =
      r.has("beta_deg") ? r.at("beta_deg", s) : std::vector<double>(x.size(), 0.0);
  double m = 1;
  for (double b : beta) m = std::max(m, std::fabs(b));
  frame::MacroField field{
      "beta [deg]", frame::FieldLocation::Gauss, beta, frame::ColorMap::CoolWarm, true, -m, m};
  f.panels.emplace_back(
      macro_view(r, s, field, over, "principal stresses, " + eps_title(r, e, s, reached)));
  return f;
}

// Why Fig. 10 and 11 are skipped, or "" if gauss.csv has β.
std::string beta_missing(const FigureInput& d) {
  if (d.gauss && d.r.has("beta_deg")) return "";
  return d.gauss ? "gauss.csv has no beta_deg column" : d.no_gauss;
}

// Fig. 10: β of the element outside and inside the band.
Figure fig10_beta_in_out(const FigureInput& d) {
  Figure f = figure("fig10_beta_in_out.png",
                    "Fig. 10: non-coaxiality beta, element mean over its 4 Gauss points with "
                    "min/max envelopes, "
                    "outside and inside the band",
                    2);
  f.skipped = beta_missing(d);
  if (!f.skipped.empty()) return f;
  const RunNumbers& n = d.n;
  for (const auto& [e, where] :
       {std::pair{n.out_element, "outside the band"}, std::pair{n.in_element, "inside the band"}})
    f.panels.emplace_back(
        frame::make_plot("beta, " + el(e) + " (" + where + ")", kEpsLabel, "beta [deg]",
                         frame::envelope_series(d.x, element_envelope(d.r, "beta_deg", e), el(e),
                                                palette(e == n.in_element ? 1 : 2))));
  return f;
}

// Fig. 11: β of band elements and the band mean.
Figure fig11_beta_band(const FigureInput& d) {
  Figure f = figure("fig11_beta_band.png",
                    "Fig. 11: beta in the band elements (mean with min/max over the 4 Gauss "
                    "points) and over the band "
                    "(mean of the element means, min/max of the element means)",
                    3);
  f.skipped = beta_missing(d);
  if (!f.skipped.empty()) return f;
  const std::vector<int>& band = d.band;
  for (std::size_t k = 0; k < band.size() && k < 5; ++k)
    f.panels.emplace_back(
        frame::make_plot("beta, " + el(band[k]), kEpsLabel, "beta [deg]",
                         frame::envelope_series(d.x, element_envelope(d.r, "beta_deg", band[k]),
                                                el(band[k]), palette(1))));
  f.panels.emplace_back(frame::make_plot(
      "beta over the band (" + std::to_string(band.size()) + " elements)", kEpsLabel, "beta [deg]",
      frame::envelope_series(d.x, elements_envelope(d.r, "beta_deg", band), "band", palette(0))));
  return f;
}

// Fig. 12: void ratio, element mean ± std.
Figure fig12_void_ratio(const FigureInput& d) {
  Figure f = figure(
      "fig12_void_ratio.png",
      "Fig. 12: void ratio per element (mean of its 4 VEs, dashed: +/- one standard deviation)", 1,
      600, 420);
  if (!d.n.has_dem) {
    f.skipped = d.gauss ? "gauss.csv has no void_ratio column (not a DEM run)" : d.no_gauss;
    return f;
  }
  const RunNumbers& n = d.n;
  std::vector<PlotSeries> all;
  for (const auto& [e, k] : {std::pair{n.in_element, 1}, std::pair{n.out_element, 2}}) {
    Envelope v = element_envelope(d.r, "void_ratio", e);
    for (std::size_t s = 0; s < v.mean.size(); ++s) {
      v.min[s] = v.mean[s] - v.stdev[s];
      v.max[s] = v.mean[s] + v.stdev[s];
    }
    auto ser =
        frame::envelope_series(d.x, v, el(e) + (e == n.in_element ? " (band)" : " (outside)"),
                               palette(static_cast<std::size_t>(k)));
    ser[1].label = "+/- std";
    all.insert(all.end(), ser.begin(), ser.end());
  }
  f.panels.emplace_back(frame::make_plot("void ratio", kEpsLabel, "e", all));
  return f;
}

// Fig. 13: polar histograms, initial vs the chosen strains.
Figure fig13_fabric(const FigureInput& d) {
  const RunData& r = d.r;
  Figure f = figure("fig13_fabric.png",
                    "Fig. 13: contact-normal polar histograms (10 deg bins) at the first Gauss "
                    "point of the band element "
                    "(top) and the outside element (bottom); grey: initial",
                    static_cast<int>(d.eps.size()), 300, 320);
  if (!d.gauss) {
    f.skipped = d.no_gauss;
    return f;
  }
  if (r.fabric.empty()) {
    f.skipped = "no fabric.csv in " + r.dir + " (macro.output.fabric)";
    return f;
  }
  for (const auto& [e, k] : {std::pair{d.n.in_element, 1}, std::pair{d.n.out_element, 2}})
    for (double ep : d.eps) {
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
  return f;
}

// Fig. 14: contact status in % of the initial contacts.
Figure fig14_contacts(const FigureInput& d) {
  Figure f = figure("fig14_contacts.png",
                    "Fig. 14: contacts by status in % of the initial number of contacts (sum "
                    "over the element's 4 VEs)",
                    2);
  if (!d.n.has_dem) {
    f.skipped = d.gauss ? "gauss.csv has no contact columns (not a DEM run)" : d.no_gauss;
    return f;
  }
  const RunData& r = d.r;
  for (int e : {d.n.out_element, d.n.in_element}) {
    const std::vector<int> one{e};
    const auto c = analysis::contact_status_percent(
        elements_sum(r, "contacts", one), elements_sum(r, "strong_bonds", one),
        elements_sum(r, "weak_bonds", one), elements_sum(r, "unbonded", one));
    f.panels.emplace_back(
        frame::make_plot("contacts, " + el(e) + (e == d.n.in_element ? " (band)" : " (outside)"),
                         kEpsLabel, "% of initial contacts",
                         {{"total", colors::ink, d.x, c.total},
                          {"strong bonds", colors::strong_bond, d.x, c.strong},
                          {"weak bonds", colors::weak_bond, d.x, c.weak},
                          {"unbonded", colors::cohesionless, d.x, c.unbonded}}));
  }
  return f;
}

// Fig. 16 (counts): cracking and fragmentation over time.
Figure fig16_cracking(const FigureInput& d) {
  Figure f = figure("fig16_cracking.png",
                    "Fig. 16: broken bonds (inter-/intra-granular), meso-grain fragments and "
                    "released grains (sum over the "
                    "element's 4 VEs)",
                    2);
  if (!d.n.has_dem) {
    f.skipped = d.gauss ? "gauss.csv has no cracking columns (not a DEM run)" : d.no_gauss;
    return f;
  }
  const RunData& r = d.r;
  for (int e : {d.n.out_element, d.n.in_element}) {
    const std::vector<int> one{e};
    f.panels.emplace_back(frame::make_plot(
        "cracking, " + el(e) + (e == d.n.in_element ? " (band)" : " (outside)"), kEpsLabel, "count",
        {{"inter-granular", colors::weak_bond, d.x, elements_sum(r, "broken_inter", one)},
         {"intra-granular", colors::strong_bond, d.x, elements_sum(r, "broken_intra", one)},
         {"fragments", colors::cohesionless, d.x, elements_sum(r, "fragments", one)},
         {"released", colors::arrow, d.x, elements_sum(r, "released", one)}}));
  }
  return f;
}

// One panel of Fig. 7 and 17: the VE snapshot shown inside or outside the
// band at one recorded strain (none recorded there: pick is null).
struct ShownVe {
  double target = 0;  // the recorded strain (fraction)
  bool in = false;    // inside the band
  const analysis::SnapshotEntry* pick = nullptr;
  dem::VeState state;  // loaded from pick->file
  std::string point;   // "EL3 gp1"
  std::string title;   // Fig. 7's panel title, also listed in both notes
};

// Fig. 7 and 17 show the same snapshots: one inside, one outside the band
// at each recorded strain nearest to the chosen ones. Empty if the run
// recorded none.
std::vector<ShownVe> shown_ves(const FigureInput& d) {
  const RunData& r = d.r;
  std::vector<double> targets;
  for (double e : d.eps) {
    double best = kNaN;
    for (const auto& sn : r.snapshots)
      if (!std::isfinite(best) || std::fabs(sn.target_eps11 - e / 100) < std::fabs(best - e / 100))
        best = sn.target_eps11;
    if (std::isfinite(best) && std::find(targets.begin(), targets.end(), best) == targets.end())
      targets.push_back(best);
  }
  std::vector<ShownVe> shown;
  for (double t : targets)
    for (bool in : {true, false}) {
      ShownVe v;
      v.target = t;
      v.in = in;
      // The same VE at every strain where it was recorded (gauss "all",
      // bench/paper-runs.sh): the final band's most strained element,
      // resp. the least strained one — the band is not there yet at the
      // first strains. Otherwise a point inside (outside) that step's band.
      const int prefer = in ? d.n.in_element : d.n.out_element;
      for (const auto& sn : r.snapshots)
        if (sn.target_eps11 == t && sn.element - 1 == prefer && (!v.pick || sn.gp < v.pick->gp))
          v.pick = &sn;
      for (const auto& sn : r.snapshots)
        if (!v.pick && sn.target_eps11 == t && sn.in_band == in) v.pick = &sn;
      if (v.pick) {
        v.state = dem::load_snapshot(v.pick->file);
        v.point = el(v.pick->element - 1) + " gp" + std::to_string(v.pick->gp);
        v.title = v.point + (in ? " band " : " outside ") + fmt("%.2f %%", 100 * v.pick->eps11);
      }
      shown.push_back(std::move(v));
    }
  return shown;
}

std::string no_snapshots(const FigureInput& d) {
  return "no VE snapshots in " + d.r.dir + "/ve (set macro.output.ve_snapshots)";
}

PlotFrame no_snapshot_panel(const ShownVe& v) {
  const std::string where = v.in ? "inside the band" : "outside the band";
  return message_panel("no snapshot " + where + fmt(" at e11 %.2f %%", 100 * v.target));
}

// "Panels: A; B; …": which VEs Fig. 7 and 17 show.
std::string shown_note(const std::vector<ShownVe>& shown) {
  std::string note;
  for (const ShownVe& v : shown)
    if (v.pick) note += (note.empty() ? "Panels: " : "; ") + v.title;
  return note;
}

// Fig. 7 and 17: one panel per shown VE (made by `panel`), a "no snapshot"
// panel where a point has none, or the figure skipped when nothing is shown.
template <class MakePanel>
void fill_ve_panels(Figure& f, const FigureInput& d, const std::vector<ShownVe>& shown,
                    MakePanel&& panel) {
  if (shown.empty()) {
    f.skipped = no_snapshots(d);
    return;
  }
  for (const ShownVe& v : shown) {
    if (v.pick)
      f.panels.emplace_back(panel(v));
    else
      f.panels.emplace_back(no_snapshot_panel(v));
  }
  f.note = shown_note(shown);
}

// Fig. 7: the VEs' force chains and broken bonds.
Figure fig07_ve(const FigureInput& d, const std::vector<ShownVe>& shown) {
  Figure f = figure("fig07_ve.png",
                    "Fig. 7: VEs inside (left) and outside (right) the band, one row per strain: "
                    "force chains (width "
                    "~ normal force; red strong, "
                    "blue weak bond, green cohesionless), broken bonds as grey crosses",
                    2, 380, 380);
  fill_ve_panels(f, d, shown, [](const ShownVe& v) {
    frame::VeFrameOptions o;
    o.title = v.title;
    return frame::build_ve_frame(v.state, o);
  });
  return f;
}

// Fig. 17: the same VEs' meso-grain fragments.
Figure fig17_fragments(const FigureInput& d, const std::vector<ShownVe>& shown) {
  Figure f = figure("fig17_fragments.png",
                    "Fig. 17: meso-grain fragments (one colour per fragment, stable across "
                    "strains), released grains white; inside (left) and outside (right) the band",
                    2, 380, 380);
  fill_ve_panels(f, d, shown, [](const ShownVe& v) {
    frame::VeFrameOptions o;
    o.fragment = analysis::fragment_identity(v.state);
    const analysis::FragmentCensus c = analysis::census(o.fragment, v.state.discs.cluster);
    o.title = v.point + ": " + std::to_string(c.fragments) + " fragments, " +
              std::to_string(c.released) + " released";
    o.periodic_images = false;  // each fragment once
    frame::VeFrame ve = frame::build_ve_frame(v.state, o);
    ve.contacts.clear();  // the fragments' colours, unhidden
    return ve;
  });
  return f;
}

}  // namespace

std::vector<Figure> build_figures(const std::vector<RunData>& runs,
                                  const std::vector<std::string>& labels, const RunNumbers& n,
                                  const std::vector<double>& eps) {
  const FigureInput d(runs.front(), n, eps);
  std::vector<Figure> figs;
  figs.push_back(fig05_response(runs, labels));
  figs.push_back(fig06_strain_invariant(d));
  figs.push_back(fig09_principal_stress(d));
  figs.push_back(fig10_beta_in_out(d));
  figs.push_back(fig11_beta_band(d));
  figs.push_back(fig12_void_ratio(d));
  figs.push_back(fig13_fabric(d));
  figs.push_back(fig14_contacts(d));
  figs.push_back(fig16_cracking(d));
  const std::vector<ShownVe> shown = shown_ves(d);
  figs.push_back(fig07_ve(d, shown));
  figs.push_back(fig17_fragments(d, shown));
  // report.md lists them by file name, i.e. in the paper's order.
  std::sort(figs.begin(), figs.end(),
            [](const Figure& a, const Figure& b) { return a.file < b.file; });
  return figs;
}

}  // namespace femxdem::report
