#pragma once
// The immutable side of a Volume Element (MuJoCo's mjModel idea): the user's
// DEM knobs and the constants derived from them and from the packing.
#include "femxdem/dem/contact_law.hpp"
#include "femxdem/dem/state.hpp"

namespace femxdem::dem {

// User-facing DEM parameters (scene keys under "dem" / "contact").
// Defaults: the parameter table of docs/model.md §7 (which says which are stand-ins).
struct DemSettings {
  double sigma3 = 100e3;               // confining pressure, force scale [Pa]
  double stiffness_level = 1000;       // κ = kn/σ3 [-]
  double kt_over_kn = 1.0;             // [-]
  double friction = 0.5;               // μ of unbonded contacts [-]
  double rolling_length_factor = 0.1;  // l = factor·ā; kr = kn·l², μr = μ·l
  double lambda = 2.0;                 // failure-criterion exponent (eq. 13)
  double alpha = 1.0;                  // ft0/|fn0| (eq. 15)
  bool rolling = true;                 // rolling resistance modelled
  bool bonds = true;                   // cemented bonds modelled
  double density = 2650;               // [kg/m³], per unit thickness
  double local_damping = 0.2;          // Cundall's local non-viscous damping [-]
  double time_step_factor = 0.1;       // dt = factor·√(m_min/kn)
  double skin_factor = 0.15;           // neighbour-list skin = factor·ā
  double max_overlap_ratio = 0.5;      // overlap/r_min beyond which the run is stopped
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
