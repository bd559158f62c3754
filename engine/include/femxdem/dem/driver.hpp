#pragma once
// Quasi-static loading of a Volume Element: impose a deformation-gradient
// increment progressively, optionally with some normal stresses held by a
// servo, then relax until equilibrium. This is the VE's constitutive call.
#include <array>
#include <cstdint>

#include "femxdem/dem/model.hpp"
#include "femxdem/dem/step.hpp"

namespace femxdem::dem {

// The scene keys driver.*, one table (femxdem/settings_table.hpp):
//   X(type, name, default, lo, hi, lo_open, unit, doc)
// fixed_relax_steps: if > 0, every relaxation runs exactly this many steps
// (rounded up to check_every) instead of stopping at equilibrium. The VE
// response is then a smooth function of ΔF (the adaptive stop jumps by
// check_every steps under tiny changes of ΔF, which is noise in a
// perturbation tangent); not reaching equilibrium within them is still
// reported (capped). average_last_steps: with fixed_relax_steps, the stress an
// increment reports is the mean over its last this many relaxation steps: a
// small VE still rings after a fixed relaxation, and the instantaneous
// stress then jumps under tiny changes of ΔF, which keeps Newton's residual
// from falling below a few per cent.
#define FEMXDEM_DRIVER_SETTINGS(X)                                                                       \
  X(double, inertial_number, 1e-3, 0, 1, true, "",                                                       \
    "I = ε̇·ā·√(ρ/σ3) of the ramp; sets the ramp length, which must stay below 10^7 DEM steps " \
    "per increment (with `dem.time_step_factor` and the increment; the message gives the "               \
    "smallest value that works)")                                                                        \
  X(int, min_ramp_steps, 10, 1, 1e8, false, "", "at least this many DEM steps per ramp")                 \
  X(int, max_relax_steps, 20000, 1, 1e8, false, "",                                                      \
    "cap on the relaxation after the ramp; reaching it is flagged (`relax_capped`) and counted "         \
    "in a warning")                                                                                      \
  X(int, fixed_relax_steps, 0, 0, 1e8, false, "",                                                        \
    "if > 0, every VE relaxation runs exactly this many DEM steps instead of stopping at "               \
    "equilibrium: the VE response is then a smooth function of ΔF, which a perturbation "               \
    "tangent needs (not being at rest after them is still counted as capped)")                           \
  X(int, tangent_relax_steps, 0, 0, 1e8, false, "",                                                      \
    "if > 0 (needs `fixed_relax_steps` = 0 and `material.trial_start` `last_iterate`), the "             \
    "trials of a perturbation tangent (its base and perturbed calls, which are differenced and "         \
    "then dropped) relax exactly this many DEM steps, while every call that is kept relaxes to "         \
    "rest: the CTO differences responses smooth in ΔF, the committed VEs are at rest")                   \
  X(int, average_last_steps, 0, 0, 1e8, false, "",                                                       \
    "if > 0 (needs `fixed_relax_steps` > 0, and at most it), the stress a VE increment reports "         \
    "(and commits) is the mean over the last this many relaxation steps instead of the last "            \
    "step's: it filters the ringing of a small VE (the trajectory is unchanged)")                        \
  X(int, check_every, 50, 1, 100000, false, "", "DEM steps between equilibrium checks")                  \
  X(double, max_unbalanced, 1e-2, 0, 1, true, "",                                                        \
    "unbalanced-force ratio (mean resultant / mean contact force) at equilibrium")                       \
  X(double, max_stress_change, 1e-3, 0, 1, true, "",                                                     \
    "stress change between checks / σ3 at equilibrium")                                                  \
  X(double, servo_tolerance, 5e-3, 0, 1, true, "",                                                       \
    "|σ − target|/σ3 of servo-held components at equilibrium")                                           \
  X(double, servo_gain, 0.5, 0, 10, true, "",                                                            \
    "fraction of the stress error the servo corrects per check interval (stiffness-scaled)")             \
  X(double, max_servo_strain_rate, 1e-4, 0, 0.01, true, "",                                              \
    "largest strain per DEM step the servo may apply")

struct DriverSettings {
#define FEMXDEM_SETTING_MEMBER(type, name, def, lo, hi, lo_open, unit, doc) type name = def;
  FEMXDEM_DRIVER_SETTINGS(FEMXDEM_SETTING_MEMBER)
#undef FEMXDEM_SETTING_MEMBER
};

// Diagonal stress components held by the servo (tension positive, so a
// confining pressure σ3 is a target of −σ3). Held components of ΔF are ignored.
struct StressControl {
  std::array<bool, 2> held{false, false};
  std::array<double, 2> target{0.0, 0.0};
  bool hold_shear = false;  // also servo the cell's shear (h01) to zero shear stress
  bool any() const { return held[0] || held[1] || hold_shear; }
};

struct IncrementReport {
  std::int64_t ramp_steps = 0;
  std::int64_t relax_steps = 0;
  bool capped = false;       // not at equilibrium when the relaxation stopped
  double unbalanced = 0;     // unbalanced-force ratio at the end
  double stress_change = 0;  // last |Δσ|/σ3 between checks
  double servo_error = 0;    // max |σ − target|/σ3 of held components
};

// Applies h ← (I + ΔF)·h over a ramp (exactly, via the matrix logarithm, so a
// rotation is a rotation all along), then relaxes. ΔF must have det(I+ΔF) > 0.
IncrementReport apply_increment(const VeModel& model, VeState& state, VeWorkspace& ws,
                                const Mat2& dF, const DriverSettings& settings,
                                const StressControl& control = {});

// Servo-controlled relaxation only (no imposed deformation): used for the
// isotropic compressions of the preparation.
IncrementReport relax_to_stress(const VeModel& model, VeState& state, VeWorkspace& ws,
                                const DriverSettings& settings, const StressControl& control,
                                std::int64_t max_steps);

// Number of ramp steps the inertial-number limit asks for, for a given ΔF.
std::int64_t ramp_steps_for(const VeModel& model, const Mat2& dF, const DriverSettings& settings);

}  // namespace femxdem::dem
