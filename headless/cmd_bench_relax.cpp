// `femxdem bench relax`: how far from its equilibrium a VE call's stress is,
// against how long it relaxes and when it stops. A VE is driven along the
// single-VE biaxial path of a preset; at chosen strains (before, at and after
// its peak) one macro-step-sized increment is applied from the same state
// with each relaxation rule, and its stress is compared with the same
// increment relaxed to a tight rest (the reference). Over several packings;
// the reference's own precision is shown by a tighter twin. This is the
// measurement the presets' relaxation rule is chosen from
// (docs/performance.md, "Relaxation: a count or rest").
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "femxdem/dem/biaxial.hpp"
#include "femxdem/dem/driver.hpp"
#include "femxdem/error.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "scene_input.hpp"

namespace femxdem::cli {
namespace {

struct BenchRelaxOptions {
  std::string preset = "teaching";
  int packings = 3;
  double load_step = 2e-3;
  std::vector<double> strains{0.002, 0.006, 0.015, 0.03};
  double reference_unbalanced = 1e-4;
  double path_strain = 0;  // > 0: also whole single-VE biaxial paths to this strain
};

// One relaxation rule: a fixed count, or rest at an unbalanced-force ratio
// (with |Δσ|/σ3 between checks under a tenth of it), capped.
struct Rule {
  std::string name;
  int fixed = 0;
  double unbalanced = 0;
};

dem::DriverSettings with_rule(dem::DriverSettings d, const Rule& r) {
  d.fixed_relax_steps = r.fixed;
  d.average_last_steps = 0;
  if (r.fixed == 0) {
    d.max_unbalanced = r.unbalanced;
    d.max_stress_change = r.unbalanced / 10;
    d.max_relax_steps = std::max(d.max_relax_steps, 20000);
  }
  return d;
}

// Kinetic energy of the fluctuating motion over the elastic energy stored in
// the contacts: a second scale-free measure of rest, reported beside the
// unbalanced-force ratio.
double kinetic_ratio(const dem::VeModel& model, const dem::VeState& st) {
  double kinetic = 0, elastic = 0;
  const dem::DiscArrays& d = st.discs;
  for (std::size_t i = 0; i < d.size(); ++i) {
    kinetic += 0.5 * (d.vx[i] * d.vx[i] + d.vy[i] * d.vy[i]) / d.inv_mass[i] +
               0.5 * d.omega[i] * d.omega[i] / d.inv_inertia[i];
  }
  const dem::ContactArrays& c = st.contacts;
  const dem::ContactParams& p = model.contact;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.active[k]) continue;
    elastic += 0.5 * c.fn[k] * c.fn[k] / p.kn + 0.5 * c.ft[k] * c.ft[k] / p.kt;
    if (p.kr > 0) elastic += 0.5 * c.m[k] * c.m[k] / p.kr;
  }
  return elastic > 0 ? kinetic / elastic : 0.0;
}

// The preset's CGM2 VE prepared from packing (seed) p.
struct PackingVe {
  VeScene scene;
  dem::VeState prepared;
  dem::VeModel model;
};
PackingVe packing_ve(const std::string& preset, int p) {
  LoadedScene loaded = load_scene_with_overrides("cgm2-ve", {}, preset);
  loaded.json["seed"] = p;
  PackingVe ve{parse_ve_scene(loaded), {}, {}};
  ve.prepared = make_ve_state(ve.scene);
  ve.model = dem::make_ve_model(ve.scene.dem, ve.prepared.discs);
  return ve;
}

struct Sample {
  double error = 0;  // max |σ − σ_ref| / σ3
  double steps = 0;  // DEM steps of the call (ramp + relaxation)
  double capped = 0;
  double unbalanced = 0, kinetic = 0;  // at the end of the call
};

struct Tally {
  std::vector<Sample> s;
  double mean(double Sample::*f) const {
    double m = 0;
    for (const Sample& x : s) m += x.*f;
    return s.empty() ? 0 : m / static_cast<double>(s.size());
  }
  double max(double Sample::*f) const {
    double m = 0;
    for (const Sample& x : s) m = std::max(m, x.*f);
    return m;
  }
};

