// `femxdem prepare`: writes the scene's prepared VE as a packing file.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "femxdem/dem/packing_io.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "run_folder.hpp"
#include "scene_input.hpp"

namespace femxdem::cli {

int prepare_command(const PrepareOptions& o) {
  const VeScene scene = parse_ve_scene(load_scene_with_overrides(o.scene, o.sets, o.preset));
  check_output_file(o.out, "--out");  // before the preparation, not after it
  dem::PreparationReport rep;
  const dem::VeState state = make_ve_state(scene, &rep);
  dem::save_packing(state, o.out);
  std::printf("packing: %s (%zu discs, %zu bonds, stress %.6g %.6g %.6g Pa)\n", o.out.c_str(),
              state.discs.size(), state.bonds.size(), state.stress(0, 0), state.stress(1, 1),
              0.5 * (state.stress(0, 1) + state.stress(1, 0)));
  return 0;
}

Command add_prepare_command(CLI::App& app) {
  auto o = std::make_shared<PrepareOptions>();
  CLI::App* cmd = app.add_subcommand("prepare", "Prepare the scene's VE and write the packing");
  cmd->add_option("scene", o->scene, "Scene file or embedded name")->required();
  cmd->add_option("--out", o->out, "Packing file to write")->required();
  cmd->add_option("--set", o->sets, "Override a scene key: key=value (repeatable)");
  cmd->add_option("--preset", o->preset, "Speed-accuracy preset applied before --set");
  return {cmd, [o] { return prepare_command(*o); }};
}

}  // namespace femxdem::cli
