#pragma once
// The subcommands of the femxdem batch runner. Each registers itself (its
// options, and what it runs) from its own file with an add_*_command function;
// main.cpp lists those calls and maps errors to exit codes. A command returns
// its exit code.
#include <functional>
#include <string>
#include <vector>

#include "frames_options.hpp"

namespace CLI {
class App;
}

namespace femxdem::cli {

// A registered subcommand: its CLI11 node (true once the command line named
// it) and its action, bound to the options the parse fills in. main() runs
// the parsed one after the whole command line has parsed, so that --help or a
// bad option anywhere runs nothing, inside the handler that turns exceptions
// into exit codes (docs/reliability.md).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// Top-level subcommands (each in its cmd_*.cpp).
Command add_run_command(CLI::App& app);        // cmd_run.cpp
Command add_render_command(CLI::App& app);     // cmd_render.cpp
Command add_keyframes_command(CLI::App& app);  // cmd_keyframes.cpp
Command add_report_command(CLI::App& app);     // cmd_report.cpp
Command add_prepare_command(CLI::App& app);    // cmd_prepare.cpp
Command add_presets_command(CLI::App& app);    // cmd_presets.cpp
Command add_scenes_command(CLI::App& app);     // cmd_scenes.cpp
// `femxdem bench NAME`: added under the bench node.
Command add_bench_dem_command(CLI::App& bench);     // cmd_bench.cpp
Command add_bench_macro_command(CLI::App& bench);   // cmd_bench_macro.cpp
Command add_bench_floor_command(CLI::App& bench);   // cmd_bench_floor.cpp
Command add_bench_solver_command(CLI::App& bench);  // cmd_bench_solver.cpp
Command add_bench_relax_command(CLI::App& bench);   // cmd_bench_relax.cpp

struct RunOptions {
  std::string scene;              // path or embedded name; empty = default scene
  std::string out;                // output folder; empty = out/<scene name>
  std::vector<std::string> sets;  // key=value overrides
  std::string preset;             // --preset NAME (presets.hpp), applied before the overrides
  int threads = 0;                // 0 = OpenMP default
  int checkpoint_every = 0;       // fem-biaxial: write OUT/checkpoint.bin every N steps (0 = never)
  std::string resume;             // fem-biaxial: continue from this checkpoint file
  bool branch = false;  // with resume: changed Newton settings, into a new --out (run/branch.hpp)
  int stop_after_steps = 0;  // testing: exit abruptly (code 137, like a kill) after N steps
  FramesOptions frames;      // fem-biaxial: --frames … (frames.hpp)
  std::string newton_log;    // fem-biaxial: every Newton iteration as CSV (newton_log.hpp)
  std::string balance =
      "cost";  // under mpirun: which rank computes which point (parallel/ranks.hpp)
};
int run_command(const RunOptions& options);

}  // namespace femxdem::cli

namespace femxdem {
struct LoadedScene;
}

namespace femxdem::cli {

// Macro (FEM) scenes, called by run_command (uses the checkpoint options).
int run_macro_scene(const LoadedScene& loaded, const std::string& out_dir,
                    const RunOptions& options);

// `femxdem render CHECKPOINT` (cmd_render.cpp): one PNG of the explorer's
// views for a macro-run checkpoint, as `run --frames` draws them.
// `femxdem render DIR --step N --frame-gauss E:G` (render_replay.cpp): the
// VEs of those points at committed step N, replayed from the run folder.
struct RenderOptions {
  std::string checkpoint;         // checkpoint.bin of a fem-biaxial run, or a run folder
  int step = -1;                  // run folder: the committed step (−1: the last recorded)
  std::string steps;              // run folder: "A:B", a frame per load step (frame-00001.png ...)
  std::string video;              // with steps: the frames as this MP4 too (ffmpeg; io/video.hpp)
  std::string out;                // folder; the PNG is OUT/frames/render_stepNNNNNN.png
                                  // (empty: the checkpoint's folder)
  std::string scene;              // the run's scene (empty: found from the checkpoint)
  std::vector<std::string> sets;  // the run's --set overrides (with scene)
  std::string preset;             // the run's --preset (with scene)
  FramesOptions frames;           // size, gauss, field, views (eps unused)
};
int render_command(const RenderOptions& options);
int render_replay_command(const RenderOptions& options);  // checkpoint is a folder

// `femxdem report DIR [DIR...]` (cmd_report.cpp): the paper's figures (PNG)
// and report.md from finished macro runs; docs/analysis.md.
struct ReportOptions {
  std::vector<std::string> dirs;  // output folders (or checkpoint files) of macro runs
  std::string out;                // folder for the figures and report.md (default: the first DIR)
  std::vector<double> eps{0.3, 1.15, 6.0};  // ε11 [%] of the maps and VE figures
  double panel_scale = 1.0;                 // panel size factor (smaller files, e.g. for docs)
  bool allow_incomplete = false;            // report a failed or unfinished run, with a warning
};
int report_command(const ReportOptions& options);

struct PrepareOptions {
  std::string scene;
  std::string out;  // packing file
  std::vector<std::string> sets;
  std::string preset;
};
int prepare_command(const PrepareOptions& options);

struct BenchDemOptions {
  int discs = 0;  // 0: the scene's (cgm2-ve: 400, or the preset's)
  int steps = 20000;
  std::string preset;  // applied to cgm2-ve
};
int bench_dem_command(const BenchDemOptions& options);

struct BenchMacroOptions {
  std::string scene = "femxdem-tiny";
  int steps = 2;  // macro load steps timed per thread count
  std::string preset;
};
int bench_macro_command(const BenchMacroOptions& options);

// `femxdem bench floor` (cmd_bench_floor.cpp): the noise floor of a VE's
// answer to a macro-like increment, re-run against continued (docs/solver.md).
struct BenchFloorOptions {
  std::string scene = "cgm2-ve";  // a single-VE scene
  std::string preset;
  std::vector<std::string> sets;
  std::vector<double> eps{0.3, 1.0, 3.0};  // ε11 [%] of the committed states probed
  double step = 2e-3;                      // axial size of the increment ΔF
  double eta = 1e-6;                       // relative change of ΔF
  double correction = 0.1;                 // continued: correction size / |ΔF|
  int samples = 6;
};
int bench_floor_command(const BenchFloorOptions& options);

// `femxdem bench solver` (cmd_bench_solver.cpp): one scene, two converging
// strategies, their bands and responses compared (docs/solver.md).
struct BenchSolverOptions {
  std::string scene = "cgm2-teaching";
  std::string preset;
  std::string out = "out/bench-solver";
  std::vector<std::string> a_sets;                                // strategy A: overrides
  std::vector<std::string> b_sets{"macro.tangent.operator=cto"};  // strategy B: overrides
};
int bench_solver_command(const BenchSolverOptions& options);

}  // namespace femxdem::cli
