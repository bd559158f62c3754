// `femxdem run` for macro (FEM) scenes: the biaxial test on the mesh, with a
// closed-form material or a DEM Volume Element at every Gauss point.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "femxdem/atomic_file.hpp"
#include "femxdem/dem_material.hpp"
#include "femxdem/macro_scene.hpp"
#include "progress.hpp"

namespace femxdem::cli {

int run_macro_scene(const LoadedScene& loaded, const std::string& out_dir) {
  const MacroScene scene = parse_macro_scene(loaded);
  const auto t0 = std::chrono::steady_clock::now();
  const fem::BiaxialConfig& c = scene.config;
  std::fprintf(stderr, "femxdem: %s: %d x %d Q8 mesh, %d Gauss points, material %s\n",
               scene.name.c_str(), c.nx, c.ny, 4 * c.nx * c.ny, scene.material_type.c_str());
  PreparationReport prep;
  auto material = make_macro_material(scene, &prep);
  if (prep.capped) {
    std::fprintf(stderr, "femxdem: warning: a compression of the VE preparation stopped at "
                         "ve.max_compression_steps before equilibrium\n");
  }
  fem::BiaxialRun run = fem::biaxial_start(c, *material);
  Progress progress("biaxial");
  auto after_step = [&](const fem::BiaxialRun& r) {
    const fem::MacroRecord& last = r.history.back();
    char detail[160];
    std::snprintf(detail, sizeof detail, "step %d eps11=%.3f%% q/s3=%.3f it=%d %s %.1fs/step",
                  last.step, 100 * last.eps11, last.q_over_sigma3, last.newton_iterations,
                  last.op.c_str(), last.wall_s);
    progress.update(static_cast<double>(r.nominal_steps_done) / r.nominal_steps_total, detail);
  };
  std::filesystem::create_directories(out_dir);
  fem::biaxial_run(run, *material, out_dir, after_step);
  progress.finish();
  {
    AtomicFile scene_copy((std::filesystem::path(out_dir) / "scene.json").string());
    scene_copy.stream() << loaded.json.dump(2) << '\n';
    scene_copy.commit();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("femxdem: %s done in %.1f s (%d steps)\n", scene.name.c_str(), wall, run.fem.step);
  if (const auto* dem = dynamic_cast<const DemMaterial*>(material.get())) {
    const DemMaterialStats st = dem->stats();
    std::printf("femxdem: %lld VE calls, %lld DEM steps, %lld capped relaxations\n",
                static_cast<long long>(st.ve_calls), static_cast<long long>(st.dem_steps),
                static_cast<long long>(st.capped_calls));
  }
  std::printf("output: %s\n", (std::filesystem::path(out_dir) / "macro.csv").string().c_str());
  return 0;
}

}  // namespace femxdem::cli
