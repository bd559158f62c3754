// `femxdem prepare`: writes the scene's prepared VE as a packing file.
#include <cstdio>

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

}  // namespace femxdem::cli
