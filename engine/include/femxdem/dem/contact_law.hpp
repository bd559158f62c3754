#pragma once
// The contact law of paper §2.2 (eqs. 4–16) for one pair of discs, as a pure
// function of the pair's history and this step's kinematic increments. The
// DEM step and the unit tests call the very same code.
//
// Sign conventions (docs/model.md §3, docs/conventions.md): fn > 0 is compression; ft is the tangential
// force on disc i along t = ẑ × n (n points from i to j); m is the rolling
// moment on disc i. Disc j receives the opposite force and −m.
#include <cmath>
#include <limits>

namespace femxdem::dem {

struct ContactParams {
  double kn = 0;              // normal stiffness [N/m per unit thickness]
  double kt = 0;              // tangential stiffness
  double kr = 0;              // rolling stiffness = kn·l² [N·m/rad]
  double mu = 0;              // Coulomb friction of unbonded contacts
  double mu_r = 0;            // rolling friction = mu·l [m]
  double lambda = 2;          // exponent of the failure criterion (eq. 13)
  double alpha = 1;           // ft0 / |fn0|
  double strength_scale = 0;  // ā·σ3: fn0 = −p*·strength_scale (eq. 14)
  bool rolling = true;        // rolling resistance on/off
  bool bonds = true;          // cemented bonds on/off
};

// Per-contact history carried from step to step.
struct ContactHistory {
  double ft = 0;  // tangential force
  double m = 0;   // rolling moment
};

// What one call produced.
struct ContactOutcome {
  double fn = 0;         // normal force (negative = tension, bonded only)
  bool broke = false;    // the bond failed in this call
  bool sliding = false;  // Coulomb limit reached
};

// |x|^λ with exact fast paths for the common integer exponents.
inline double abs_pow(double x, double lambda) {
  x = std::fabs(x);
  if (lambda == 2.0) return x * x;
  if (lambda == 1.0) return x;
  if (lambda == 3.0) return x * x * x;
  return std::pow(x, lambda);
}

// Failure function ζ of eq. (13); the bond breaks when ζ ≥ 0. `strength` is
// p*·ā·σ3 = |fn0|. A zero strength (p* = 0) means no cohesion at all.
inline double bond_zeta(const ContactParams& p, double strength, double fn, double ft, double m) {
  if (!(strength > 0)) return std::numeric_limits<double>::infinity();
  const double ft0 = p.alpha * strength;
  const double m0 = p.mu_r * strength;
  double zeta = -fn / strength + abs_pow(ft / ft0, p.lambda) - 1.0;
  if (m != 0.0) {
    zeta += m0 > 0 ? abs_pow(m / m0, p.lambda) : std::numeric_limits<double>::infinity();
  }
  return zeta;
}

// Coulomb and rolling limits of an unbonded contact in compression.
inline bool apply_friction_limits(const ContactParams& p, double fn, ContactHistory& h) {
  bool sliding = false;
  const double ft_max = p.mu * fn;
  if (std::fabs(h.ft) > ft_max) {
    h.ft = std::copysign(ft_max, h.ft);
    sliding = true;
  }
  const double m_max = p.mu_r * fn;
  if (std::fabs(h.m) > m_max) h.m = std::copysign(m_max, h.m);
  return sliding;
}

// Advances one contact by one increment.
//   overlap   δ = r_i + r_j − |branch| (> 0 when touching)
//   dut       tangential relative displacement increment of j w.r.t. i
//   dtheta_r  relative rotation increment θ_j − θ_i
//   bond_strength  p*·ā·σ3 of an intact bond, or a negative value if none.
// Returns the normal force; updates the history. An unbonded contact must
// only be called while δ > 0 (the caller resets its history otherwise).
template <bool Rolling>
inline ContactOutcome contact_update(const ContactParams& p, double overlap, double dut,
                                     double dtheta_r, double bond_strength, ContactHistory& h) {
  ContactOutcome out;
  out.fn = p.kn * overlap;
  h.ft += p.kt * dut;
  if constexpr (Rolling) h.m += p.kr * dtheta_r;
  if (bond_strength >= 0) {
    if (bond_zeta(p, bond_strength, out.fn, h.ft, Rolling ? h.m : 0.0) < 0) return out;
    out.broke = true;  // irreversible: from here on the pair is frictional
    if (overlap <= 0) {
      out.fn = 0;
      h = ContactHistory{};
      return out;
    }
  }
  out.sliding = apply_friction_limits(p, out.fn, h);
  if constexpr (!Rolling) h.m = 0;
  return out;
}

}  // namespace femxdem::dem
