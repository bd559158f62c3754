#pragma once
// Quasi-static loading of a Volume Element: impose a deformation-gradient
// increment progressively, optionally with some normal stresses held by a
// servo, then relax until equilibrium. This is the VE's constitutive call.
#include <array>
#include <cstdint>

#include "femxdem/dem/model.hpp"
#include "femxdem/dem/step.hpp"

namespace femxdem::dem {

struct DriverSettings {
  double inertial_number = 1e-3;  // I = ε̇·ā·√(ρ/σ3) during the ramp (sets its length)
  int min_ramp_steps = 10;        // at least this many steps per increment
  int max_relax_steps = 20000;    // cap on the relaxation (hitting it is reported)
  // If > 0, every relaxation runs exactly this many steps (rounded up to
  // check_every) instead of stopping at equilibrium. The VE response is then
  // a smooth function of ΔF — the adaptive stop jumps by check_every steps
  // under tiny changes of ΔF, which is noise in a perturbation tangent.
  // Not reaching equilibrium within them is still reported (capped).
  int fixed_relax_steps = 0;
  // If > 0 (with fixed_relax_steps), the stress an increment reports is the
  // mean over its last this many relaxation steps, not the last step's. A
  // small VE still rings after a fixed relaxation; the instantaneous stress
  // then jumps under tiny changes of ΔF, and that roughness, not the solver,
  // is what keeps Newton's residual from falling below a few per cent.
  int average_last_steps = 0;
  int check_every = 50;                 // equilibrium is checked every this many steps
  double max_unbalanced = 1e-2;         // unbalanced-force ratio below which the VE is at rest
  double max_stress_change = 1e-3;      // |Δσ| between checks, relative to σ3
  double servo_tolerance = 5e-3;        // |σ − target| of servoed components, relative to σ3
  double servo_gain = 0.5;              // fraction of the stress error corrected per check interval
  double max_servo_strain_rate = 1e-4;  // |strain| per step allowed to the servo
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
