// The study points of `femxdem-tradeoff`: the references and each knob
// varied around them (docs/speed-accuracy.md lists them with the results).
#include <cstdio>

#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/tradeoff.hpp"

namespace femxdem::tradeoff {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct Builder {
  Study& s;
  void ref(Level level, int seed) {
    s.points.push_back({level,
                        "reference",
                        "seed " + std::to_string(seed),
                        "ref s" + std::to_string(seed),
                        {"seed=" + std::to_string(seed)},
                        "",
                        true});
  }
  void knob(Level level, const std::string& key, double v, const std::string& label,
            std::vector<std::string> extra = {}) {
    std::vector<std::string> sets = {key + "=" + num(v)};
    for (auto& e : extra) sets.push_back(std::move(e));
    s.points.push_back({level, key, num(v), label, std::move(sets), "", false});
  }
  void preset(Level level, const std::string& name, std::vector<std::string> keep) {
    s.points.push_back({level, "preset", name, "preset " + name, std::move(keep), name, false});
  }
};

// A VE of n discs keeps the CGM2 meso-grain share: 12 grains of 15 per 400 discs.
std::vector<std::string> discs_sets(int n) {
  return {"bonds.clusters=" + std::to_string(std::max(1, n * 12 / 400))};
}

// The macro reference's problem (mesh, VE size, target) is kept when a
// preset's solver knobs are measured on it.
const std::vector<std::string> kMacroProblem = {"macro.nx=2",
                                                "macro.ny=4",
                                                "ve.discs=60",
                                                "bonds.clusters=3",
                                                "bonds.cluster_size=8",
                                                "bonds.max_weak_in_cluster=1",
                                                "macro.axial_strain_target=0.02"};

}  // namespace

