#pragma once
// Strain measures written per Gauss point.
//
// Total strain: from the total deformation gradient F = I + H,
// H = ∂u/∂X0 (u the total displacement, X0 the initial coordinates), the
// small-strain-like measure ε = ½(H + Hᵀ) — the symmetric part of the
// displacement gradient, tensorial shear (ε12 = γ12/2), extension positive.
// It is neither Green–Lagrange (which adds ½HᵀH) nor logarithmic; for the
// strains of the biaxial test (≤ ~10 %) it is the measure FEM×DEM maps use.
//
// Invariant: the equivalent deviatoric strain ε_eq = √(⅔ e:e), e = ε − ⅓tr(ε)·I,
// taken on the 3D plane-strain tensor (ε33 = 0). For pure shear ε12 = γ/2 it
// gives γ/√3; for uniaxial ε11 it gives ⅔|ε11|.
#include <cmath>

#include "femxdem/linalg.hpp"

namespace femxdem::fem {

inline Mat2 small_strain(const Mat2& H) { return 0.5 * (H + H.transpose()); }

inline double equivalent_deviatoric_strain(const Mat2& eps) {
  const double m = (eps(0, 0) + eps(1, 1)) / 3.0;  // ε33 = 0 enters the trace
  const double d11 = eps(0, 0) - m, d22 = eps(1, 1) - m, d33 = -m;
  const double e12 = 0.5 * (eps(0, 1) + eps(1, 0));
  return std::sqrt(2.0 / 3.0 * (d11 * d11 + d22 * d22 + d33 * d33 + 2 * e12 * e12));
}

}  // namespace femxdem::fem
