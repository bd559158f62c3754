#include "report_ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "femxdem/analysis/ensemble.hpp"
#include "femxdem/analysis/run_data.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"

namespace femxdem::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json read_scene(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "scene.json");
  if (!in) return json::object();
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(dir + "/scene.json: not JSON (" + e.what() + ")");
  }
}

// The name of a group: what its members' labels share, without the seed's
// suffix ("cgm2-standard-s1", "cgm2-standard-s2" → "cgm2-standard").
std::string group_name(const std::vector<std::string>& labels) {
  std::string p = labels.front();
  for (const auto& l : labels) {
    std::size_t k = 0;
    while (k < p.size() && k < l.size() && p[k] == l[k]) ++k;
    p.resize(k);
  }
  if (labels.size() > 1) {
    while (!p.empty() && std::isdigit(static_cast<unsigned char>(p.back()))) p.pop_back();
    for (const char* tail : {"seed", "s"})
      if (p.size() > std::string(tail).size() + 1 && p.ends_with(std::string("-") + tail))
        p.resize(p.size() - std::string(tail).size());
    while (!p.empty() && (p.back() == '-' || p.back() == '_' || p.back() == ' ')) p.pop_back();
  }
  return p.empty() ? labels.front() : p;
}

std::string num(double v, const char* f = "%.3g") {
  return format_number(v, f);
}

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// Groups in the order of their first member; each with its members' indices.
std::vector<std::pair<std::string, std::vector<std::size_t>>> groups_of(
    const std::vector<ReportedRun>& reported) {
  std::vector<std::pair<std::string, std::vector<std::size_t>>> g;
  for (std::size_t k = 0; k < reported.size(); ++k) {
    auto it = std::find_if(g.begin(), g.end(),
                           [&](const auto& x) { return x.first == reported[k].group; });
    if (it == g.end()) {
      g.push_back({reported[k].group, {}});
      it = g.end() - 1;
    }
    it->second.push_back(k);
  }
  return g;
}

}  // namespace

std::vector<ReportedRun> reported_runs(const std::vector<analysis::RunData>& runs,
                                       const std::vector<std::string>& labels) {
  std::vector<ReportedRun> out(runs.size());
  std::vector<std::string> keys(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    json scene = read_scene(runs[k].dir);
    ReportedRun& r = out[k];
    r.label = labels[k];
    r.layout = scene.value("/bonds/layout"_json_pointer, std::string());
    r.preset = scene.value("preset", std::string());
    r.seed =
        scene.contains("seed") && scene["seed"].is_number() ? scene["seed"].get<double>() : kNaN;
    const int weak = scene.value("/macro/weak_element"_json_pointer, 0);
    r.observables = analysis::run_observables(runs[k], weak - 1);
    // Same case: the same resolved scene but for the packing seed (the
    // description and outputs do not change the physics).
    for (const char* k2 : {"seed", "description"}) scene.erase(k2);
    if (scene.contains("macro") && scene["macro"].is_object()) scene["macro"].erase("output");
    keys[k] = scene.empty() ? "run:" + labels[k] : scene.dump();
  }
  std::map<std::string, std::vector<std::string>> members;
  for (std::size_t k = 0; k < runs.size(); ++k) members[keys[k]].push_back(labels[k]);
  for (std::size_t k = 0; k < runs.size(); ++k) out[k].group = group_name(members[keys[k]]);
  return out;
}

void write_observables_json(const fs::path& path, const std::vector<analysis::RunData>& runs,
                            const std::vector<ReportedRun>& reported) {
  json j;
  j["what"] =
      "femxdem report: the paper's observations measured on each run (docs/fidelity.md, "
      "analysis/observables.hpp); null where a run cannot give one";
  json defs = json::object(), list = json::array();
  for (std::size_t k = 0; k < reported.size(); ++k) {
    const ReportedRun& r = reported[k];
    json o = json::object();
    for (const auto& x : r.observables) {
      o[x.key] = number(x.value);
      defs[x.key] = {{"unit", x.unit}, {"what", x.what}};
    }
    json curve = {
        {"eps11", json::array()}, {"q_over_sigma3", json::array()}, {"eps_v", json::array()}};
    for (std::size_t i = 0; i < runs[k].eps11.size(); ++i) {
      curve["eps11"].push_back(number(runs[k].eps11[i]));
      curve["q_over_sigma3"].push_back(number(runs[k].q_over_sigma3[i]));
      curve["eps_v"].push_back(number(i < runs[k].eps_v.size() ? runs[k].eps_v[i] : kNaN));
    }
    // The band at the end as element numbers (1-based, as in report.md), so
    // that a table over runs (bench/triggers.py) can say where each band runs.
    json band = nullptr;
    const analysis::RunData& d = runs[k];
    if (!d.steps.empty() && d.has("eps_invariant") && d.elements > 0) {
      const analysis::Band b = analysis::band_at(d, d.steps.size() - 1);
      auto one_based = [](const std::vector<int>& v) {
        json a = json::array();
        for (int e : v) a.push_back(e + 1);
        return a;
      };
      band = {{"eps11_pct", number(d.step_eps11.empty() ? kNaN : 100 * d.step_eps11.back())},
              {"elements", one_based(b.elements)},
              {"main_segment", one_based(b.segment)}};
    }
    list.push_back({{"label", r.label},
                    {"dir", runs[k].dir},
                    {"group", r.group},
                    {"layout", r.layout},
                    {"preset", r.preset},
                    {"seed", number(r.seed)},
                    {"observables", o},
                    {"band_at_end", band},
                    {"curve", curve}});
  }
  j["definitions"] = defs;
  j["runs"] = list;
  AtomicFile f(path.string());
  f.stream() << j.dump(1) << '\n';
  f.commit();
}

