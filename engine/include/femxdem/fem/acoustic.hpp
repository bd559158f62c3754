#pragma once
// The acoustic tensor of a material tangent and its loss of ellipticity
// (Rice 1976): the localisation indicator of gauss.csv (acoustic_det,
// critical_angle_deg; docs/analysis.md "Localisation indicator").
//
// Convention. The tangent handed in is the nominal (first Piola–Kirchhoff)
// tangent of the step from the committed configuration x_n:
//   L_ijkl = ∂P_ij/∂ΔF_kl at ΔF = 0,   P = J·σ·(I + ΔF)^−T,
// whose divergence ∂P_ij/∂x_n,j is what the rate equilibrium equations on
// x_n hold to zero. A band with unit normal n (on x_n) across which the
// velocity gradient jumps by g⊗n keeps the traction rate Ṗ·n continuous
// iff A(n)·g = 0 with
//   A_ik(n) = n_j L_ijkl n_l,
// so the equations lose ellipticity (a band may form) where det A(n) ≤ 0.
// nominal_tangent() builds L from the Cauchy tangent C_ijkl = ∂σ_ij/∂ΔF_kl
// of the perturbation CTO: L = C + σ_ij δ_kl − σ_il δ_jk. (The two stress
// terms cancel in A(n): the jump g⊗n does not change the area of a plane
// with normal n, so det A is the same with C; L is used so the convention
// holds for any tangent, e.g. a VE stress that is not symmetric.)
#include "femxdem/fem/material.hpp"

namespace femxdem::fem {

// L = C + σ_ij δ_kl − σ_il δ_jk (above), at ΔF = 0.
Tangent4 nominal_tangent(const Tangent4& C, const Mat2& sigma);

// A_ik(n) = n_j L_ijkl n_l for n = (cos θ, sin θ), θ in radians from x.
Mat2 acoustic_tensor(const Tangent4& L, double theta);
double acoustic_det(const Tangent4& L, double theta);

struct AcousticMinimum {
  double det = 0;         // min over θ of det A(n(θ))
  double normal_deg = 0;  // θ of that n, degrees from x, in [0, 180)
  // The band a zero of det A(n) would form: the line normal to n, as
  // band.csv measures a band's angle (from the horizontal x axis,
  // counter-clockwise, in [0, 180): 45° rises to the right).
  double band_deg = 0;
};

// Sweep of θ in steps of kSweepDeg over [0°, 180°) (det A(n) = det A(−n)),
// then golden-section refinement in the bracket of ±kSweepDeg around the best
// sample, to kRefineTolDeg. det A(n(θ)) is a quartic trigonometric
// polynomial (period 180°): at most 4 minima, which a 1° sweep separates
// unless two are within a degree of each other.
inline constexpr double kSweepDeg = 1.0;
inline constexpr double kRefineTolDeg = 1e-7;
AcousticMinimum minimise_acoustic_det(const Tangent4& L);

}  // namespace femxdem::fem
