// What frame::RunRecorder::record costs at step 0 of a macro scene, with
// every Gauss point watched (what it did before only watched points kept a
// VE copy) against one watched point: wall time per record() and the bytes
// of VE copies a snapshot keeps. A measurement, not a test (docs/speed-accuracy.md).
//   femxdem_record_cost [SCENE] [--set key=value ...] [--repeat N]
// A prepared packing (femxdem prepare SCENE --out P) given as
// --set ve.packing_file=P skips the VE preparation.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "femxdem/dem/state.hpp"
#include "femxdem/error.hpp"
#include "femxdem/fem/biaxial.hpp"
#include "femxdem/frame/run_view.hpp"
#include "femxdem/run/macro_run.hpp"
#include "femxdem/scene/macro_scene.hpp"
#include "femxdem/scene/reader.hpp"
#include "femxdem/scene/registry.hpp"

using namespace femxdem;

namespace {

// Heap bytes of one VE copy (its arrays, every one in the field lists of
// dem/state.hpp; the struct itself is small).
std::size_t ve_bytes(const dem::VeState& s) {
  std::size_t n = sizeof(dem::VeState);
  dem::for_each_leaf(
      [&n](dem::FieldName, const auto& v) {
        if constexpr (dem::is_array_field_v<std::remove_cvref_t<decltype(v)>>)
          n += v.size() * sizeof(v[0]);
      },
      s);
  return n;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string scene_name = "cgm2";
    std::vector<std::string> sets;
    int repeat = 5;
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--set" && k + 1 < argc)
        sets.push_back(argv[++k]);
      else if (a == "--repeat" && k + 1 < argc)
        repeat = std::max(1, std::atoi(argv[++k]));
      else
        scene_name = a;
    }
    LoadedScene loaded = load_scene(scene_name);
    for (const auto& s : sets) apply_override(loaded.json, s);
    auto t0 = std::chrono::steady_clock::now();
    const MacroRun macro(loaded);
    const MacroScene& scene = macro.scene();
    const fem::BiaxialRun& run = macro.run();
    const fem::Material* material = &macro.material();
    const int np = run.problem.mesh.gauss_count();
    std::printf("%s: %d Gauss points, material and step 0 ready in %.1f s\n", scene.name.c_str(),
                np, seconds_since(t0));
    // The part every record() pays whatever is watched: the Gauss records (scalars of every point).
    double scalars = 1e300;
    for (int r = 0; r < repeat; ++r) {
      t0 = std::chrono::steady_clock::now();
      const auto g = fem::biaxial_gauss_records(run, *material);
      scalars = std::min(scalars, seconds_since(t0));
    }
    std::printf("biaxial_gauss_records alone (in every record()): best %.2f ms\n", 1e3 * scalars);
    std::vector<std::int32_t> all;
    for (int p = 0; p < np; ++p) all.push_back(p);
    for (const auto& [label, watched] :
         {std::pair<const char*, std::vector<std::int32_t>>{"all watched", all},
          std::pair<const char*, std::vector<std::int32_t>>{"one watched", {0}},
          std::pair<const char*, std::vector<std::int32_t>>{"none watched", {}}}) {
      double best = 1e300, total = 0, later = 1e300, later_worst = 0;
      std::size_t kept = 0;
      for (int r = 0; r < repeat; ++r) {
        frame::RunRecorder rec;  // a fresh one: record() of an already recorded step does nothing
        rec.watch(watched);
        fem::BiaxialRun at = run;
        t0 = std::chrono::steady_clock::now();
        rec.record(at, *material);
        const double s = seconds_since(t0);
        best = std::min(best, s);
        total += s;
        frame::RunSnapshot snap;
        rec.fill(at, snap);
        kept = 0;
        if (snap.ve)
          for (const auto& v : *snap.ve)
            if (v) kept += ve_bytes(*v);
        // Later steps' record() (no step-0 references): the same state under
        // the next step numbers, so no load step has to be computed; a
        // snapshot holds each step's VEs while the next are copied, as the
        // explorer's published snapshot does.
        for (int k = 0; k < 3; ++k) {
          ++at.fem.step;
          t0 = std::chrono::steady_clock::now();
          rec.record(at, *material);
          const double l = seconds_since(t0);
          later = std::min(later, l);
          later_worst = std::max(later_worst, l);
          rec.fill(at, snap);
        }
      }
      std::printf(
          "%-13s record() at step 0: best %.2f ms, mean %.2f ms of %d; at a later step: best %.2f "
          "ms, worst %.2f ms; VE copies kept %.2f MB\n",
          label, 1e3 * best, 1e3 * total / repeat, repeat, 1e3 * later, 1e3 * later_worst,
          kept / 1e6);
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "femxdem_record_cost: %s\n", e.what());
    return 2;
  }
}
