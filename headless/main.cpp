// femxdem: the batch runner. Subcommands: run, render, report, prepare, bench, scenes, presets.
// Exit codes (docs/reliability.md): 0 success, 2 bad input (a scene key, a
// file, a command-line option), 3 a run that failed (numerical failure, an
// output that could not be written, out of memory). Nothing aborts.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <new>

#include "commands.hpp"
#include "femxdem/error.hpp"
#include "femxdem/scene/presets.hpp"
#include "femxdem/scene/registry.hpp"

int main(int argc, char** argv) {
  using namespace femxdem;
  CLI::App app{"femxdem: FEM×DEM multi-scale simulator of cemented granular materials"};
  app.require_subcommand(0, 1);

  cli::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run a scene (default: the embedded default scene)");
  run_cmd->add_option("scene", run.scene, "Scene file (.json) or embedded scene name");
  run_cmd->add_option("--out", run.out, "Output folder (default: out/<scene name>)");
  run_cmd->add_option("--set", run.sets, "Override a scene key: key=value (repeatable)");
  run_cmd->add_option(
      "--preset", run.preset,
      "Speed-accuracy preset applied to the scene before --set (see `femxdem presets`)");
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024));
  run_cmd
      ->add_option("--checkpoint-every", run.checkpoint_every,
                   "fem-biaxial: write OUT/checkpoint.bin every N committed load steps")
      ->check(CLI::Range(1, 100000000));
  run_cmd->add_option("--resume", run.resume,
                      "fem-biaxial: continue from a checkpoint file (same scene and --set; "
                      "--out defaults to the checkpoint's folder)");
  run_cmd->add_option(
      "--newton-log", run.newton_log,
      "fem-biaxial: write every Newton iteration (committed, cut or failed attempts) "
      "as CSV to this file (appended on --resume)");
  // Testing only (hidden): exit abruptly with code 137, as `kill -9` would,
  // once N load steps are done (after that step's checkpoint, if any).
  run_cmd->add_option("--stop-after-steps", run.stop_after_steps, "")
      ->check(CLI::Range(1, 100000000))
      ->group("");

  run_cmd
      ->add_option("--frames", run.frames.eps,
                   "fem-biaxial: write PNG frames of the explorer's views at these e11 [%] "
                   "(comma-separated) into OUT/frames/")
      ->delimiter(',');
  run_cmd->add_option("--frame-size", run.frames.size,
                      "Frame size WxH in pixels (default 1600x500)");
  run_cmd
      ->add_option("--frame-gauss", run.frames.gauss,
                   "Gauss points whose VE the frames show, ELEMENT:GP (gauss.csv numbering), "
                   "comma-separated (default: the most strained point)")
      ->delimiter(',');
  run_cmd->add_option(
      "--frame-field", run.frames.field,
      "Macro field: eps_invariant (default), void_ratio, broken_fraction, s22, s11, s12, beta_deg");
  run_cmd->add_option("--frame-views", run.frames.views,
                      "Views in a frame: any of macro,ve,plots (default all)");

  cli::RenderOptions render;
  auto* render_cmd = app.add_subcommand(
      "render",
      "fem-biaxial: write one PNG frame of the explorer's views for a checkpoint's state "
      "(OUT/frames/render_stepNNNNNN.png)");
  render_cmd
      ->add_option("checkpoint", render.checkpoint, "Checkpoint file (run --checkpoint-every)")
      ->required();
  render_cmd->add_option("--out", render.out, "Output folder (default: the checkpoint's folder)");
  render_cmd->add_option("--scene", render.scene,
                         "The run's scene file or embedded name (default: the checkpoint's scene, "
                         "embedded or the scene.json beside the checkpoint)");
  render_cmd->add_option("--set", render.sets, "The run's scene overrides: key=value (repeatable)");
  render_cmd->add_option("--preset", render.preset, "The run's --preset");
  render_cmd->add_option("--frame-size", render.frames.size,
                         "Frame size WxH in pixels (default 1600x500)");
  render_cmd
      ->add_option("--frame-gauss", render.frames.gauss,
                   "Gauss points whose VE the frame shows, ELEMENT:GP (gauss.csv numbering), "
                   "comma-separated (default: the most strained point)")
      ->delimiter(',');
  render_cmd->add_option(
      "--frame-field", render.frames.field,
      "Macro field: eps_invariant (default), void_ratio, broken_fraction, s22, s11, s12, beta_deg");
  render_cmd->add_option("--frame-views", render.frames.views,
                         "Views in the frame: any of macro,ve,plots (default all)");

  // report: the paper's figures and numbers from finished runs (cmd_report.cpp).
  cli::ReportOptions report;
  auto* report_cmd = app.add_subcommand(
      "report",
      "fem-biaxial: the paper's figures (PNG) and report.md from finished runs (docs/analysis.md)");
  report_cmd
      ->add_option("dirs", report.dirs, "Output folders of macro runs (or their checkpoint files)")
      ->required();
  report_cmd->add_option("--out", report.out,
                         "Folder for the figures and report.md (default: the first DIR)");
  report_cmd
      ->add_option("--eps", report.eps, "e11 [%] of the maps and VE figures (default 0.3,1.15,6.0)")
      ->delimiter(',');
  report_cmd->add_option("--panel-scale", report.panel_scale, "Panel size factor (default 1)")
      ->check(CLI::Range(0.5, 3.0));
  report_cmd->add_flag("--allow-incomplete", report.allow_incomplete,
                       "Report a run that failed or has not finished (refused otherwise), with a "
                       "warning in report.md and on stderr");

  cli::PrepareOptions prep;
  auto* prep_cmd = app.add_subcommand("prepare", "Prepare the scene's VE and write the packing");
  prep_cmd->add_option("scene", prep.scene, "Scene file or embedded name")->required();
  prep_cmd->add_option("--out", prep.out, "Packing file to write")->required();
  prep_cmd->add_option("--set", prep.sets, "Override a scene key: key=value (repeatable)");
  prep_cmd->add_option("--preset", prep.preset, "Speed-accuracy preset applied before --set");

  auto* bench_cmd = app.add_subcommand("bench", "Benchmarks");
  bench_cmd->require_subcommand(1);
  cli::BenchDemOptions bench_dem;
  auto* dem_cmd =
      bench_cmd->add_subcommand("dem", "DEM steps per second of the CGM2 VE, one thread");
  dem_cmd->add_option("--discs", bench_dem.discs, "Discs in the VE (default: the scene's, 400)")
      ->check(CLI::Range(10, 100000));
  dem_cmd->add_option("--preset", bench_dem.preset, "Preset applied to the CGM2 VE (cgm2-ve)");
  dem_cmd->add_option("--steps", bench_dem.steps, "Timed DEM steps")
      ->check(CLI::Range(100, 100000000));
  cli::BenchMacroOptions bench_macro;
  auto* macro_cmd =
      bench_cmd->add_subcommand("macro", "Macro steps at 1 and 2 threads (FEM×DEM scene)");
  macro_cmd->add_option("--scene", bench_macro.scene, "Macro scene (file or embedded name)");
  macro_cmd->add_option("--steps", bench_macro.steps, "Load steps timed per thread count")
      ->check(CLI::Range(1, 100000));
  macro_cmd->add_option("--preset", bench_macro.preset, "Preset applied to the scene");
  cli::BenchFloorOptions bench_floor;
  auto* floor_cmd = bench_cmd->add_subcommand(
      "floor",
      "Noise floor of a VE's stress under a tiny change of its increment (docs/solver.md)");
  floor_cmd->add_option("--scene", bench_floor.scene, "Single-VE scene (default cgm2-ve)");
  floor_cmd->add_option("--preset", bench_floor.preset, "Preset applied to the scene");
  floor_cmd->add_option("--set", bench_floor.sets, "Override a scene key: key=value (repeatable)");
  floor_cmd->add_option("--eps", bench_floor.eps, "Axial strains [%] of the probed states")
      ->delimiter(',');
  floor_cmd->add_option("--step", bench_floor.step, "Axial size of the increment (default 2e-3)");
  floor_cmd->add_option("--eta", bench_floor.eta,
                        "Relative change of the increment (default 1e-6)");
  floor_cmd->add_option("--correction", bench_floor.correction,
                        "Continued: correction size relative to the increment (default 0.1)");
  floor_cmd->add_option("--samples", bench_floor.samples,
                        "Random directions per state (default 6)");
  cli::BenchSolverOptions bench_solver;
  auto* solver_cmd = bench_cmd->add_subcommand(
      "solver",
      "One scene, two converging strategies: band and q/sigma3 compared (docs/solver.md)");
  solver_cmd->add_option("--scene", bench_solver.scene, "Macro scene (default cgm2-teaching)");
  solver_cmd->add_option("--preset", bench_solver.preset, "Preset applied to the scene");
  solver_cmd->add_option("--out", bench_solver.out, "Output folder (default out/bench-solver)");
  solver_cmd->add_option("--a", bench_solver.a_sets,
                         "Strategy A: a key=value override (repeatable)");
  solver_cmd->add_option("--b", bench_solver.b_sets,
                         "Strategy B: a key=value override (repeatable; default "
                         "macro.tangent.operator=cto: the CTO at every iteration)");
  // Speed against accuracy (issue 6): cmd_bench_tradeoff.cpp.
  cli::BenchTradeoffOptions bench_tradeoff;
  auto* tradeoff_cmd = bench_cmd->add_subcommand(
      "tradeoff",
      "Speed against accuracy of every knob: DIR/tradeoff.csv, .md and a Pareto plot .png");
  tradeoff_cmd->add_option("--out", bench_tradeoff.out, "Output folder (default out/tradeoff)");
  tradeoff_cmd->add_flag("--full", bench_tradeoff.full,
                         "The whole study (about an hour on 2 cores)");
  tradeoff_cmd
      ->add_option("--jobs", bench_tradeoff.jobs, "Study points run at once (default: threads)")
      ->check(CLI::Range(1, 1024));
  tradeoff_cmd->add_flag("--resume", bench_tradeoff.resume,
                         "Keep the points DIR/points/ holds from a stopped run of the same study");
  tradeoff_cmd->add_flag("--smoke", bench_tradeoff.smoke, "")
      ->group("");  // testing: 2 cheap points

  auto* presets_cmd = app.add_subcommand("presets", "List the speed-accuracy presets");
  auto* scenes_cmd = app.add_subcommand("scenes", "List the embedded scenes");

  // A file-size limit (ulimit -f) must fail the write that exceeds it, so
  // the run can say so, instead of killing the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a "success"; every other parse error is bad input (CLI11's
    // own codes, 104 to 114, would say nothing to a script).
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*render_cmd) return cli::render_command(render);
    if (*report_cmd) return cli::report_command(report);
    if (*prep_cmd) return cli::prepare_command(prep);
    if (*dem_cmd) return cli::bench_dem_command(bench_dem);
    if (*macro_cmd) return cli::bench_macro_command(bench_macro);
    if (*floor_cmd) return cli::bench_floor_command(bench_floor);
    if (*solver_cmd) return cli::bench_solver_command(bench_solver);
    if (*tradeoff_cmd) return cli::bench_tradeoff_command(bench_tradeoff);
    if (*presets_cmd) {
      for (const auto& n : preset_names())
        std::printf("%-10s %s\n", n.c_str(), find_preset(n).description.c_str());
      return 0;
    }
    if (*scenes_cmd) {
      for (const auto& n : embedded_scene_names()) std::printf("%s\n", n.c_str());
      return 0;
    }
    return cli::run_command(run);  // `femxdem` alone runs the default scene
  } catch (const InputError& e) {
    std::fprintf(stderr, "femxdem: error: %s\n", e.what());
    return 2;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "femxdem: simulation failed: %s\n", e.what());
    return 3;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "femxdem: run failed: %s\n", e.what());
    return 3;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "femxdem: run failed: out of memory (a smaller mesh, fewer discs per VE or a "
                 "higher memory limit would help)\n");
    return 3;
  } catch (const std::exception& e) {
    // Not an error femxdem knows: a bug, reported as such, but no abort.
    std::fprintf(stderr, "femxdem: internal error: %s\n", e.what());
    return 3;
  }
}