Study make_study(Subset subset) {
  Study s;
  // Single VE: cgm2-ve as shipped (400 discs, dt factor 0.1, I = 0.001,
  // relaxation to equilibrium) to 6 %, no snapshots.
  s.ve_reference = {"test.snapshots=[]"};
  // Reduced macro problem: cgm2 physics (meso-grains, element 1 weakened),
  // 2 × 4 mesh, 60-disc VEs, to 2 % (past the peak near 1.1 %, into the
  // softening: a run to 1 % peaks at its last step), with solver settings
  // finer than the teaching preset's. Every step converged, as in every
  // shipped scene (docs/solver.md): a knob whose run cannot converge fails
  // and says so, instead of being measured on steps out of balance.
  s.macro_reference = kMacroProblem;
  for (const char* kv :
       {"driver.inertial_number=0.005", "driver.fixed_relax_steps=400",
        "driver.max_relax_steps=3000", "macro.load_step=0.0005", "macro.newton.tol_force=0.01",
        "macro.newton.tol_disp=0.05", "macro.newton.max_iterations=30", "macro.newton.max_cuts=3",
        "macro.newton.accept_unconverged=false", "macro.newton.max_correction_ratio=0.5",
        "macro.tangent.operator=\"cto_aeo\"", "macro.tangent.epsilon=0.0001"})
    s.macro_reference.push_back(kv);
  Builder b{s};
  const Level V = Level::ve, M = Level::macro;

  if (subset == Subset::smoke) {
    // Seconds: a 40-disc VE to 0.2 %, a 1 × 2 mesh of 20-disc VEs, one step.
    s.ve_reference = {"test.snapshots=[]",       "ve.discs=40",
                      "bonds.clusters=1",        "bonds.cluster_size=8",
                      "test.axial_strain=0.002", "test.strain_increment=0.0005"};
    s.macro_reference = {"macro.nx=1",
                         "macro.ny=2",
                         "ve.discs=20",
                         "bonds.clusters=1",
                         "bonds.cluster_size=5",
                         "bonds.max_weak_in_cluster=0",
                         "macro.axial_strain_target=0.0005",
                         "macro.load_step=0.0005",
                         "driver.fixed_relax_steps=100",
                         "driver.inertial_number=0.005",
                         "macro.newton.accept_unconverged=true",
                         "macro.newton.max_cuts=1",
                         "macro.newton.max_iterations=4",
                         "macro.weak_element=1"};
    b.ref(V, 1);
    b.knob(V, "dem.time_step_factor", 0.3, "dt 0.3");
    b.ref(M, 1);
    b.knob(M, "macro.tangent.operator", 0, "elastic", {});
    s.points.back().sets = {"macro.tangent.operator=\"elastic\""};
    s.points.back().value = "elastic";
    return s;
  }

  const bool full = subset == Subset::full;
  // --- single VE ---------------------------------------------------------
  for (int seed = 1; seed <= (full ? 5 : 3); ++seed) b.ref(V, seed);
  for (int n : full ? std::vector<int>{100, 200, 800} : std::vector<int>{100, 200})
    b.knob(V, "ve.discs", n, "n" + std::to_string(n), discs_sets(n));
  for (int k : full ? std::vector<int>{100, 200, 500, 1000} : std::vector<int>{200})
    b.knob(V, "driver.fixed_relax_steps", k, "fix" + std::to_string(k));
  for (double f : full ? std::vector<double>{0.2, 5, 20} : std::vector<double>{5}) {
    b.knob(V, "driver.max_unbalanced", 0.01 * f, "tol x" + num(f),
           {"driver.max_stress_change=" + num(0.001 * f)});
  }
  for (double f : full ? std::vector<double>{0.05, 0.2, 0.4, 0.7} : std::vector<double>{0.4})
    b.knob(V, "dem.time_step_factor", f, "dt " + num(f));
  for (double i :
       full ? std::vector<double>{0.0005, 0.002, 0.005, 0.02} : std::vector<double>{0.005})
    b.knob(V, "driver.inertial_number", i, "I " + num(i));
  // With the inertial-number control the density only rescales time: the
  // same result at the same cost (a check of the claim in docs/scenes.md).
  if (full) b.knob(V, "dem.density", 26500, "rho x10");
  for (const auto& p : preset_names()) b.preset(V, p, {});

  // --- reduced macro problem ---------------------------------------------
  // 60-disc VEs scatter (one seed's peak 17 % above another's): several
  // seeds, so that err/scatter exists for the macro knobs too.
  for (int seed = 1; seed <= (full ? 3 : 2); ++seed) b.ref(M, seed);
  for (double h :
       full ? std::vector<double>{0.00025, 0.001, 0.002, 0.005} : std::vector<double>{0.001})
    b.knob(M, "macro.load_step", h, "step " + num(h));
  b.knob(M, "macro.newton.tol_force", 0.02, "tol loose", {"macro.newton.tol_disp=0.1"});
  if (full) b.knob(M, "macro.newton.tol_force", 0.003, "tol tight", {"macro.newton.tol_disp=0.01"});
  for (const char* op : {"aeo", "elastic"}) {
    b.knob(M, "macro.tangent.operator", 0, op);
    s.points.back().sets = {std::string("macro.tangent.operator=\"") + op + "\""};
    s.points.back().value = op;
  }
  if (full)
    for (double e : {1e-5, 1e-3}) b.knob(M, "macro.tangent.epsilon", e, "eps " + num(e));
  b.knob(M, "macro.nx", 1, "mesh 1x2", {"macro.ny=2"});
  if (full) b.knob(M, "macro.nx", 3, "mesh 3x6", {"macro.ny=6"});
  b.knob(M, "ve.discs", 30, "VE 30", {"bonds.clusters=2", "bonds.cluster_size=6"});
  if (full) b.knob(M, "ve.discs", 120, "VE 120", {"bonds.clusters=4", "bonds.cluster_size=12"});
  if (full) {
    // The VE driver's relaxation (docs/speed-accuracy.md).
    b.knob(M, "driver.average_last_steps", 100, "avg 100");
    for (int k : {200, 800}) b.knob(M, "driver.fixed_relax_steps", k, "fix" + std::to_string(k));
    // The presets' solver knobs (load step, Newton, tangent, relaxation) on
    // the reduced problem: its mesh, VE size and target are kept.
    for (const auto& p : preset_names()) b.preset(M, p, kMacroProblem);
  }
  return s;
}

LoadedScene point_scene(const Study& study, const Point& p) {
  LoadedScene s = load_scene(p.level == Level::ve ? study.ve_scene : study.macro_scene);
  for (const auto& kv : p.level == Level::ve ? study.ve_reference : study.macro_reference)
    apply_override(s.json, kv);
  if (!p.preset.empty()) apply_preset(s.json, p.preset);
  for (const auto& kv : p.sets) apply_override(s.json, kv);
  return s;
}

}  // namespace femxdem::tradeoff
