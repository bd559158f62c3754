#pragma once
// A finished (or checkpointed) macro run read back from its output folder:
// macro.csv, gauss.csv, fabric.csv, ve/index.csv and the vtk/mesh_*.vtu
// files (biaxial_run.cpp, macro_output.hpp). Everything but macro.csv is
// optional: what is missing is empty, and the report says so.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "femxdem/analysis/band.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem::analysis {

// A numeric CSV file with a header line; non-numeric cells read as NaN.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;                  // −1 if absent
  std::vector<double> values(const std::string& name) const;  // NaN if absent
};
// InputError if the file cannot be opened or a row has the wrong field count;
// with `finite_only`, also if a cell is a number that is not finite (nan,
// inf: a run writes none in macro.csv and gauss.csv, so one there is damage,
// which would otherwise change the report's numbers silently); the columns
// acoustic_det and critical_angle_deg may be NaN (fem/bifurcation.hpp).
CsvTable read_csv(const std::string& path, bool finite_only = false);

struct SnapshotEntry {
  double target_eps11 = 0;  // the requested strain (fraction)
  int step = 0;
  double eps11 = 0;         // strain of the step written (fraction)
  int element = 0, gp = 0;  // 1-based, as in gauss.csv
  bool in_band = false;
  std::string file;  // path of the snapshot
};

struct RunData {
  std::string dir;
  // macro.csv, one entry per row (fractions).
  std::vector<double> eps11, q_over_sigma3, eps_v;
  std::vector<double> converged;  // 1 converged, 0 accepted unconverged (flagged), NaN if absent
  // newton.restart_check's path error per row, NaN where not measured; the
  // AEO frozen after the row (1/0), NaN if the column is absent.
  std::vector<double> restart_force_ratio, aeo_frozen;
  // Gauss output steps (gauss.csv), S of them, each with every Gauss point.
  int elements = 0;
  std::vector<int> steps;                                         // [S]
  std::vector<double> step_eps11;                                 // [S] fraction, from macro.csv
  std::map<std::string, std::vector<std::vector<double>>> gauss;  // column → [S][4·elements]
  // fabric.csv: [S'][4·elements] histograms at fabric_steps.
  std::vector<int> fabric_steps;
  std::vector<std::vector<std::array<double, 36>>> fabric;
  std::vector<SnapshotEntry> snapshots;  // ve/index.csv
  // Mesh (vtk/mesh_NNNNNN.vtu): connectivity and the node positions per step.
  std::vector<std::array<std::int32_t, 8>> connectivity;
  std::map<int, std::string> mesh_files;  // step → path

  bool has(const std::string& column) const { return gauss.count(column) > 0; }
  // [4·elements] values of a column at output step s (InputError if absent).
  const std::vector<double>& at(const std::string& column, std::size_t s) const;
  // Element means of a column at step s (mean of its 4 Gauss points).
  std::vector<double> element_mean(const std::string& column, std::size_t s) const;
  // Element centroids at step s (mean of its Gauss points' x, y).
  std::vector<Vec2> element_centroids(std::size_t s) const;
  // Node positions at step s from its mesh file (empty if none).
  std::vector<Vec2> nodes(std::size_t s) const;
  // Index of the output step shown for a requested ε11 (fraction): the last
  // one at or below it (the first step if none); `reached` false when the run
  // ended below the request.
  std::size_t step_at(double eps11, bool* reached = nullptr) const;
  // The fabric row index for output step s (−1 if not recorded).
  int fabric_index(std::size_t s) const;
};

// InputError if DIR/macro.csv is missing or any present file is malformed,
// and if gauss.csv lacks Gauss points (a run with macro.output.gauss_points
// a list): the report's maps and band need every point.
RunData load_run(const std::string& dir);

// Node positions and Q8 connectivity of a mesh .vtu written by biaxial_run.
void read_mesh_vtu(const std::string& path, std::vector<Vec2>& nodes,
                   std::vector<std::array<std::int32_t, 8>>* connectivity);

// The band at output step s (element strain invariant, areas from the mesh
// file of that step, or equal areas without one).
Band band_at(const RunData& run, std::size_t s, double k = 1.0);

}  // namespace femxdem::analysis
