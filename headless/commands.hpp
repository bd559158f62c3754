#pragma once
// The subcommands of the femxdem batch runner. Each returns the exit code.
#include <string>
#include <vector>

namespace femxdem::cli {

struct RunOptions {
  std::string scene;               // path or embedded name; empty = default scene
  std::string out;                 // output folder; empty = out/<scene name>
  std::vector<std::string> sets;   // key=value overrides
  int threads = 0;                 // 0 = OpenMP default
};
int run_command(const RunOptions& options);

}  // namespace femxdem::cli

namespace femxdem {
struct LoadedScene;
}

namespace femxdem::cli {

// Macro (FEM) scenes, called by run_command.
int run_macro_scene(const LoadedScene& loaded, const std::string& out_dir);

struct PrepareOptions {
  std::string scene;
  std::string out;  // packing file
  std::vector<std::string> sets;
};
int prepare_command(const PrepareOptions& options);

struct BenchDemOptions {
  int discs = 400;
  int steps = 20000;
};
int bench_dem_command(const BenchDemOptions& options);

}  // namespace femxdem::cli
