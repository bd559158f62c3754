// The memory estimate of a macro scene (memory_budget.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "femxdem/dem/packing_io.hpp"
#include "femxdem/run/memory_budget.hpp"
#include "femxdem/scene/macro_scene.hpp"

namespace femxdem {

namespace {

// Measured peak resident sizes (Release build): the process itself; a
// 40 × 80 linear-elastic mesh, 3200 elements, peaks 170 MB above it (the
// SparseLU factors dominate); femxdem-tiny with 2 × 4 and 4 × 8 meshes of
// 60-disc VEs grows by 2.4 KB per disc and Gauss point (the committed VE,
// the trial states of a CTO batch, the iterate).
constexpr double kBaseBytes = 64e6;
constexpr double kBytesPerElement = 50e3;
constexpr double kBytesPerDiscAndPoint = 2.4e3;
// A gauss.csv row held in memory until the run ends (about 20 fields).
constexpr double kBytesPerGaussRow = 400;

double discs_per_ve(const MacroScene& scene) {
  return static_cast<double>(scene.ve.packing_file.empty()
                                 ? scene.ve.packing.discs
                                 : dem::packing_disc_count(scene.ve.packing_file));
}

}  // namespace

std::uint64_t macro_memory_estimate(const MacroScene& scene) {
  const fem::BiaxialConfig& c = scene.config;
  const double elements = static_cast<double>(c.nx) * c.ny, points = 4 * elements;
  double bytes = kBaseBytes + kBytesPerElement * elements;
  if (scene.uses_dem()) bytes += kBytesPerDiscAndPoint * discs_per_ve(scene) * points;
  const double steps = fem::nominal_step_count(c);
  const double rows =
      scene.output.gauss_csv.empty() ? points : static_cast<double>(scene.output.gauss_csv.size());
  bytes += kBytesPerGaussRow * rows * (steps / c.output_every + 1);
  return static_cast<std::uint64_t>(std::min(bytes, 1.8e19));
}

void check_macro_memory(const MacroScene& scene) {
  const fem::BiaxialConfig& c = scene.config;
  std::string what = scene.where + ": macro.nx × macro.ny = " + std::to_string(c.nx) + " × " +
                     std::to_string(c.ny) + " elements";
  if (scene.uses_dem())
    what += " with a VE of " + std::to_string(static_cast<long>(discs_per_ve(scene))) +
            " discs (ve.discs or the packing file) at each of their " +
            std::to_string(4 * c.nx * c.ny) + " Gauss points";
  check_memory(macro_memory_estimate(scene), what,
               "use a smaller mesh" + std::string(scene.uses_dem() ? " or fewer discs" : "") +
                   ", or run where more memory is available");
}

}  // namespace femxdem
