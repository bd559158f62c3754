// `femxdem bench macro`: wall time per macro step, time per VE call and the
// 1 → 2 thread speed-up of a FEM×DEM scene, measured side by side in one run
// from the same prepared VE (the preparation is not timed). Under mpirun
// -np N, a third row: N ranks × 1 thread, with what the ranks exchanged.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "femxdem/coupling/dem_run_view.hpp"
#include "femxdem/error.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "parallel/ranks.hpp"
#include "scene_input.hpp"

namespace femxdem::cli {
namespace {

struct MacroTiming {
  double seconds = 0;
  DemMaterialStats stats;
  int iterations = 0;
  std::string ranks_summary;  // the distribution's, when over ranks
};

// The same run (one prepared VE shared, not prepared again) on `threads` threads.
MacroTiming time_steps(const LoadedScene& loaded, const MacroScene& scene,
                       const dem::VeState& prepared, int threads, int steps, bool over_ranks) {
  omp_set_num_threads(threads);
  MacroRunStart start;
  start.prepared = &prepared;
  MacroRun macro(loaded, scene, start);
  const std::unique_ptr<Distribution> ranks = over_ranks ? distribute(macro) : nullptr;
  MacroTiming t;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps && !macro.finished(); ++k) {
    macro.advance();
    t.iterations += macro.run().history.back().newton_iterations;
  }
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.stats = macro.dem_view()->stats();
  if (ranks) t.ranks_summary = ranks->summary();
  return t;
}

}  // namespace

int bench_macro_command(const BenchMacroOptions& o) {
  const LoadedScene loaded = load_scene_with_overrides(o.scene, {}, o.preset);
  const MacroScene scene = parse_macro_scene(loaded);
  if (!scene.uses_dem()) throw InputError("bench macro: scene " + o.scene + " has no DEM material");
  std::fprintf(stderr, "bench macro: preparing the VE of %s\n", scene.name.c_str());
  const dem::VeState prepared = make_ve_state(scene.ve);
  const int points = 4 * scene.config.nx * scene.config.ny;
  std::printf("# bench macro: %s, %d x %d mesh, %d Gauss points, %zu-disc VEs, %d load steps\n",
              scene.name.c_str(), scene.config.nx, scene.config.ny, points, prepared.discs.size(),
              o.steps);
  std::printf("%6s %8s %12s %12s %12s %14s %10s\n", "ranks", "threads", "s/step", "VE calls",
              "ms/VE call", "DEM steps/s", "speed-up");
  struct Layout {
    int ranks, threads;
  };
  std::vector<Layout> layouts{{1, 1}, {1, 2}};
  if (rank_count() > 1) layouts.push_back({rank_count(), 1});
  double one = 0;
  std::string summary;
  for (const Layout& l : layouts) {
    const MacroTiming t = time_steps(loaded, scene, prepared, l.threads, o.steps, l.ranks > 1);
    if (l.ranks == 1 && l.threads == 1) one = t.seconds;
    if (!t.ranks_summary.empty()) summary = t.ranks_summary;
    // ms per VE call is per core: wall time × cores / calls.
    const int cores = l.ranks * l.threads;
    std::printf("%6d %8d %12.3f %12lld %12.3f %14.0f %10.2f\n", l.ranks, l.threads,
                t.seconds / o.steps, static_cast<long long>(t.stats.ve_calls),
                1e3 * t.seconds * cores / static_cast<double>(t.stats.ve_calls),
                static_cast<double>(t.stats.dem_steps) / t.seconds, one / t.seconds);
  }
  // One comment line per line of the summary, so the table stays parseable.
  for (std::size_t at = 0; at < summary.size();) {
    const std::size_t end = std::min(summary.find('\n', at), summary.size());
    std::printf("# %s\n", summary.substr(at, end - at).c_str());
    at = end + 1;
  }
  return 0;
}

Command add_bench_macro_command(CLI::App& bench) {
  auto o = std::make_shared<BenchMacroOptions>();
  CLI::App* cmd = bench.add_subcommand("macro", "Macro steps at 1 and 2 threads (FEM×DEM scene)");
  cmd->add_option("--scene", o->scene, "Macro scene (file or embedded name)");
  cmd->add_option("--steps", o->steps, "Load steps timed per thread count")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--preset", o->preset, "Preset applied to the scene");
  return {cmd, [o] { return bench_macro_command(*o); }};
}

}  // namespace femxdem::cli
