#pragma once
// What a macro run writes beyond its standard outputs: the "macro.output"
// keys of a scene (docs/scenes.md); the writer is run/macro_output.hpp.
#include <vector>

namespace femxdem {

class SceneReader;

struct MacroOutputSettings {
  bool fabric = true;    // write fabric.csv (DEM material only)
  bool ve_paths = true;  // write ve_paths.bin and ve_start.bin (DEM only; docs/replay.md)
  enum class Points { None, List, Band, All };
  Points points = Points::None;  // which Gauss points get VE snapshots
  std::vector<int> gauss;        // Points::List: global indices 4·(E−1) + (G−1)
  std::vector<double> eps11;     // snapshot strains (fractions), sorted, unique
  double band_k = 1.0;           // band criterion: invariant > mean + k·std
  // "gauss_points": the points gauss.csv has rows for, global indices, sorted;
  // empty = every point ("all", the default).
  std::vector<int> gauss_csv;
  // "bifurcation": the localisation indicator (acoustic_det,
  // critical_angle_deg) in gauss.csv at every Gauss output step
  // (fem/bifurcation.hpp); 5 extra material calls per point and output step.
  bool bifurcation = false;
  bool snapshots() const { return points != Points::None && !eps11.empty(); }
};

// Reads "macro.output" (fabric, ve_paths, ve_snapshots {gauss, eps11, band_k},
// gauss_points, bifurcation); element ids are checked against `elements`. InputError
// naming the key and range.
MacroOutputSettings read_macro_output(SceneReader& output, int elements);

}  // namespace femxdem
