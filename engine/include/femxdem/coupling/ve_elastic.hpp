#pragma once
// The relaxed elastic response of a VE at its committed state: what a small
// ΔF does to the stress and to every contact once the discs have relaxed to
// a new equilibrium with no contact sliding, rolling, breaking, opening or
// closing. It is the quasi-static stiffness of the contact network condensed
// over the disc degrees of freedom (ux, uy, θ of every disc in the periodic
// cell):
//
//   C = (1/A) (K_FF − K_Fd K_dd⁻¹ K_dF)  (+ the stress's own rotation and
//                                          area change, see ve_elastic.cpp)
//
// with the linear normal, tangential and rolling springs of the contact law
// (kn, kt, kr; a bond is the same springs, also in tension). Much softer than
// the affine (Voigt) contact_stiffness_operator, which lets no disc move.
//
// The elastic skip (coupling/elastic_skip.hpp, docs/performance.md
// "Elastic skip") answers a trial with σ_ref + C:ΔF instead of a DEM run
// when elastic_increment() predicts that no contact crosses a threshold of
// the law.
// Types only here (<Eigen/Core>): the factorisation is ve_elastic.cpp's, and
// this header reaches every unit that includes coupling/dem_material.hpp.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "femxdem/dem/model.hpp"
#include "femxdem/dem/state.hpp"
#include "femxdem/fem/material.hpp"

namespace femxdem {

// ΔF as a 4-vector in Tangent4's order (11, 12, 21, 22).
inline Eigen::Vector4d flatten(const Mat2& dF) {
  return Eigen::Vector4d(dF(0, 0), dF(0, 1), dF(1, 0), dF(1, 1));
}

struct VeElasticResponse {
  fem::Tangent4 C = fem::Tangent4::Zero();  // ∂σ/∂ΔF, rows symmetrised (σ is symmetric)
  // Per neighbour-list pair (the VE's contact arrays), the linear maps from
  // flatten(ΔF) to the pair's relaxed kinematic increments: separation
  // n·Δℓ (> 0 opens), tangential slip t·Δℓ − a_i Δθ_i − a_j Δθ_j, and
  // relative rotation Δθ_j − Δθ_i. The force increments are −kn·, kt·, kr·
  // these, as contact_update applies them.
  std::vector<Eigen::Vector4d> separation, slip, roll;
  // Per disc, its relaxed fluctuating displacement per unit flatten(ΔF)
  // (for the neighbour-list check).
  std::vector<Eigen::Matrix<double, 2, 4>> disc_u;
  int springs = 0;  // active contacts in the network
};

// The contact-stiffness operator of one VE: the affine (Voigt) stiffness
// (1/A)·Σ_c (kn·n_i·n_k + kt·t_i·t_k)·ℓ_j·ℓ_l over force-carrying contacts,
// C_ijkl = ∂σ_ij/∂ΔF_kl if every contact followed the mean field (the DEM
// material's elastic_operator).
fem::Tangent4 contact_stiffness_operator(const dem::VeModel& model, const dem::VeState& state);

// Builds the response of `state` (its contacts as the last force evaluation
// left them). Deterministic: the same state gives the same bits.
VeElasticResponse relaxed_elastic_response(const dem::VeModel& model, const dem::VeState& state);

// The relaxed operator alone.
inline fem::Tangent4 relaxed_elastic_operator(const dem::VeModel& model,
                                              const dem::VeState& state) {
  return relaxed_elastic_response(model, state).C;
}

// Why an increment is not elastic (elastic_increment), or None.
enum class InelasticReason : std::uint8_t {
  None,
  Sliding,    // an unbonded contact would reach |ft| = μ·fn
  Rolling,    // an unbonded contact would reach |m| = μr·fn
  BondFails,  // a bond would reach ζ ≥ 0 (eq. 13)
  Opens,      // an unbonded contact would lose its overlap (fn → 0)
  Closes,     // a listed gap would close
  Skin,       // the motion could close a pair the neighbour list does not hold
};

// Whether ΔF (from `state`, the state the response was built from) stays
// inside every contact's and bond's elastic range, with the predicted
// increments multiplied by `safety` (≥ 1) before they are compared with the
// thresholds. A contact already at a limit may unload but not load further.
// `tolerance` (≥ 0, relative to σ3): contacts predicted past their sliding
// or rolling limit, unbonded contacts predicted to open and listed gaps
// predicted to close are allowed while the stress the prediction gets wrong
// by them, (1/A)·Σ (force error·|ℓ| + 2·moment error), stays within
// tolerance·σ3 (0: none may). A bond failure is never allowed.
InelasticReason elastic_increment(const dem::VeModel& model, const dem::VeState& state,
                                  const VeElasticResponse& response, const Mat2& dF, double safety,
                                  double tolerance = 0.0);

}  // namespace femxdem
