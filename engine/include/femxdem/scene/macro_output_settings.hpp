#pragma once
// What a macro run writes beyond its standard outputs: the "macro.output"
// keys of a scene (docs/scenes.md); the writer is run/macro_output.hpp.
#include <vector>

namespace femxdem {

class SceneReader;

// The keys of macro.output and macro.output.ve_snapshots that are plain
// values, one table each (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// The lists of points and strains (ve_snapshots.gauss, ve_snapshots.eps11,
// gauss_points) have shapes no row has: read_macro_output reads them.
#define FEMXDEM_MACRO_OUTPUT_SETTINGS(X)                                                       \
  X(bool, fabric, true, 0, 0, false, "",                                                       \
    "DEM material: write `fabric.csv`, every Gauss point's contact-normal histogram (36 bins " \
    "of 10°) at every gauss.csv output step")                                                  \
  X(bool, ve_paths, true, 0, 0, false, "",                                                     \
    "DEM material: write `ve_paths.bin` and `ve_start.bin`, from which `femxdem render DIR "   \
    "--step N --frame-gauss E:G` rebuilds the VE of any point at any committed step by "       \
    "replay ([replay.md](replay.md)); per step 32 bytes per VE increment of every point "      \
    "(femxdem-tiny 3 kB, cgm2-teaching 15 kB, cgm2 14 kB at 2 Newton iterations)")             \
  X(bool, bifurcation, false, 0, 0, false, "",                                                 \
    "the localisation indicator: at every Gauss output step (step 0 included), the acoustic "  \
    "tensor of each point's perturbation tangent at its committed state, as two more "         \
    "`gauss.csv` columns (`acoustic_det`, `critical_angle_deg`, after the material's) and "    \
    "VTK point fields; `femxdem report` then compares the predicted band with the measured "   \
    "one ([analysis.md](analysis.md#localisation-indicator)). Costs 5 material calls per "     \
    "point and output step (not counted in macro.csv's `ve_calls`); changes nothing else the " \
    "run writes. Works with MPI ranks (the probes are spread as the solver's calls are)")      \
  X(int, keyframes_every, 0, 0, 1000000, false, "",                                            \
    "DEM material: if K > 0, the run writes keyframes every K load steps (needs `ve_paths`): " \
    "each recorded point's committed VE (the points of `gauss_points`, all by default) "       \
    "appended to `ve_keyframes/gpNNNNN.bin` after load steps K, 2K, …, the files `femxdem "  \
    "keyframes DIR --every K` writes after the run, from which a replay starts near its step " \
    "([replay.md](replay.md#keyframes)). Per point and keyframe one VE: 20 kB for "            \
    "femxdem-tiny's 60 discs, 125 kB for a 400-disc VE (cgm2: 25 MB per keyframe for its 200 " \
    "points); 0 = none")

#define FEMXDEM_VE_SNAPSHOT_SETTINGS(X)                                                      \
  X(double, band_k, 1.0, 0, 10, false, "",                                                   \
    "band criterion for `\"band\"` and `in_band`: element strain invariant > mean + k·std " \
    "(docs/analysis.md)")

struct MacroOutputSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_MACRO_OUTPUT_SETTINGS(FEMXDEM_SETTING_MEMBER)
  FEMXDEM_VE_SNAPSHOT_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
  enum class Points { None, List, Band, All };
  Points points = Points::None;  // which Gauss points get VE snapshots
  std::vector<int> gauss;        // Points::List: global indices 4·(E−1) + (G−1)
  std::vector<double> eps11;     // snapshot strains (fractions), sorted, unique
  // "gauss_points": the points gauss.csv has rows for, global indices, sorted;
  // empty = every point ("all", the default).
  std::vector<int> gauss_csv;
  bool snapshots() const {
    return points != Points::None && !eps11.empty();
  }
};

// Reads "macro.output" (fabric, ve_paths, ve_snapshots {gauss, eps11, band_k},
// gauss_points, bifurcation); element ids are checked against `elements`. InputError
// naming the key and range.
MacroOutputSettings read_macro_output(SceneReader& output, int elements);

}  // namespace femxdem
