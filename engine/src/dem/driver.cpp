#include "femxdem/dem/driver.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "femxdem/error.hpp"

namespace femxdem::dem {
namespace {

// Strain increment the servo applies on a held component for one step: a
// fraction of the stress error divided by the affine stiffness of the
// packing, limited in rate (and simply the rate limit while nothing touches).
double servo_strain(const DriverSettings& s, double error, double stiffness) {
  const double limit = s.max_servo_strain_rate;
  const double e = stiffness > 0 ? s.servo_gain / s.check_every * error / stiffness
                                 : std::copysign(limit, error);
  return std::clamp(e, -limit, limit);
}

double servo_error(const VeModel& model, const VeState& st, const StressControl& control) {
  double err = 0;
  for (int a = 0; a < 2; ++a) {
    if (control.held[a]) {
      err = std::max(err, std::fabs(st.stress(a, a) - control.target[a]) / model.sigma3);
    }
  }
  if (control.hold_shear) {
    err = std::max(err, std::fabs(0.5 * (st.stress(0, 1) + st.stress(1, 0))) / model.sigma3);
  }
  return err;
}

CellMotion servo_motion(const VeModel& model, const VeState& st, const DriverSettings& s,
                        const StressControl& control, CellMotion motion) {
  (void)model;
  for (int a = 0; a < 2; ++a) {
    if (control.held[a]) {
      motion.E(a, a) =
          1.0 + servo_strain(s, control.target[a] - st.stress(a, a), st.affine_stiffness(a, a));
    }
  }
  if (control.hold_shear) {
    // Shearing h01 (x-displacement growing with y) relaxes σ12; the discs
    // follow the vorticity −γ/2 of that simple shear, as in any ramp.
    const double s12 = 0.5 * (st.stress(0, 1) + st.stress(1, 0));
    const double gamma = servo_strain(s, -s12, st.affine_stiffness(0, 1));
    motion.E(0, 1) = gamma;
    motion.spin -= 0.5 * gamma;
  }
  return motion;
}

void validate(const Mat2& dF) {
  if (!dF.allFinite()) throw InputError("deformation increment dF: non-finite component");
  if ((Mat2::Identity() + dF).determinant() <= 0) {
    throw InputError("deformation increment dF: det(I + dF) must be > 0");
  }
}

// Relaxation loop shared by apply_increment and relax_to_stress.
void relax(const VeModel& model, VeState& st, VeWorkspace& ws, const DriverSettings& s,
           const StressControl& control, std::int64_t max_steps, IncrementReport& report) {
  Mat2 last = st.stress;
  std::int64_t steps = 0;
  // The fixed relaxation ends at the first multiple of check_every reaching it.
  const std::int64_t fixed_end =
      s.fixed_relax_steps > 0
          ? (s.fixed_relax_steps + s.check_every - 1) / s.check_every * s.check_every
          : 0;
  const std::int64_t average_from =
      s.average_last_steps > 0 && fixed_end > 0 ? fixed_end - s.average_last_steps : -1;
  Mat2 stress_sum = Mat2::Zero();
  std::int64_t averaged = 0;
  while (true) {
    for (int k = 0; k < s.check_every; ++k) {
      // The stress is read at the check (the block's last step), in the
      // averaging window and by the servo.
      const bool read = control.any() || k + 1 == s.check_every ||
                        (average_from >= 0 && steps + k >= average_from);
      ve_step(model, st, ws, servo_motion(model, st, s, control, CellMotion{}),
              read ? StressSums::Compute : StressSums::Skip);
      if (average_from >= 0 && steps + k >= average_from) {
        stress_sum += st.stress;
        ++averaged;
      }
    }
    steps += s.check_every;
    report.unbalanced = unbalanced_force_ratio(st);
    report.stress_change = (st.stress - last).cwiseAbs().maxCoeff() / model.sigma3;
    report.servo_error = servo_error(model, st, control);
    last = st.stress;
    const bool at_rest = report.unbalanced <= s.max_unbalanced &&
                         report.stress_change <= s.max_stress_change &&
                         report.servo_error <= s.servo_tolerance;
    if (s.fixed_relax_steps > 0) {
      if (steps < s.fixed_relax_steps) continue;
      report.capped = !at_rest;
      if (averaged > 0) st.stress = stress_sum / static_cast<double>(averaged);
      break;
    }
    if (at_rest) break;
    if (steps >= max_steps) {
      report.capped = true;
      break;
    }
  }
  report.relax_steps += steps;
}

}  // namespace

std::int64_t ramp_steps_for(const VeModel& model, const Mat2& dF, const DriverSettings& s) {
  // I = ε̇·ā·√(ρ/σ3) with ε̇ = |ΔF|/(n·dt)  ⇒  n = |ΔF|·ā·√(ρ/σ3)/(I·dt).
  const double magnitude = dF.cwiseAbs().maxCoeff();
  const double time_scale = model.mean_diameter * std::sqrt(model.density / model.sigma3);
  const double n = magnitude * time_scale / (s.inertial_number * model.dt);
  // Scenes bound n (check_ramp_length); the clamp keeps the cast defined for others.
  return std::max<std::int64_t>(s.min_ramp_steps,
                                static_cast<std::int64_t>(std::ceil(std::min(n, 9e18))));
}

IncrementReport apply_increment(const VeModel& model, VeState& st, VeWorkspace& ws,
                                const Mat2& dF_in, const DriverSettings& s,
                                const StressControl& control) {
  validate(dF_in);
  Mat2 dF = dF_in;
  for (int a = 0; a < 2; ++a) {
    if (control.held[a]) dF(a, a) = 0.0;
  }
  IncrementReport report;
  const std::int64_t n = ramp_steps_for(model, dF, s);
  const Mat2 h_start = st.h;
  const Mat2 log_step = (Mat2::Identity() + dF).log() / static_cast<double>(n);
  CellMotion ramp;
  ramp.E = log_step.exp();
  ramp.spin = 0.5 * (log_step(1, 0) - log_step(0, 1));
  for (std::int64_t k = 0; k < n; ++k) {
    // The ramp's stress is read by the servo, and at its end by the relaxation.
    const bool read = control.any() || k + 1 == n;
    ve_step(model, st, ws, control.any() ? servo_motion(model, st, s, control, ramp) : ramp,
            read ? StressSums::Compute : StressSums::Skip);
  }
  // Remove the round-off of n products so the cell ends exactly where asked.
  if (!control.any()) st.h = (Mat2::Identity() + dF) * h_start;
  report.ramp_steps = n;
  relax(model, st, ws, s, control, s.max_relax_steps, report);
  return report;
}

IncrementReport relax_to_stress(const VeModel& model, VeState& st, VeWorkspace& ws,
                                const DriverSettings& s, const StressControl& control,
                                std::int64_t max_steps) {
  IncrementReport report;
  relax(model, st, ws, s, control, max_steps, report);
  return report;
}

}  // namespace femxdem::dem
