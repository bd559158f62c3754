#pragma once
// The immutable side of a Volume Element (MuJoCo's mjModel idea): the user's
// DEM knobs and the constants derived from them and from the packing.
#include "femxdem/dem/contact_law.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// User-facing DEM parameters: the scene keys contact.* and dem.* (and sigma3,
// read at the top of a scene). Defaults: the parameter table of docs/model.md
// §7 (which says which are stand-ins). One table each (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
#define FEMXDEM_CONTACT_SETTINGS(X)                                                            \
  X(double, stiffness_level, 1000, 1, 1e9, false, "", "κ = kn/σ3")                             \
  X(double, kt_over_kn, 1.0, 0, 100, false, "", "kt/kn")                                       \
  X(double, friction, 0.5, 0, 100, false, "",                                                  \
    "μ of unbonded contacts (0 during the first compression)")                                 \
  X(bool, rolling, true, 0, 0, false, "",                                                      \
    "model rolling resistance; `false` removes it from the step entirely")                     \
  X(double, rolling_length_factor, 0.1, 0, 1, false, "", "l = factor·ā; kr = kn·l², μr = μ·l") \
  X(bool, bonds, true, 0, 0, false, "",                                                        \
    "model cemented bonds; `false` removes them from the step entirely")                       \
  X(double, lambda, 2.0, 1, 10, false, "", "exponent λ of the failure criterion (eq. 13)")     \
  X(double, alpha, 1.0, 0, 1e6, true, "", "ft0/|fn0| (eq. 15)")

#define FEMXDEM_DEM_SETTINGS(X)                                                                \
  X(double, density, 2650, 0, 1e9, true, "kg/m³",                                              \
    "ρ, per unit thickness; with the inertial-number control it changes no result, only the " \
    "physical time")                                                                           \
  X(double, local_damping, 0.2, 0, 0.99, false, "", "Cundall's local non-viscous damping")     \
  X(double, time_step_factor, 0.1, 0, 10, true, "",                                            \
    "dt = factor·√(m_min/kn); must give dt below the critical step (see below)")               \
  X(double, skin_factor, 0.15, 0.01, 2, false, "", "neighbour-list skin = factor·ā")           \
  X(double, max_overlap_ratio, 0.5, 0.01, 1, false, "",                                        \
    "an overlap beyond this fraction of the smaller radius stops the run (exit code 3)")

struct DemSettings {
  double sigma3 = 100e3;  // confining pressure, force scale [Pa]
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_CONTACT_SETTINGS(FEMXDEM_SETTING_MEMBER)
  FEMXDEM_DEM_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
};

struct VeModel {
  ContactParams contact;
  double sigma3 = 0;            // [Pa]
  double mean_diameter = 0;     // ā of the packing [m]
  double dt = 0;                // time step [s]
  double dt_critical = 0;       // stability limit of a two-disc oscillator, see make_ve_model
  double damping = 0;           // local damping coefficient
  double skin = 0;              // [m]
  double density = 0;           // [kg/m³]
  double r_min = 0, r_max = 0;  // [m]
  double max_overlap_ratio = 0.5;
};

// Validates the settings (throws InputError naming the key and the range),
// derives kn, kt, kr, μr, the strength scale ā·σ3 and the time step from the
// packing's radii. Throws InputError if dt exceeds the critical time step.
VeModel make_ve_model(const DemSettings& settings, const DiscArrays& discs);

// Sets masses and inertias of solid discs of the given density.
void assign_disc_masses(DiscArrays& discs, double density);

// Mean diameter ā = 2·mean(r).
double mean_diameter(const DiscArrays& discs);

}  // namespace femxdem::dem
