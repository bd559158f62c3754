// `femxdem bench floor`: the noise floor of a Volume Element's answer, the
// part of its stress that no Newton iteration can remove (docs/solver.md).
//
// A single-VE biaxial test of the scene is run to each strain of --eps; from
// that committed VE the bench asks for the stress after a macro-like
// increment ΔF (axial −step, lateral +0.4·step, as a Gauss point of the
// biaxial test sees it) and after ΔF ± δ, δ of relative size --eta in a
// random direction. The noise is the symmetric second difference
// |σ(ΔF + δ) + σ(ΔF − δ) − 2σ(ΔF)| / 2: the smooth (linear) response to δ
// cancels, what is left is what a smooth function does not do (O(δ²) plus
// the jumps of contacts that slide or bonds that break on one side only).
// η of a late Newton correction is 1e-2–1e-1 (UNORM/DNORM); 1e-6 is far
// below any physical scale. Two ways to answer:
//   restart   every evaluation re-runs the whole increment from the
//             committed VE (trial_start "committed", the paper's);
//   continue  the VE after ΔF (the last iterate) takes a further correction
//             c = --correction·ΔF, c ± δ (trial_start "last_iterate").
// A macro scene (kind fem-biaxial) is run with its own solver to each strain
// of --eps and measured the same two ways on the whole mesh, the second
// difference of the residual at the last step's increment du (restart) or at
// a correction of it (continue) with δ = η·|du| on the free DOFs, as
// FNORM/RNORM: the floor under which Newton's force ratio cannot go.
// Single-VE scenes: reported per strain, relative to σ3 (max over the 11,
// 22, 12 components): the increment's own stress change, the restart and
// continue noise (RMS and largest over --samples directions), the drift of
// the iterate under a zero correction (further relaxation), and how many
// relaxations were capped.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>

#include "commands.hpp"
#include "femxdem/coupling/dem_material.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/assembly.hpp"
#include "femxdem/fem/kinematics.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/kind.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "scene_input.hpp"