bool has_ensembles(const std::vector<ReportedRun>& reported) {
  for (const auto& g : groups_of(reported))
    if (g.second.size() > 1) return true;
  return false;
}

std::string ensemble_markdown(const std::vector<ReportedRun>& reported) {
  const auto groups = groups_of(reported);
  std::ostringstream md;
  md << "\n## Ensembles (runs that differ only in their packing seed)\n\n";
  for (const auto& [name, idx] : groups) {
    md << "- **" << name << "**: " << idx.size() << " run" << (idx.size() > 1 ? "s" : "") << " (";
    for (std::size_t i = 0; i < idx.size(); ++i)
      md << (i ? ", " : "") << reported[idx[i]].label << " seed "
         << num(reported[idx[i]].seed, "%g");
    md << ")\n";
  }
  md << "\nEach cell: mean ± sample std (number of runs that give it); definitions in "
        "observables.json and docs/fidelity.md.\n\n| observable | unit |";
  for (const auto& g : groups) md << ' ' << g.first << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < groups.size(); ++i) md << "---|";
  md << '\n';
  // Rows in the order of the first run that has them.
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& r : reported)
    for (const auto& o : r.observables)
      if (std::none_of(keys.begin(), keys.end(), [&](const auto& x) { return x.first == o.key; }))
        keys.push_back({o.key, o.unit});
  for (const auto& [key, unit] : keys) {
    md << "| " << key << " | " << unit << " |";
    for (const auto& g : groups) {
      std::vector<double> v;
      for (std::size_t i : g.second)
        for (const auto& o : reported[i].observables)
          if (o.key == key) v.push_back(o.value);
      const analysis::Summary s = analysis::summarize(v);
      md << ' ' << num(s.mean) << (s.n > 1 ? " ± " + num(s.stdev) : std::string()) << " (" << s.n
         << ") |";
    }
    md << '\n';
  }
  return md.str();
}

Figure ensemble_figure(const std::vector<analysis::RunData>& runs,
                       const std::vector<ReportedRun>& reported) {
  Figure f;
  f.file = "ensemble_response.png";
  f.caption = "Ensembles: mean q/sigma3 and e_v against e11, +/- 1 std dashed";
  f.cols = 2;
  std::vector<frame::PlotSeries> q, ev;
  std::size_t colour = 0;
  for (const auto& [name, idx] : groups_of(reported)) {
    if (idx.size() < 2) continue;
    std::vector<std::vector<double>> xs, qs, vs;
    double end = 0, step = 1e-3;
    for (std::size_t i : idx) {
      xs.push_back(runs[i].eps11);
      qs.push_back(runs[i].q_over_sigma3);
      vs.push_back(runs[i].eps_v);
      if (!runs[i].eps11.empty()) end = std::max(end, runs[i].eps11.back());
    }
    if (runs[idx[0]].eps11.size() > 1)
      step = std::max(1e-5, runs[idx[0]].eps11[1] - runs[idx[0]].eps11[0]);
    std::vector<double> grid;
    for (double e = 0; e <= end + 1e-12; e += step) grid.push_back(e);
    const frame::Rgba c = report_palette(colour++);
    auto add = [&](std::vector<frame::PlotSeries>& out, const analysis::MeanCurve& m,
                   double scale) {
      std::vector<double> x, mean, lo, hi;
      for (std::size_t k = 0; k < m.x.size(); ++k) {
        x.push_back(100 * m.x[k]);
        mean.push_back(scale * m.mean[k]);
        lo.push_back(scale * (m.mean[k] - m.stdev[k]));
        hi.push_back(scale * (m.mean[k] + m.stdev[k]));
      }
      out.push_back({name + " (" + std::to_string(idx.size()) + " seeds)", c, x, mean});
      frame::PlotSeries l{"", c, x, lo}, h{"", c, x, hi};
      l.dash_px = h.dash_px = 5;
      l.width_px = h.width_px = 1;
      out.push_back(l);
      out.push_back(h);
    };
    add(q, analysis::mean_curve(xs, qs, grid), 1.0);
    add(ev, analysis::mean_curve(xs, vs, grid), 100.0);
  }
  f.panels.emplace_back(
      frame::make_plot("deviatoric stress", "axial strain e11 [%]", "q/sigma3", q));
  f.panels.emplace_back(frame::make_plot("volumetric strain (contraction > 0)",
                                         "axial strain e11 [%]", "e_v [%]", ev));
  return f;
}

}  // namespace femxdem::cli
