// `femxdem bench dem`: DEM steps per second of the prepared CGM2 VE being
// sheared, on one thread; the full contact law against what a scene can
// switch off, measured side by side in one run.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>

#include "commands.hpp"
#include "femxdem/dem/kernel.hpp"
#include "femxdem/dem/step.hpp"
#include "femxdem/scene/ve_scene.hpp"
#include "scene_input.hpp"

namespace femxdem::cli {
namespace {

struct BenchResult {
  double steps_per_second = 0;
  // Per second of the process's CPU time: on a shared machine, less
  // stretched by other work than per second of wall time.
  double cpu_steps_per_second = 0;
  double pairs_per_second = 0;
  double contacts_per_second = 0;
};

// stress_every: the stress summed on every step (1), or as the driver sums
// it in a relaxation, on every check_every-th (dem/step.hpp, StressSums).
BenchResult time_shearing(const dem::VeModel& model, dem::VeState state,
                          const dem::DriverSettings& driver, int steps, int stress_every = 1) {
  // Pure shear at the scene's inertial number: the VE deforms, contacts
  // open and close, bonds break, the neighbour list is rebuilt as it must.
  const double strain_per_step = driver.inertial_number * model.dt /
                                 (model.mean_diameter * std::sqrt(model.density / model.sigma3));
  dem::CellMotion motion;
  motion.E = Mat2::Identity();
  motion.E(0, 0) = 1.0 + strain_per_step;
  motion.E(1, 1) = 1.0 - strain_per_step;
  dem::VeWorkspace ws;
  for (int k = 0; k < 200; ++k) dem::ve_step(model, state, ws, motion);  // warm caches
  double pairs = 0, contacts = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (int k = 0; k < steps; ++k) {
    dem::ve_step(model, state, ws, motion,
                 (k + 1) % stress_every == 0 ? dem::StressSums::Compute : dem::StressSums::Skip);
    if ((k & 63) == 0) {
      pairs += 64.0 * static_cast<double>(state.contacts.size());
      double active = 0;
      for (auto a : state.contacts.active) active += a;
      contacts += 64.0 * active;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return {steps / seconds, steps / cpu_seconds, pairs / seconds, contacts / seconds};
}

}  // namespace

int bench_dem_command(const BenchDemOptions& o) {
  LoadedScene loaded = load_scene_with_overrides("cgm2-ve", {}, o.preset);
  if (o.discs > 0) {
    loaded.json["ve"]["discs"] = o.discs;
    loaded.json["bonds"]["clusters"] = std::max(1, o.discs * 12 / 400);
  }
  VeScene scene = parse_ve_scene(loaded);
  const int discs = scene.packing.discs;
  std::fprintf(stderr, "bench dem: preparing the CGM2 VE with %d discs\n", discs);
  const dem::VeState prepared = make_ve_state(scene);
  std::printf(
      "# bench dem: %d discs, %zu bonds, %d timed steps, one thread, pure shear at I = %g\n", discs,
      prepared.bonds.size(), o.steps, scene.driver.inertial_number);
  std::printf("# batched kernel: %s clone on this processor; results bit-identical to scalar\n",
              dem::batched_kernel_isa());
  std::printf("%-28s %14s %14s %8s %18s %18s\n", "contact law", "scalar st/s", "batched st/s",
              "ratio", "pair checks/s", "contact updates/s");
  struct Variant {
    const char* name;
    bool rolling, bonds;
  };
  const Variant variants[] = {{"no rolling, no bonds", false, false},
                              {"bonds, no rolling", false, true},
                              {"rolling, no bonds", true, false},
                              {"full (rolling + bonds)", true, true}};
  const dem::ForceKernel saved = dem::force_kernel();
  BenchResult full, full_scalar, checks;
  for (const auto& v : variants) {
    dem::DemSettings dem = scene.dem;
    dem.rolling = v.rolling;
    dem.bonds = v.bonds;
    const dem::VeModel model = dem::make_ve_model(dem, prepared.discs);
    // Side by side, from the same prepared state, in the same process.
    dem::set_force_kernel(dem::ForceKernel::Scalar);
    const BenchResult s = time_shearing(model, prepared, scene.driver, o.steps);
    dem::set_force_kernel(dem::ForceKernel::Batched);
    const BenchResult r = time_shearing(model, prepared, scene.driver, o.steps);
    std::printf("%-28s %14.0f %14.0f %8.2f %18.3g %18.3g\n", v.name, s.steps_per_second,
                r.steps_per_second, r.steps_per_second / s.steps_per_second, r.pairs_per_second,
                r.contacts_per_second);
    if (v.rolling && v.bonds) {
      full = r;
      full_scalar = s;
    }
  }
  // The full law as a relaxation steps it: the stress summed at the
  // driver's checks only (as LAMMPS sums its virial only on output steps).
  {
    dem::DemSettings dem = scene.dem;
    const dem::VeModel model = dem::make_ve_model(dem, prepared.discs);
    const int every = scene.driver.check_every;
    dem::set_force_kernel(dem::ForceKernel::Scalar);
    const BenchResult s = time_shearing(model, prepared, scene.driver, o.steps, every);
    dem::set_force_kernel(dem::ForceKernel::Batched);
    checks = time_shearing(model, prepared, scene.driver, o.steps, every);
    char name[64];
    std::snprintf(name, sizeof name, "full, stress every %d steps", every);
    std::printf("%-28s %14.0f %14.0f %8.2f %18.3g %18.3g\n", name, s.steps_per_second,
                checks.steps_per_second, checks.steps_per_second / s.steps_per_second,
                checks.pairs_per_second, checks.contacts_per_second);
  }
  dem::set_force_kernel(saved);
  std::printf("contact_updates_per_second %.0f\n", full.contacts_per_second);
  std::printf("scalar_dem_steps_per_second %.0f\n", full_scalar.steps_per_second);
  std::printf("dem_cpu_steps_per_second %.0f\n", full.cpu_steps_per_second);
  std::printf("stress_at_checks_cpu_steps_per_second %.0f\n", checks.cpu_steps_per_second);
  std::printf("stress_at_checks_steps_per_second %.0f\n", checks.steps_per_second);
  std::printf("dem_steps_per_second %.0f\n", full.steps_per_second);
  return 0;
}

Command add_bench_dem_command(CLI::App& bench) {
  auto o = std::make_shared<BenchDemOptions>();
  CLI::App* cmd = bench.add_subcommand("dem", "DEM steps per second of the CGM2 VE, one thread");
  cmd->add_option("--discs", o->discs, "Discs in the VE (default: the scene's, 400)")
      ->check(CLI::Range(10, 100000));
  cmd->add_option("--preset", o->preset, "Preset applied to the CGM2 VE (cgm2-ve)");
  cmd->add_option("--steps", o->steps, "Timed DEM steps")->check(CLI::Range(100, 100000000));
  return {cmd, [o] { return bench_dem_command(*o); }};
}

}  // namespace femxdem::cli