namespace femxdem::cli {
namespace {

double stress_distance(const Mat2& a, const Mat2& b, double sigma3) {
  const Mat2 d = 0.5 * ((a - b) + (a - b).transpose());
  return d.cwiseAbs().maxCoeff() / sigma3;
}

// A unit-norm 2×2 direction from the generator's raw output (the standard
// distributions are not the same across library versions; raw mt19937 is).
Mat2 random_direction(std::mt19937_64& g) {
  Mat2 r;
  for (int k = 0; k < 4; ++k) r(k / 2, k % 2) = static_cast<double>(g() >> 11) * 0x1.0p-53 * 2 - 1;
  return r / r.norm();
}

struct Answer {
  Mat2 stress = Mat2::Zero();
  bool capped = false;
};

Answer answer(const dem::VeModel& model, dem::VeState st, const Mat2& dF,
              const dem::DriverSettings& d, dem::VeState* end = nullptr) {
  dem::VeWorkspace ws;
  const dem::IncrementReport rep = dem::apply_increment(model, st, ws, dF, d);
  Answer a{st.stress, rep.capped};
  if (end) *end = std::move(st);
  return a;
}

// The residual of the macro problem at the increment du from the committed
// state, given the stresses the material returned for it.
struct Residual {
  Eigen::VectorXd r;
  double rnorm = 0;
};

Residual residual_of(const fem::BiaxialRun& run, const Eigen::VectorXd& du,
                     const std::vector<Mat2>& dF, const std::vector<Mat2>& sigma) {
  Residual out;
  out.r = fem::internal_force(run.problem, run.fem.geometry, dF, sigma) -
          fem::external_force(run.problem, run.fem.x, du);
  double r2 = 0;
  for (int d = 0; d < out.r.size(); ++d)
    if (run.dofs.free_index[d] < 0) r2 += out.r(d) * out.r(d);
  out.rnorm = std::sqrt(r2);
  return out;
}

double free_norm(const fem::BiaxialRun& run, const Eigen::VectorXd& v) {
  double f2 = 0;
  for (int d = 0; d < v.size(); ++d)
    if (run.dofs.free_index[d] >= 0) f2 += v(d) * v(d);
  return std::sqrt(f2);
}

// Macro scenes: the FNORM/RNORM that the VEs' answers alone put between two
// evaluations of (nearly) the same iterate. The increment probed is the
// last committed step's (the next step's natural first guess); the free
// DOFs are moved by η·|Δu| in random directions.
int macro_floor(const LoadedScene& loaded, const BenchFloorOptions& o) {
  const MacroScene scene = parse_macro_scene(loaded);
  if (!scene.uses_dem())
    throw InputError("bench floor: the macro scene needs material.type dem_ve");
  std::fprintf(stderr, "bench floor: preparing %s\n", scene.name.c_str());
  MacroRun macro(loaded, scene);
  DemMaterial& material = *macro.dem_material();
  fem::BiaxialRun& run = macro.run();
  const int np = run.problem.mesh.gauss_count();
  std::printf(
      "# bench floor: %s, %d x %d mesh, %d Gauss points, VEs of %zu discs, fixed relaxation "
      "%d steps; eta = %g; correction = %g du; %d samples; the run itself: trial_start %s\n",
      scene.name.c_str(), scene.config.nx, scene.config.ny, np, material.committed(0).discs.size(),
      scene.ve.driver.fixed_relax_steps, o.eta, o.correction, o.samples,
      scene.continue_trials() ? "last_iterate" : "committed");
  std::printf("%8s %8s %14s %14s %14s %14s\n", "eps11_%", "q/s3", "restart_rms", "restart_max",
              "continue_rms", "continue_max");
  std::mt19937_64 gen(12345);
  const bool run_continues = scene.continue_trials();
  for (double eps_pct : o.eps) {
    while (!fem::biaxial_finished(run) && run.history.back().eps11 < eps_pct / 100 - 1e-12)
      fem::biaxial_advance(run, material);
    const Eigen::VectorXd du = run.fem.du_last;
    const double du_size = du.norm();
    std::vector<Mat2> dF(np), sigma(np);
    auto direction = [&]() {
      Eigen::VectorXd dir = Eigen::VectorXd::Zero(du.size());
      for (int d = 0; d < dir.size(); ++d)
        if (run.dofs.free_index[d] >= 0)
          dir(d) = static_cast<double>(gen() >> 11) * 0x1.0p-53 * 2 - 1;
      return Eigen::VectorXd(o.eta * du_size * dir / dir.norm());
    };
    // Residual at base + delta, from the committed VEs (restart) or with a
    // trial from the iterate (continue).
    auto residual_at = [&](const Eigen::VectorXd& v, bool from_iterate) {
      std::vector<Mat2> f(np), s(np);
      fem::displacement_gradients(run.problem.mesh, run.fem.geometry, v, f);
      if (from_iterate) {
        material.trial(fem::point_requests(f), s);
      } else {
        material.begin_attempt();
        material.advance(f, s);
      }
      return residual_of(run, v, f, s);
    };
    // RMS and largest second difference around `at` over the samples.
    struct Noise {
      double rms = 0, max = 0;
    };
    auto noise_around = [&](const Eigen::VectorXd& at, bool from_iterate) {
      const Residual centre = residual_at(at, from_iterate);
      Noise n;
      for (int k = 0; k < o.samples; ++k) {
        const Eigen::VectorXd d = direction();
        const Eigen::VectorXd second = residual_at(at + d, from_iterate).r +
                                       residual_at(at - d, from_iterate).r - 2 * centre.r;
        const double f = 0.5 * free_norm(run, second) / centre.rnorm;
        n.rms += f * f;
        n.max = std::max(n.max, f);
      }
      n.rms = std::sqrt(n.rms / o.samples);
      return n;
    };
    // Restart: every evaluation an attempt from the committed VEs.
    material.set_continue_trials(false);
    const Noise restart = noise_around(du, false);
    // Continue: from the VEs at du, a correction c·du and c·du ± δ.
    material.set_continue_trials(true);
    fem::displacement_gradients(run.problem.mesh, run.fem.geometry, du, dF);
    material.advance(dF, sigma);
    const Noise continued = noise_around((1 + o.correction) * du, true);
    material.set_continue_trials(run_continues);
    std::printf("%8.3f %8.3f %14.3g %14.3g %14.3g %14.3g\n", 100 * run.history.back().eps11,
                run.history.back().q_over_sigma3, restart.rms, restart.max, continued.rms,
                continued.max);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int bench_floor_command(const BenchFloorOptions& o) {
  if (!(o.eta > 0 && o.eta <= 0.5)) throw InputError("--eta must be in (0, 0.5]");
  if (!(o.step > 0 && o.step < 0.05)) throw InputError("--step must be in (0, 0.05)");
  if (!(o.correction > 0 && o.correction <= 1)) throw InputError("--correction must be in (0, 1]");
  if (o.samples < 1 || o.samples > 1000) throw InputError("--samples must be in [1, 1000]");
  LoadedScene loaded = load_scene_with_overrides(o.scene, o.sets, o.preset);
  if (scene_kind(loaded.json, loaded.where) == SceneKind::FemBiaxial) return macro_floor(loaded, o);
  VeScene scene = parse_ve_scene(loaded);
  std::fprintf(stderr, "bench floor: preparing %s (%d discs)\n", scene.name.c_str(),
               scene.packing.discs);
  dem::VeState state = make_ve_state(scene);
  const dem::VeModel model = dem::make_ve_model(scene.dem, state.discs);
  const double s3 = model.sigma3;
  const dem::DriverSettings& d = scene.driver;

  std::printf(
      "# bench floor: %s, %d discs, local damping %g, fixed relaxation %d steps, "
      "averaged over the last %d, I = %g\n",
      scene.name.c_str(), scene.packing.discs, scene.dem.local_damping, d.fixed_relax_steps,
      d.average_last_steps, d.inertial_number);
  std::printf(
      "# dF = diag(+0.4, -1) x %g (lateral, axial); eta = %g; correction = %g dF; %d samples\n",
      o.step, o.eta, o.correction, o.samples);
  std::printf("%8s %8s %10s %12s %12s %12s %12s %10s %7s\n", "eps11_%", "q/s3", "dstress",
              "restart_rms", "restart_max", "continue_rms", "continue_max", "drift", "capped");

  Mat2 dF = Mat2::Zero();
  dF(0, 0) = 0.4 * o.step;
  dF(1, 1) = -o.step;
  const double dF_size = dF.norm();
  std::mt19937_64 gen(12345);
  dem::BiaxialSettings test = scene.test;
  test.snapshot_strains.clear();
  const auto t0 = std::chrono::steady_clock::now();
  double reached = 0;
  for (double eps_pct : o.eps) {
    const double target = eps_pct / 100;
    if (target > reached) {
      test.axial_strain = target;
      dem::run_ve_biaxial(model, state, d, test, {});
      reached = target;
    }
    const dem::BiaxialRow row = dem::measure_row(model, state, 0);
    dem::VeState iterate;
    const Answer base = answer(model, state, dF, d, &iterate);
    int capped = base.capped ? 1 : 0, calls = 1;
    double r2 = 0, rmax = 0, c2 = 0, cmax = 0;
    const Mat2 c = o.correction * dF;
    const Answer cont_base = answer(model, iterate, c, d);
    capped += cont_base.capped;
    ++calls;
    for (int k = 0; k < o.samples; ++k) {
      const Mat2 delta = o.eta * dF_size * random_direction(gen);
      const Answer rp = answer(model, state, dF + delta, d),
                   rm = answer(model, state, dF - delta, d);
      const double nr = 0.5 * stress_distance(rp.stress + rm.stress, 2 * base.stress, s3);
      r2 += nr * nr;
      rmax = std::max(rmax, nr);
      const Answer cp = answer(model, iterate, c + delta, d),
                   cm = answer(model, iterate, c - delta, d);
      const double nc = 0.5 * stress_distance(cp.stress + cm.stress, 2 * cont_base.stress, s3);
      c2 += nc * nc;
      cmax = std::max(cmax, nc);
      capped += rp.capped + rm.capped + cp.capped + cm.capped;
      calls += 4;
    }
    const Answer drift = answer(model, iterate, Mat2::Zero(), d);
    capped += drift.capped;
    ++calls;
    std::printf("%8.3f %8.3f %10.3g %12.3g %12.3g %12.3g %12.3g %10.3g %3d/%-3d\n", eps_pct,
                row.q_over_sigma3, stress_distance(base.stress, state.stress, s3),
                std::sqrt(r2 / o.samples), rmax, std::sqrt(c2 / o.samples), cmax,
                stress_distance(drift.stress, iterate.stress, s3), capped, calls);
    std::fflush(stdout);
  }
  std::printf("# %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}

Command add_bench_floor_command(CLI::App& bench) {
  auto o = std::make_shared<BenchFloorOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "floor",
      "Noise floor of a VE's stress under a tiny change of its increment (docs/solver.md)");
  cmd->add_option("--scene", o->scene, "Single-VE scene (default cgm2-ve)");
  cmd->add_option("--preset", o->preset, "Preset applied to the scene");
  cmd->add_option("--set", o->sets, "Override a scene key: key=value (repeatable)");
  cmd->add_option("--eps", o->eps, "Axial strains [%] of the probed states")->delimiter(',');
  cmd->add_option("--step", o->step, "Axial size of the increment (default 2e-3)");
  cmd->add_option("--eta", o->eta, "Relative change of the increment (default 1e-6)");
  cmd->add_option("--correction", o->correction,
                  "Continued: correction size relative to the increment (default 0.1)");
  cmd->add_option("--samples", o->samples, "Random directions per state (default 6)");
  return {cmd, [o] { return bench_floor_command(*o); }};
}

}  // namespace femxdem::cli