// The whole path: the single-VE biaxial test to o.path_strain in increments
// of load_step (one VE call per macro step, as a Gauss point gets), once per
// rule, against the reference rule and its tighter twin (the floor: two
// converged answers of a chaotic VE part by that much).
void path_study(const BenchRelaxOptions& o, const std::vector<Rule>& rules, const Rule& twin) {
  std::vector<Rule> all{{"reference", 0, o.reference_unbalanced}, twin};
  for (const Rule& r : rules) all.push_back(r);
  struct PathTally {
    double steps = 0, pre = 0, post = 0, peak = 0, end = 0;
    double pre_max = 0, post_max = 0;
  };
  std::vector<PathTally> t(all.size());
  for (int p = 1; p <= o.packings; ++p) {
    const PackingVe ve = packing_ve(o.preset, p);
    const VeScene& scene = ve.scene;
    const dem::VeState& prepared = ve.prepared;
    const dem::VeModel& model = ve.model;
    std::fprintf(stderr, "bench relax: paths of packing %d of %d\n", p, o.packings);
    std::vector<std::vector<double>> q(all.size());
    std::vector<double> steps(all.size(), 0);
    for (std::size_t r = 0; r < all.size(); ++r) {
      dem::BiaxialSettings test;
      test.axial_strain = o.path_strain;
      test.strain_increment = o.load_step;
      test.output_every = 1;
      dem::BiaxialCallbacks cb;
      cb.row = [&](const dem::BiaxialRow& row) {
        q[r].push_back(row.q_over_sigma3);
        steps[r] += static_cast<double>(row.dem_steps);
      };
      dem::VeState st = prepared;
      dem::run_ve_biaxial(model, st, with_rule(scene.driver, all[r]), test, cb);
    }
    // The reference's peak splits the path into before and after it.
    const std::vector<double>& ref = q[0];
    const auto peak_at =
        static_cast<std::size_t>(std::max_element(ref.begin(), ref.end()) - ref.begin());
    for (std::size_t r = 0; r < all.size(); ++r) {
      const std::size_t n = std::min(ref.size(), q[r].size());
      double pre = 0, post = 0, pre_max = 0, post_max = 0;
      std::size_t npre = 0, npost = 0;
      for (std::size_t k = 1; k < n; ++k) {
        const double d = std::fabs(q[r][k] - ref[k]);
        if (k <= peak_at) {
          pre += d;
          pre_max = std::max(pre_max, d);
          ++npre;
        } else {
          post += d;
          post_max = std::max(post_max, d);
          ++npost;
        }
      }
      PathTally& x = t[r];
      x.steps += steps[r] / o.packings;
      x.pre += (npre ? pre / npre : 0) / o.packings;
      x.post += (npost ? post / npost : 0) / o.packings;
      x.pre_max = std::max(x.pre_max, pre_max);
      x.post_max = std::max(x.post_max, post_max);
      x.peak += *std::max_element(q[r].begin(), q[r].end()) / o.packings;
      x.end += q[r].back() / o.packings;
    }
  }
  std::printf("\n## Whole paths: single-VE biaxial to %.1f %% in increments of %g, %d packings\n",
              100 * o.path_strain, o.load_step, o.packings);
  std::printf(
      "|q - q_ref|/sigma3 per increment, mean over the path before / after the reference's "
      "peak (max over packings and increments); peak and final q/sigma3 are means\n");
  std::printf(
      "| rule | DEM steps per path | before peak | after peak | peak q/sigma3 | q/sigma3 at "
      "end |\n|---|---|---|---|---|---|\n");
  for (std::size_t r = 0; r < all.size(); ++r) {
    const PathTally& x = t[r];
    std::printf("| %s | %.0f | %.3f (%.3f) | %.3f (%.3f) | %.3f | %.3f |\n", all[r].name.c_str(),
                x.steps, x.pre, x.pre_max, x.post, x.post_max, x.peak, x.end);
  }
}

