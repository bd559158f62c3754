#pragma once
// The single-VE biaxial test: axial (y) strain imposed in increments, the
// lateral (x) stress held at −σ3 by the servo, to a target axial strain.
// Strains are fractions, compression positive: eps_axial = 1 − H/H0,
// eps_vol = 1 − A/A0 (so dilation is negative).
#include <functional>
#include <string>
#include <vector>

#include "femxdem/dem/driver.hpp"
#include "femxdem/dem/measures.hpp"

namespace femxdem::dem {

// At most this many increments (axial_strain / strain_increment): counted in
// an int, each a DEM relaxation; scenes are refused beyond it.
inline constexpr int kMaxIncrements = 1000000;

// The scene keys test.* of a single-VE biaxial scene, one table
// (femxdem/settings_table.hpp), but for test.snapshots, a list:
//   X(type, name, default, lo, hi, lo_open, unit, doc)
#define FEMXDEM_VE_TEST_SETTINGS(X)                                                            \
  X(double, axial_strain, 0.06, 0, 0.5, true, "", "final axial strain (fraction)")             \
  X(double, strain_increment, 1e-4, 0, 0.05, true, "",                                         \
    "axial strain per increment (≤ `test.axial_strain`, ≥ `test.axial_strain` / 10^6: at " \
    "most a million increments)")                                                              \
  X(int, output_every, 1, 1, 1000000, false, "",                                               \
    "increments between rows of `ve.csv` (the last is always written)")

struct BiaxialSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_VE_TEST_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
  std::vector<double> snapshot_strains;  // ε_axial at which to save VE snapshots
};

struct BiaxialRow {
  int increment = 0;
  double eps_axial = 0, eps_vol = 0;
  double s11 = 0, s22 = 0, s12 = 0;  // Cauchy stress, x = lateral (1), y = axial (2), tension > 0
  double q_over_sigma3 = 0;
  double void_ratio = 0, coordination = 0;
  ContactCounts counts;
  Fragmentation frag;          // fragment_of_disc left empty in rows
  std::int64_t dem_steps = 0;  // DEM steps of this increment
  bool capped = false;         // the relaxation hit its step cap
  double unbalanced = 0;
};

// Builds a row from the current state.
BiaxialRow measure_row(const VeModel& model, const VeState& state, int increment);

struct BiaxialCallbacks {
  std::function<void(const BiaxialRow&)> row;                        // every output row
  std::function<void(double eps, const VeState&)> snapshot;          // at snapshot strains
  std::function<void(double fraction, const BiaxialRow&)> progress;  // after each increment
};

// Runs the test from the state's current configuration (its h_origin is the
// strain reference). Returns the number of increments whose relaxation was
// capped (also flagged per row).
int run_ve_biaxial(const VeModel& model, VeState& state, const DriverSettings& driver,
                   const BiaxialSettings& test, const BiaxialCallbacks& callbacks);

// CSV header and row, strains as fractions.
std::string ve_csv_header();
std::string ve_csv_row(const BiaxialRow& row);

}  // namespace femxdem::dem
