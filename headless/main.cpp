// femxdem: the batch runner. Subcommands: run, render, keyframes, report,
// prepare, bench, scenes, presets; each registers itself from its cmd_*.cpp
// (commands.hpp).
// Exit codes (docs/reliability.md): 0 success, 2 bad input (a scene key, a
// file, a command-line option), 3 a run that failed (numerical failure, an
// output that could not be written, out of memory). Nothing aborts.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "commands.hpp"
#include "femxdem/dem/kernel.hpp"
#include "femxdem/error.hpp"
#include "femxdem/exit_code.hpp"
#include "parallel/ranks.hpp"

int main(int argc, char** argv) {
  using namespace femxdem;
  // FEMXDEM_DEM_KERNEL=scalar runs the reference DEM kernel (bit-identical
  // results, slower; femxdem/dem/kernel.hpp). An environment variable, not an
  // option, so that every MPI rank and every subcommand sees it alike.
  if (const char* kernel = std::getenv("FEMXDEM_DEM_KERNEL"); kernel && *kernel) {
    if (std::strcmp(kernel, "scalar") == 0)
      dem::set_force_kernel(dem::ForceKernel::Scalar);
    else if (std::strcmp(kernel, "batched") != 0) {
      std::fprintf(stderr,
                   "femxdem: error: FEMXDEM_DEM_KERNEL must be 'batched' or 'scalar', got '%s'\n",
                   kernel);
      return 2;
    }
  }
  // Under mpirun, every rank but 0 only computes VEs for rank 0's runs
  // (parallel/ranks.hpp); rank 0 goes on as the one-process program.
  cli::Ranks ranks(argc, argv);
  if (ranks.rank() > 0) return ranks.serve();
  CLI::App app{"femxdem: FEM×DEM multi-scale simulator of cemented granular materials"};
  app.require_subcommand(0, 1);

  // In the order `femxdem --help` lists them.
  const cli::Command run = cli::add_run_command(app);
  std::vector<cli::Command> commands{cli::add_render_command(app), cli::add_keyframes_command(app),
                                     cli::add_report_command(app), cli::add_prepare_command(app)};
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  for (auto add :
       {cli::add_bench_dem_command, cli::add_bench_macro_command, cli::add_bench_floor_command,
        cli::add_bench_solver_command, cli::add_bench_relax_command})
    commands.push_back(add(*bench));
  commands.push_back(cli::add_presets_command(app));
  commands.push_back(cli::add_scenes_command(app));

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
  return run_with_exit_codes(
      "femxdem",
      [&] {
        for (const cli::Command& c : commands)
          if (*c.app) return c.run();
        return run.run();  // `femxdem run`, and `femxdem` alone: the default scene
      },
      "a smaller mesh, fewer discs per VE or a higher memory limit would help");
}