int bench_relax_command(BenchRelaxOptions o) {
  std::vector<Rule> rules;
  for (int n : {100, 200, 400, 1000, 2000, 4000})
    rules.push_back({"fixed " + std::to_string(n), n, 0});
  for (double u : {3e-2, 1e-2, 3e-3, 1e-3}) {
    char name[64];
    std::snprintf(name, sizeof name, "rest %.0e", u);
    rules.push_back({name, 0, u});
  }
  const Rule tighter{"reference twin", 0, o.reference_unbalanced / 3};
  std::sort(o.strains.begin(), o.strains.end());

  // tallies[strain index][rule index]; the last rule index is the twin.
  std::vector<std::vector<Tally>> tallies(o.strains.size(), std::vector<Tally>(rules.size() + 1));
  std::vector<Tally> reference(o.strains.size());
  std::string shape;
  for (int p = 1; p <= o.packings; ++p) {
    const PackingVe ve = packing_ve(o.preset, p);
    const VeScene& scene = ve.scene;
    const dem::VeState& prepared = ve.prepared;
    const dem::VeModel& model = ve.model;
    if (shape.empty()) {
      char text[200];
      std::snprintf(text, sizeof text, "%d discs, I = %g, the preset's relaxation %d fixed steps",
                    scene.packing.discs, scene.driver.inertial_number,
                    scene.driver.fixed_relax_steps);
      shape = text;
    }
    std::fprintf(stderr, "bench relax: packing %d of %d (%d discs)\n", p, o.packings,
                 scene.packing.discs);
    // The path: the preset's own VE calls, axial steps of load_step / 5.
    dem::BiaxialSettings test;
    test.axial_strain = o.strains.back() + 1e-9;
    test.strain_increment = o.load_step / 5;
    test.output_every = 1000000;
    test.snapshot_strains = o.strains;
    std::map<double, dem::VeState> states;
    dem::BiaxialCallbacks cb;
    cb.snapshot = [&](double eps, const dem::VeState& st) { states.emplace(eps, st); };
    dem::VeState path = prepared;
    dem::run_ve_biaxial(model, path, scene.driver, test, cb);

    const dem::DriverSettings ref_driver =
        with_rule(scene.driver, Rule{"reference", 0, o.reference_unbalanced});
    Mat2 dF = Mat2::Zero();
    dF(0, 0) = 0.5 * o.load_step;  // lateral: what a dilatant Gauss point sees
    dF(1, 1) = -o.load_step;       // axial compression
    std::size_t si = 0;
    for (const auto& [eps, state] : states) {
      if (si >= o.strains.size()) break;
      dem::VeWorkspace ws;
      dem::VeState ref = state;
      const dem::IncrementReport rr = dem::apply_increment(model, ref, ws, dF, ref_driver);
      reference[si].s.push_back(Sample{0, double(rr.ramp_steps + rr.relax_steps),
                                       rr.capped ? 1.0 : 0.0, rr.unbalanced,
                                       kinetic_ratio(model, ref)});
      for (std::size_t r = 0; r <= rules.size(); ++r) {
        const Rule& rule = r < rules.size() ? rules[r] : tighter;
        dem::VeState st = state;
        const dem::IncrementReport rep =
            dem::apply_increment(model, st, ws, dF, with_rule(scene.driver, rule));
        const double err = (st.stress - ref.stress).cwiseAbs().maxCoeff() / model.sigma3;
        tallies[si][r].s.push_back(Sample{err, double(rep.ramp_steps + rep.relax_steps),
                                          rep.capped ? 1.0 : 0.0, rep.unbalanced,
                                          kinetic_ratio(model, st)});
      }
      ++si;
    }
  }

  std::printf("# bench relax: preset %s (%s), %d packings, increment diag(%g, %g)\n",
              o.preset.c_str(), shape.c_str(), o.packings, 0.5 * o.load_step, -o.load_step);
  std::printf("# reference: relaxed until unbalanced <= %g and |dsigma|/sigma3 <= %g per check\n",
              o.reference_unbalanced, o.reference_unbalanced / 10);
  std::printf(
      "# error: max |sigma - sigma_ref| / sigma3 over components; mean (max) over packings\n");
  for (std::size_t si = 0; si < o.strains.size(); ++si) {
    std::printf(
        "\n## at eps_axial = %.2f %% (reference: %.0f DEM steps, unbalanced %.1e, "
        "kinetic/elastic %.1e)\n",
        100 * o.strains[si], reference[si].mean(&Sample::steps),
        reference[si].mean(&Sample::unbalanced), reference[si].mean(&Sample::kinetic));
    std::printf(
        "| rule | error mean | error max | DEM steps | not at rest | unbalanced | "
        "kinetic/elastic |\n|---|---|---|---|---|---|---|\n");
    for (std::size_t r = 0; r <= rules.size(); ++r) {
      const Tally& t = tallies[si][r];
      std::printf("| %s | %.2e | %.2e | %.0f | %.0f %% | %.1e | %.1e |\n",
                  (r < rules.size() ? rules[r] : tighter).name.c_str(), t.mean(&Sample::error),
                  t.max(&Sample::error), t.mean(&Sample::steps), 100 * t.mean(&Sample::capped),
                  t.mean(&Sample::unbalanced), t.mean(&Sample::kinetic));
    }
  }
  if (o.path_strain > 0) {
    std::vector<Rule> path_rules;
    for (const Rule& r : rules)
      if (r.fixed == 0 || r.fixed == 400 || r.fixed == 1000 || r.fixed == 2000)
        path_rules.push_back(r);
    path_study(o, path_rules, tighter);
  }
  return 0;
}

}  // namespace

Command add_bench_relax_command(CLI::App& bench) {
  auto o = std::make_shared<BenchRelaxOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "relax",
      "Stress error of a VE call against its relaxation rule (count or rest), over packings");
  cmd->add_option("--preset", o->preset, "Preset whose VE and driver are measured (teaching)");
  cmd->add_option("--packings", o->packings, "Packings (seeds 1..N)")->check(CLI::Range(1, 1000));
  cmd->add_option("--load-step", o->load_step, "Axial strain of the increment (2e-3)")
      ->check(CLI::Range(1e-6, 0.05));
  cmd->add_option("--strains", o->strains, "Axial strains of the VE states measured")
      ->delimiter(',')
      ->check(CLI::Range(1e-5, 0.2));
  cmd->add_option("--reference-unbalanced", o->reference_unbalanced,
                  "Unbalanced-force ratio of the reference rest (1e-4)")
      ->check(CLI::Range(1e-7, 1e-2));
  cmd->add_option("--path-strain", o->path_strain,
                  "Also run whole single-VE paths to this axial strain with each rule (0: not)")
      ->check(CLI::Range(0.0, 0.2));
  return {cmd, [o] { return bench_relax_command(*o); }};
}

}  // namespace femxdem::cli
